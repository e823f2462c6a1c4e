<?xml version="1.0"?>
<robot name="proc_circle_9000154">
  <link name="palm">
    <visual><origin xyz="-0.010202 -0.012801 -0.003498" rpy="-2.145160 1.175980 1.930228"/><geometry><box size="0.113484 0.113484 0.033477"/></geometry></visual>
    <collision><origin xyz="-0.010202 -0.012801 -0.003498" rpy="-2.145160 1.175980 1.930228"/><geometry><box size="0.113484 0.113484 0.033477"/></geometry></collision>
    <inertial><origin xyz="-0.010202 -0.012801 -0.003498"/><mass value="0.30000"/><inertia ixx="3.8636e-04" ixy="0" ixz="0" iyy="3.8636e-04" iyz="0" izz="3.8636e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.001232 -0.000983 -0.003677" rpy="2.740141 -0.054241 -1.024547"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.001232 -0.000983 -0.003677" rpy="2.740141 -0.054241 -1.024547"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.001232 -0.000983 -0.003677"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="3.026747 -0.365640 -2.794097"/><geometry><sphere radius="0.010602"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="3.026747 -0.365640 -2.794097"/><geometry><sphere radius="0.010602"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2481e-07" ixy="0" ixz="0" iyy="2.2481e-07" iyz="0" izz="2.2481e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.002667 0.011971 -0.004204" rpy="-1.932617 -0.412517 0.369825"/><geometry><box size="0.021204 0.021204 0.025930"/></geometry></visual>
    <collision><origin xyz="-0.002667 0.011971 -0.004204" rpy="-1.932617 -0.412517 0.369825"/><geometry><box size="0.021204 0.021204 0.025930"/></geometry></collision>
    <inertial><origin xyz="-0.002667 0.011971 -0.004204"/><mass value="0.01000"/><inertia ixx="6.7238e-07" ixy="0" ixz="0" iyy="6.7238e-07" iyz="0" izz="6.7238e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.007615" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009754" length="0.015230"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007615" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009754" length="0.015230"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007615"/><mass value="0.01000"/><inertia ixx="9.2786e-07" ixy="0" ixz="0" iyy="9.2786e-07" iyz="0" izz="9.2786e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005061" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017811 0.017811 0.010122"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005061" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017811 0.017811 0.010122"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005061"/><mass value="0.01000"/><inertia ixx="3.1725e-07" ixy="0" ixz="0" iyy="3.1725e-07" iyz="0" izz="3.1725e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.004597" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016115 0.016115 0.009194"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004597" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016115 0.016115 0.009194"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004597"/><mass value="0.01000"/><inertia ixx="2.5970e-07" ixy="0" ixz="0" iyy="2.5970e-07" iyz="0" izz="2.5970e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.844256 -0.383736 0.563068"/><geometry><sphere radius="0.010602"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.844256 -0.383736 0.563068"/><geometry><sphere radius="0.010602"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2481e-07" ixy="0" ixz="0" iyy="2.2481e-07" iyz="0" izz="2.2481e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.047291" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010602" length="0.094582"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.047291" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010602" length="0.094582"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.047291"/><mass value="0.01000"/><inertia ixx="3.5783e-05" ixy="0" ixz="0" iyy="3.5783e-05" iyz="0" izz="3.5783e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010602"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010602"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2481e-07" ixy="0" ixz="0" iyy="2.2481e-07" iyz="0" izz="2.2481e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.018235" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010602" length="0.036471"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.018235" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010602" length="0.036471"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.018235"/><mass value="0.01000"/><inertia ixx="5.3205e-06" ixy="0" ixz="0" iyy="5.3205e-06" iyz="0" izz="5.3205e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.016314" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009754" length="0.032627"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016314" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009754" length="0.032627"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016314"/><mass value="0.01000"/><inertia ixx="4.2582e-06" ixy="0" ixz="0" iyy="4.2582e-06" iyz="0" izz="4.2582e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.005873 -0.006108 -0.011404" rpy="2.855774 0.579754 1.844238"/><geometry><sphere radius="0.014207"/></geometry></visual>
    <collision><origin xyz="0.005873 -0.006108 -0.011404" rpy="2.855774 0.579754 1.844238"/><geometry><sphere radius="0.014207"/></geometry></collision>
    <inertial><origin xyz="0.005873 -0.006108 -0.011404"/><mass value="0.01000"/><inertia ixx="8.0741e-07" ixy="0" ixz="0" iyy="8.0741e-07" iyz="0" izz="8.0741e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.328690 0.685478 2.702899"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.055974 -0.009461 -0.022626" rpy="-0.762602 0.676844 -0.091481"/>
    <axis xyz="-0.372985 -0.013215 -0.927743"/>
    <limit lower="-0.46356" upper="0.46356" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.136015 -0.579229 2.920191"/>
    <axis xyz="-0.854177 -0.331132 -0.400916"/>
    <limit lower="-0.57003" upper="0.32613" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.005335 0.023942 -0.008409" rpy="-1.932617 -0.412517 0.369825"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18238" upper="0.52497" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.015230" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02860" upper="0.62860" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.010122" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.63117" upper="0.15924" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.009194" rpy="-0.365755 0.120331 0.199699"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.006966 -0.042986 -0.042874" rpy="-0.778309 0.617545 1.533920"/>
    <axis xyz="0.428449 -0.868170 0.250423"/>
    <limit lower="-0.37912" upper="0.37912" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.844256 -0.383736 0.563068"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.49503" upper="0.16430" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.094582" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.018481 -0.052449 0.025340" rpy="1.580248 0.460372 -0.566720"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.29103" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40618" upper="0.98824" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.036471" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87600" upper="0.10951" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.032627" rpy="-2.649848 -0.426188 1.821530"/>
    <axis xyz="-0.225920 0.805515 -0.547818"/>
    <limit lower="-0.21132" upper="1.11298" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-1.24231" offset="-0.02528"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.011747 -0.012216 -0.022807" rpy="2.855774 0.579754 1.844238"/>
  </joint>
</robot>
