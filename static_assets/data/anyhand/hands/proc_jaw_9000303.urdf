<?xml version="1.0"?>
<robot name="proc_jaw_9000303">
  <link name="post">
    <visual><origin xyz="0.031986 0.091518 0.019779" rpy="-1.103451 1.111062 0.088480"/><geometry><cylinder radius="0.016354" length="0.197888"/></geometry></visual>
    <collision><origin xyz="0.031986 0.091518 0.019779" rpy="-1.103451 1.111062 0.088480"/><geometry><cylinder radius="0.016354" length="0.197888"/></geometry></collision>
    <inertial><origin xyz="0.031986 0.091518 0.019779"/><mass value="0.50000"/><inertia ixx="7.8319e-03" ixy="0" ixz="0" iyy="7.8319e-03" iyz="0" izz="7.8319e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.006244 -0.001893 0.012375" rpy="0.443884 0.202772 0.875868"/><geometry><box size="0.133850 0.047689 0.027980"/></geometry></visual>
    <collision><origin xyz="0.006244 -0.001893 0.012375" rpy="0.443884 0.202772 0.875868"/><geometry><box size="0.133850 0.047689 0.027980"/></geometry></collision>
    <inertial><origin xyz="0.006244 -0.001893 0.012375"/><mass value="0.30000"/><inertia ixx="5.3747e-04" ixy="0" ixz="0" iyy="5.3747e-04" iyz="0" izz="5.3747e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.027999" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016256 0.012741 0.055997"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027999" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016256 0.012741 0.055997"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027999"/><mass value="0.03000"/><inertia ixx="9.4071e-06" ixy="0" ixz="0" iyy="9.4071e-06" iyz="0" izz="9.4071e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.027999" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016256 0.012741 0.055997"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027999" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016256 0.012741 0.055997"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027999"/><mass value="0.03000"/><inertia ixx="9.4071e-06" ixy="0" ixz="0" iyy="9.4071e-06" iyz="0" izz="9.4071e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.103451 1.111062 0.088480"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="2.989820 0.462645 -0.776648"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.048663 0.038937 0.014164" rpy="-0.223845 0.434164 -0.790402"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04859" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.007684 -0.010218 0.027321" rpy="0.223845 -0.434164 2.351190"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04859" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.04859"/>
  </joint>
</robot>
