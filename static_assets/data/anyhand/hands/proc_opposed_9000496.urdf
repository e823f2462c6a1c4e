<?xml version="1.0"?>
<robot name="proc_opposed_9000496">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.107783" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018719" length="0.215566"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.107783" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018719" length="0.215566"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.107783"/><mass value="0.50000"/><inertia ixx="9.2937e-03" ixy="0" ixz="0" iyy="9.2937e-03" iyz="0" izz="9.2937e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.022073" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070796 0.082576 0.044146"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022073" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070796 0.082576 0.044146"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022073"/><mass value="0.30000"/><inertia ixx="2.0456e-04" ixy="0" ixz="0" iyy="2.0456e-04" iyz="0" izz="2.0456e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010053"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010053"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0211e-07" ixy="0" ixz="0" iyy="2.0211e-07" iyz="0" izz="2.0211e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.013862 -0.013036 0.006487" rpy="1.137640 0.693956 -1.103658"/><geometry><cylinder radius="0.010053" length="0.040208"/></geometry></visual>
    <collision><origin xyz="-0.013862 -0.013036 0.006487" rpy="1.137640 0.693956 -1.103658"/><geometry><cylinder radius="0.010053" length="0.040208"/></geometry></collision>
    <inertial><origin xyz="-0.013862 -0.013036 0.006487"/><mass value="0.01000"/><inertia ixx="6.4667e-06" ixy="0" ixz="0" iyy="6.4667e-06" iyz="0" izz="6.4667e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.017005" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018497 0.018497 0.034011"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017005" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018497 0.018497 0.034011"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017005"/><mass value="0.01000"/><inertia ixx="1.1567e-06" ixy="0" ixz="0" iyy="1.1567e-06" iyz="0" izz="1.1567e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.005438 -0.006950 -0.000100" rpy="-1.582927 -0.372206 -2.473234"/><geometry><sphere radius="0.008826"/></geometry></visual>
    <collision><origin xyz="0.005438 -0.006950 -0.000100" rpy="-1.582927 -0.372206 -2.473234"/><geometry><sphere radius="0.008826"/></geometry></collision>
    <inertial><origin xyz="0.005438 -0.006950 -0.000100"/><mass value="0.01000"/><inertia ixx="3.1157e-07" ixy="0" ixz="0" iyy="3.1157e-07" iyz="0" izz="3.1157e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="3.033160 -0.411745 -0.241490"/><geometry><sphere radius="0.010053"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="3.033160 -0.411745 -0.241490"/><geometry><sphere radius="0.010053"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0211e-07" ixy="0" ixz="0" iyy="2.0211e-07" iyz="0" izz="2.0211e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.022778" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010053" length="0.045557"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022778" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010053" length="0.045557"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022778"/><mass value="0.01000"/><inertia ixx="8.3016e-06" ixy="0" ixz="0" iyy="8.3016e-06" iyz="0" izz="8.3016e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012137" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009248" length="0.024274"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012137" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009248" length="0.024274"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012137"/><mass value="0.01000"/><inertia ixx="2.3569e-06" ixy="0" ixz="0" iyy="2.3569e-06" iyz="0" izz="2.3569e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.010487" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008444" length="0.020974"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.010487" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008444" length="0.020974"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.010487"/><mass value="0.01000"/><inertia ixx="1.7596e-06" ixy="0" ixz="0" iyy="1.7596e-06" iyz="0" izz="1.7596e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.522317 -0.333392 -2.215886"/>
    <axis xyz="-0.568163 0.235257 -0.788572"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.069770 -0.001511 2.481316"/>
    <axis xyz="0.739600 -0.323030 -0.590460"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.000641 -0.001881 0.000226" rpy="-1.430210 -0.631629 2.729801"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.027235 0.056199" rpy="-0.058108 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.30691" upper="0.30691" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.109072 0.760807 1.072459"/>
    <axis xyz="-0.346181 0.686362 0.639583"/>
    <limit lower="-0.94811" upper="0.20612" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.027724 -0.026072 0.012974" rpy="1.137640 0.693956 -1.103658"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29311" upper="1.08754" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.10954" offset="-0.01441"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.034011" rpy="-1.585144 -0.663897 -2.760521"/>
    <axis xyz="-0.731100 -0.577266 0.363671"/>
    <limit lower="-0.02011" upper="0.89731" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.70820" offset="0.17586"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.010877 -0.013901 -0.000199" rpy="-1.582927 -0.372206 -2.473234"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.027235 0.056199" rpy="-3.121338 -0.418419 2.912368"/>
    <axis xyz="0.360433 -0.200227 -0.911042"/>
    <limit lower="-0.33610" upper="0.33610" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="3.033160 -0.411745 -0.241490"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92244" upper="0.28141" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.045557" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00829" upper="1.08366" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.024274" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83969" upper="0.00896" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-0.68562" offset="-0.04672"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.020974" rpy="-2.763937 -0.516510 -2.390553"/>
  </joint>
</robot>
