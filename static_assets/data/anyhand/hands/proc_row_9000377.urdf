<?xml version="1.0"?>
<robot name="proc_row_9000377">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.028194 -0.026504 0.027800" rpy="0.060027 0.946516 -2.313153"/><geometry><box size="0.088317 0.032526 0.095293"/></geometry></visual>
    <collision><origin xyz="-0.028194 -0.026504 0.027800" rpy="0.060027 0.946516 -2.313153"/><geometry><box size="0.088317 0.032526 0.095293"/></geometry></collision>
    <inertial><origin xyz="-0.028194 -0.026504 0.027800"/><mass value="0.30000"/><inertia ixx="2.7242e-04" ixy="0" ixz="0" iyy="2.7242e-04" iyz="0" izz="2.7242e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.001650 0.008110 -0.008717" rpy="2.743321 0.665189 -1.968447"/><geometry><cylinder radius="0.009203" length="0.024039"/></geometry></visual>
    <collision><origin xyz="-0.001650 0.008110 -0.008717" rpy="2.743321 0.665189 -1.968447"/><geometry><cylinder radius="0.009203" length="0.024039"/></geometry></collision>
    <inertial><origin xyz="-0.001650 0.008110 -0.008717"/><mass value="0.01000"/><inertia ixx="2.3116e-06" ixy="0" ixz="0" iyy="2.3116e-06" iyz="0" izz="2.3116e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000848 0.004621 0.008666" rpy="-0.450553 0.217039 0.600393"/><geometry><cylinder radius="0.008467" length="0.019715"/></geometry></visual>
    <collision><origin xyz="-0.000848 0.004621 0.008666" rpy="-0.450553 0.217039 0.600393"/><geometry><cylinder radius="0.008467" length="0.019715"/></geometry></collision>
    <inertial><origin xyz="-0.000848 0.004621 0.008666"/><mass value="0.01000"/><inertia ixx="1.5547e-06" ixy="0" ixz="0" iyy="1.5547e-06" iyz="0" izz="1.5547e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008559" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015461 0.015461 0.017118"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008559" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015461 0.015461 0.017118"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008559"/><mass value="0.01000"/><inertia ixx="2.9304e-07" ixy="0" ixz="0" iyy="2.9304e-07" iyz="0" izz="2.9304e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.260885 1.376317 -1.210587"/><geometry><sphere radius="0.008366"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.260885 1.376317 -1.210587"/><geometry><sphere radius="0.008366"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3999e-07" ixy="0" ixz="0" iyy="1.3999e-07" iyz="0" izz="1.3999e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.036524" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008366" length="0.073048"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036524" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008366" length="0.073048"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036524"/><mass value="0.01000"/><inertia ixx="2.1344e-05" ixy="0" ixz="0" iyy="2.1344e-05" iyz="0" izz="2.1344e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008366"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008366"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3999e-07" ixy="0" ixz="0" iyy="1.3999e-07" iyz="0" izz="1.3999e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.033901" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008366" length="0.067803"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033901" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008366" length="0.067803"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033901"/><mass value="0.01000"/><inertia ixx="1.8389e-05" ixy="0" ixz="0" iyy="1.8389e-05" iyz="0" izz="1.8389e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.012440 0.001767 0.002945" rpy="1.170803 0.944602 -2.041937"/><geometry><cylinder radius="0.007697" length="0.025810"/></geometry></visual>
    <collision><origin xyz="-0.012440 0.001767 0.002945" rpy="1.170803 0.944602 -2.041937"/><geometry><cylinder radius="0.007697" length="0.025810"/></geometry></collision>
    <inertial><origin xyz="-0.012440 0.001767 0.002945"/><mass value="0.01000"/><inertia ixx="2.6647e-06" ixy="0" ixz="0" iyy="2.6647e-06" iyz="0" izz="2.6647e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.063980 -0.060398 0.033801" rpy="-0.879274 -0.450198 0.594421"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.005489 -0.027460 0.017250" rpy="-1.510770 0.946516 -2.313153"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.041636 0.003559 -0.046920" rpy="-1.944068 0.247490 -1.334151"/>
    <axis xyz="-0.304691 -0.725409 -0.617208"/>
    <limit lower="0.09226" upper="0.81706" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.003300 0.016219 -0.017434" rpy="-2.503917 0.660733 -1.155458"/>
    <axis xyz="-0.805756 -0.551713 0.215339"/>
    <limit lower="-0.96255" upper="0.18903" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.001697 0.009243 0.017331" rpy="-0.450553 0.217039 0.600393"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12761" upper="0.68684" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.028613 -0.077071 -0.022665" rpy="1.122757 -1.455472 -1.001620"/>
    <axis xyz="-0.993358 -0.103711 -0.049848"/>
    <limit lower="-0.48857" upper="0.48857" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.260885 1.376317 -1.210587"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04954" upper="1.64293" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.073048" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.028613 -0.077071 -0.025270" rpy="1.570796 -0.000000 -0.107110"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.43336" upper="0.43336" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.49903" upper="-0.05474" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.067803" rpy="0.540392 1.301405 3.110643"/>
    <axis xyz="0.266017 0.522214 0.810264"/>
    <limit lower="-1.15411" upper="0.00649" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.73434" offset="-0.00331"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.024880 0.003534 0.005890" rpy="1.737273 0.778282 -0.835107"/>
  </joint>
</robot>
