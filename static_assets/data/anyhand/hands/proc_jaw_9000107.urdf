<?xml version="1.0"?>
<robot name="proc_jaw_9000107">
  <link name="post">
    <visual><origin xyz="-0.004574 -0.095316 -0.006906" rpy="-1.933080 1.365682 2.738319"/><geometry><cylinder radius="0.017482" length="0.191351"/></geometry></visual>
    <collision><origin xyz="-0.004574 -0.095316 -0.006906" rpy="-1.933080 1.365682 2.738319"/><geometry><cylinder radius="0.017482" length="0.191351"/></geometry></collision>
    <inertial><origin xyz="-0.004574 -0.095316 -0.006906"/><mass value="0.50000"/><inertia ixx="7.3230e-03" ixy="0" ixz="0" iyy="7.3230e-03" iyz="0" izz="7.3230e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.011479 -0.019871 0.002813" rpy="-1.254416 -1.169032 -2.910399"/><geometry><box size="0.159356 0.047089 0.046240"/></geometry></visual>
    <collision><origin xyz="0.011479 -0.019871 0.002813" rpy="-1.254416 -1.169032 -2.910399"/><geometry><box size="0.159356 0.047089 0.046240"/></geometry></collision>
    <inertial><origin xyz="0.011479 -0.019871 0.002813"/><mass value="0.30000"/><inertia ixx="7.6183e-04" ixy="0" ixz="0" iyy="7.6183e-04" iyz="0" izz="7.6183e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.031393" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021375 0.012723 0.062787"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031393" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021375 0.012723 0.062787"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031393"/><mass value="0.03000"/><inertia ixx="1.1827e-05" ixy="0" ixz="0" iyy="1.1827e-05" iyz="0" izz="1.1827e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.009907 -0.022412 0.019624" rpy="-0.762115 0.527398 -2.240138"/><geometry><box size="0.021375 0.012723 0.062787"/></geometry></visual>
    <collision><origin xyz="0.009907 -0.022412 0.019624" rpy="-0.762115 0.527398 -2.240138"/><geometry><box size="0.021375 0.012723 0.062787"/></geometry></collision>
    <inertial><origin xyz="0.009907 -0.022412 0.019624"/><mass value="0.03000"/><inertia ixx="1.1827e-05" ixy="0" ixz="0" iyy="1.1827e-05" iyz="0" izz="1.1827e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000096 0.001992 0.000144" rpy="-1.875388 0.928012 1.138661"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.020272 -0.041350 0.013443" rpy="1.439368 -0.380769 0.572938"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.05990" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.026637 -0.039852 -0.001948" rpy="0.383028 0.503978 0.078599"/>
    <axis xyz="0.782905 -0.176317 -0.596634"/>
    <limit lower="0.00000" upper="0.05990" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
