<?xml version="1.0"?>
<robot name="proc_jaw_9000283">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.024131" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.100405 0.032542 0.048262"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024131" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.100405 0.032542 0.048262"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024131"/><mass value="0.30000"/><inertia ixx="3.0243e-04" ixy="0" ixz="0" iyy="3.0243e-04" iyz="0" izz="3.0243e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.028952" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018240 0.015083 0.057905"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028952" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018240 0.015083 0.057905"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028952"/><mass value="0.03000"/><inertia ixx="1.0059e-05" ixy="0" ixz="0" iyy="1.0059e-05" iyz="0" izz="1.0059e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.028952" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018240 0.015083 0.057905"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028952" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018240 0.015083 0.057905"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028952"/><mass value="0.03000"/><inertia ixx="1.0059e-05" ixy="0" ixz="0" iyy="1.0059e-05" iyz="0" izz="1.0059e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.034798 0.000000 0.049262" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.02526" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.034798 0.000000 0.049262" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02526" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.00000"/>
  </joint>
</robot>
