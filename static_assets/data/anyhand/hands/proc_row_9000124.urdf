<?xml version="1.0"?>
<robot name="proc_row_9000124">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.085770" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013850" length="0.171541"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.085770" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013850" length="0.171541"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.085770"/><mass value="0.50000"/><inertia ixx="5.8852e-03" ixy="0" ixz="0" iyy="5.8852e-03" iyz="0" izz="5.8852e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.039501 -0.005126 0.009970" rpy="1.252369 0.683163 1.236593"/><geometry><box size="0.062968 0.025734 0.082122"/></geometry></visual>
    <collision><origin xyz="0.039501 -0.005126 0.009970" rpy="1.252369 0.683163 1.236593"/><geometry><box size="0.062968 0.025734 0.082122"/></geometry></collision>
    <inertial><origin xyz="0.039501 -0.005126 0.009970"/><mass value="0.30000"/><inertia ixx="2.0232e-04" ixy="0" ixz="0" iyy="2.0232e-04" iyz="0" izz="2.0232e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000939 0.005830 -0.028011" rpy="3.138564 -0.207745 1.425827"/><geometry><box size="0.018474 0.018474 0.057254"/></geometry></visual>
    <collision><origin xyz="0.000939 0.005830 -0.028011" rpy="3.138564 -0.207745 1.425827"/><geometry><box size="0.018474 0.018474 0.057254"/></geometry></collision>
    <inertial><origin xyz="0.000939 0.005830 -0.028011"/><mass value="0.01000"/><inertia ixx="3.2780e-06" ixy="0" ixz="0" iyy="3.2780e-06" iyz="0" izz="3.2780e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013233" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013233"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013233" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013233"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013233"/><mass value="0.01000"/><inertia ixx="7.0042e-07" ixy="0" ixz="0" iyy="7.0042e-07" iyz="0" izz="7.0042e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.013657 0.007576 -0.021459" rpy="-2.522146 0.117952 -1.227892"/><geometry><box size="0.016795 0.016795 0.053080"/></geometry></visual>
    <collision><origin xyz="0.013657 0.007576 -0.021459" rpy="-2.522146 0.117952 -1.227892"/><geometry><box size="0.016795 0.016795 0.053080"/></geometry></collision>
    <inertial><origin xyz="0.013657 0.007576 -0.021459"/><mass value="0.01000"/><inertia ixx="2.8175e-06" ixy="0" ixz="0" iyy="2.8175e-06" iyz="0" izz="2.8175e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014694" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.014694"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014694" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.014694"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014694"/><mass value="0.01000"/><inertia ixx="8.6364e-07" ixy="0" ixz="0" iyy="8.6364e-07" iyz="0" izz="8.6364e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.022851" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016795 0.016795 0.045701"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022851" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016795 0.016795 0.045701"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022851"/><mass value="0.01000"/><inertia ixx="2.0886e-06" ixy="0" ixz="0" iyy="2.0886e-06" iyz="0" izz="2.0886e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.001858 0.006783 0.001935" rpy="1.300302 -0.120151 2.907460"/><geometry><box size="0.015451 0.015451 0.014589"/></geometry></visual>
    <collision><origin xyz="0.001858 0.006783 0.001935" rpy="1.300302 -0.120151 2.907460"/><geometry><box size="0.015451 0.015451 0.014589"/></geometry></collision>
    <inertial><origin xyz="0.001858 0.006783 0.001935"/><mass value="0.01000"/><inertia ixx="2.3873e-07" ixy="0" ixz="0" iyy="2.3873e-07" iyz="0" izz="2.3873e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023642" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016795 0.016795 0.047284"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023642" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016795 0.016795 0.047284"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023642"/><mass value="0.01000"/><inertia ixx="2.2358e-06" ixy="0" ixz="0" iyy="2.2358e-06" iyz="0" izz="2.2358e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.010433" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007725" length="0.020865"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010433" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007725" length="0.020865"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010433"/><mass value="0.01000"/><inertia ixx="1.7414e-06" ixy="0" ixz="0" iyy="1.7414e-06" iyz="0" izz="1.7414e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.014042" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016795 0.016795 0.028085"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014042" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016795 0.016795 0.028085"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014042"/><mass value="0.01000"/><inertia ixx="7.8876e-07" ixy="0" ixz="0" iyy="7.8876e-07" iyz="0" izz="7.8876e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.002861 0.005397 0.011579" rpy="-0.467833 0.134516 0.746912"/><geometry><cylinder radius="0.007725" length="0.026183"/></geometry></visual>
    <collision><origin xyz="-0.002861 0.005397 0.011579" rpy="-0.467833 0.134516 0.746912"/><geometry><cylinder radius="0.007725" length="0.026183"/></geometry></collision>
    <inertial><origin xyz="-0.002861 0.005397 0.011579"/><mass value="0.01000"/><inertia ixx="2.7422e-06" ixy="0" ixz="0" iyy="2.7422e-06" iyz="0" izz="2.7422e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.010231" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007054" length="0.020462"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010231" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007054" length="0.020462"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010231"/><mass value="0.01000"/><inertia ixx="1.6747e-06" ixy="0" ixz="0" iyy="1.6747e-06" iyz="0" izz="1.6747e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.004579 -0.001449 0.005097" rpy="-0.536645 -0.560760 1.147836"/><geometry><cylinder radius="0.006382" length="0.014007"/></geometry></visual>
    <collision><origin xyz="-0.004579 -0.001449 0.005097" rpy="-0.536645 -0.560760 1.147836"/><geometry><cylinder radius="0.006382" length="0.014007"/></geometry></collision>
    <inertial><origin xyz="-0.004579 -0.001449 0.005097"/><mass value="0.01000"/><inertia ixx="7.8478e-07" ixy="0" ixz="0" iyy="7.8478e-07" iyz="0" izz="7.8478e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.685215 -1.013180 0.361542"/>
    <axis xyz="-0.494956 0.776139 0.390674"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.008003 0.008184 -0.026400" rpy="-0.152457 -0.711549 -1.754347"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.022425 0.005533 0.015460" rpy="-0.318427 0.683163 1.236593"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.016064 -0.041966 -0.004799" rpy="0.945460 0.129625 3.102694"/>
    <axis xyz="-0.141356 -0.968234 -0.206254"/>
    <limit lower="-1.03796" upper="-0.02724" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.001878 0.011660 -0.056022" rpy="3.138564 -0.207745 1.425827"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12067" upper="1.36124" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.084452 -0.022906 0.034661" rpy="2.404312 0.721933 -0.492604"/>
    <axis xyz="-0.333888 0.935238 0.117679"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.027313 0.015151 -0.042917" rpy="-2.522146 0.117952 -1.227892"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.087811 -0.017526 0.024118" rpy="1.233753 0.675324 1.206960"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.045701" rpy="1.292903 -0.257556 3.089491"/>
    <axis xyz="-0.965703 0.230327 0.119862"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.003716 0.013566 0.003870" rpy="1.284551 0.130237 0.047969"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.090278 -0.006121 0.020208" rpy="1.294718 0.698851 1.303026"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.21095" upper="0.16136" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.047284" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.63045" upper="0.08102" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.17428" offset="-0.15846"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.020865" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.093989 -0.003117 0.007049" rpy="1.238841 0.677527 1.215088"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63754" upper="0.03201" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.028085" rpy="0.436132 0.220310 -0.730003"/>
    <axis xyz="0.727161 0.673239 -0.134111"/>
    <limit lower="-0.15443" upper="0.70215" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.005722 0.010793 0.023158" rpy="-0.467833 0.134516 0.746912"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.51091" upper="0.15373" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.020462" rpy="-0.277025 0.712612 -1.093490"/>
    <axis xyz="0.347600 0.772225 0.531830"/>
    <limit lower="-0.00082" upper="0.59918" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.009158 -0.002899 0.010194" rpy="-0.536645 -0.560760 1.147836"/>
  </joint>
</robot>
