<?xml version="1.0"?>
<robot name="proc_opposed_9000316">
  <link name="palm">
    <visual><origin xyz="-0.016865 -0.002206 -0.000419" rpy="-1.595494 0.080909 1.698887"/><geometry><box size="0.073853 0.090195 0.034028"/></geometry></visual>
    <collision><origin xyz="-0.016865 -0.002206 -0.000419" rpy="-1.595494 0.080909 1.698887"/><geometry><box size="0.073853 0.090195 0.034028"/></geometry></collision>
    <inertial><origin xyz="-0.016865 -0.002206 -0.000419"/><mass value="0.30000"/><inertia ixx="2.4405e-04" ixy="0" ixz="0" iyy="2.4405e-04" iyz="0" izz="2.4405e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.036878" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020603 0.020603 0.073756"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.036878" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020603 0.020603 0.073756"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.036878"/><mass value="0.01000"/><inertia ixx="5.4400e-06" ixy="0" ixz="0" iyy="5.4400e-06" iyz="0" izz="5.4400e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.002876 -0.009273 -0.000996" rpy="1.672988 -0.005389 0.300162"/><geometry><sphere radius="0.009760"/></geometry></visual>
    <collision><origin xyz="0.002876 -0.009273 -0.000996" rpy="1.672988 -0.005389 0.300162"/><geometry><sphere radius="0.009760"/></geometry></collision>
    <inertial><origin xyz="0.002876 -0.009273 -0.000996"/><mass value="0.01000"/><inertia ixx="3.8102e-07" ixy="0" ixz="0" iyy="3.8102e-07" iyz="0" izz="3.8102e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.017571" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020603 0.020603 0.035143"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017571" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020603 0.020603 0.035143"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017571"/><mass value="0.01000"/><inertia ixx="1.2350e-06" ixy="0" ixz="0" iyy="1.2350e-06" iyz="0" izz="1.2350e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.010033" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009478" length="0.020066"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.010033" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009478" length="0.020066"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.010033"/><mass value="0.01000"/><inertia ixx="1.6106e-06" ixy="0" ixz="0" iyy="1.6106e-06" iyz="0" izz="1.6106e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.003071 0.004759 0.005028" rpy="-0.821705 -0.224400 -0.777147"/><geometry><box size="0.017307 0.017307 0.015148"/></geometry></visual>
    <collision><origin xyz="0.003071 0.004759 0.005028" rpy="-0.821705 -0.224400 -0.777147"/><geometry><box size="0.017307 0.017307 0.015148"/></geometry></collision>
    <inertial><origin xyz="0.003071 0.004759 0.005028"/><mass value="0.01000"/><inertia ixx="2.9953e-07" ixy="0" ixz="0" iyy="2.9953e-07" iyz="0" izz="2.9953e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.044852 -0.008379 -0.031826" rpy="-1.756683 0.080909 1.698887"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.073756" rpy="-1.677752 -0.299097 0.026208"/>
    <axis xyz="0.955275 0.295671 0.005389"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.005752 -0.018547 -0.001991" rpy="0.018700 0.262356 -0.803748"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.046996 -0.003637 0.029545" rpy="1.393623 -0.080909 -1.442706"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.035143" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63275" upper="0.12804" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.020066" rpy="0.757884 -0.417527 0.706926"/>
    <axis xyz="-0.695043 0.683667 -0.222521"/>
    <limit lower="-0.92771" upper="0.05171" effort="2" velocity="4"/>
  </joint>
</robot>
