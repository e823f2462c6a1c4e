<?xml version="1.0"?>
<robot name="proc_row_9000414">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.041367" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.067893 0.015889 0.082734"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041367" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.067893 0.015889 0.082734"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041367"/><mass value="0.30000"/><inertia ixx="2.0534e-04" ixy="0" ixz="0" iyy="2.0534e-04" iyz="0" izz="2.0534e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.017712" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017640 0.017640 0.035424"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017712" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017640 0.017640 0.035424"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017712"/><mass value="0.01000"/><inertia ixx="1.2549e-06" ixy="0" ixz="0" iyy="1.2549e-06" iyz="0" izz="1.2549e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016376" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008114" length="0.032751"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016376" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008114" length="0.032751"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016376"/><mass value="0.01000"/><inertia ixx="4.2906e-06" ixy="0" ixz="0" iyy="4.2906e-06" iyz="0" izz="4.2906e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008018"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008018"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2858e-07" ixy="0" ixz="0" iyy="1.2858e-07" iyz="0" izz="1.2858e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.002965 0.012883 -0.009127" rpy="2.228954 -0.379378 3.088941"/><geometry><box size="0.016036 0.016036 0.032129"/></geometry></visual>
    <collision><origin xyz="-0.002965 0.012883 -0.009127" rpy="2.228954 -0.379378 3.088941"/><geometry><box size="0.016036 0.016036 0.032129"/></geometry></collision>
    <inertial><origin xyz="-0.002965 0.012883 -0.009127"/><mass value="0.01000"/><inertia ixx="1.0323e-06" ixy="0" ixz="0" iyy="1.0323e-06" iyz="0" izz="1.0323e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.002353 -0.011658 -0.002693" rpy="1.841015 -0.596550 -0.353518"/><geometry><box size="0.014753 0.014753 0.024388"/></geometry></visual>
    <collision><origin xyz="-0.002353 -0.011658 -0.002693" rpy="1.841015 -0.596550 -0.353518"/><geometry><box size="0.014753 0.014753 0.024388"/></geometry></collision>
    <inertial><origin xyz="-0.002353 -0.011658 -0.002693"/><mass value="0.01000"/><inertia ixx="5.9478e-07" ixy="0" ixz="0" iyy="5.9478e-07" iyz="0" izz="5.9478e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009594" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009594"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009594" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009594"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009594"/><mass value="0.01000"/><inertia ixx="3.6821e-07" ixy="0" ixz="0" iyy="3.6821e-07" iyz="0" izz="3.6821e-07"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.030181 -0.024439 0.025878" rpy="-1.570796 -0.000000 2.174153"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18103" upper="1.37093" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.035424" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90175" upper="0.17503" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.62938" offset="0.01109"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.032751" rpy="-2.230966 0.143690 1.200083"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.000897 0.092752" rpy="0.000000 -0.097047 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.36014" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.187195 0.185640 2.804815"/>
    <axis xyz="-0.927608 0.048885 0.370343"/>
    <limit lower="0.00220" upper="0.87169" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.005930 0.025766 -0.018255" rpy="0.401941 0.044130 -2.646978"/>
    <axis xyz="-0.776120 0.286404 -0.561792"/>
    <limit lower="-1.25296" upper="-0.31911" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.95902" offset="-0.36700"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.004706 -0.023316 -0.005386" rpy="1.841015 -0.596550 -0.353518"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.33550" upper="1.04776" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.70416" offset="0.38395"/>
  </joint>
</robot>
