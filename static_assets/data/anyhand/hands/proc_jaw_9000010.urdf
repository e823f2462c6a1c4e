<?xml version="1.0"?>
<robot name="proc_jaw_9000010">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.086213" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015349" length="0.172426"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.086213" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015349" length="0.172426"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.086213"/><mass value="0.50000"/><inertia ixx="5.9462e-03" ixy="0" ixz="0" iyy="5.9462e-03" iyz="0" izz="5.9462e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.018393 -0.011922 0.000068" rpy="1.473157 -1.539079 1.093279"/><geometry><box size="0.104926 0.034916 0.043838"/></geometry></visual>
    <collision><origin xyz="0.018393 -0.011922 0.000068" rpy="1.473157 -1.539079 1.093279"/><geometry><box size="0.104926 0.034916 0.043838"/></geometry></collision>
    <inertial><origin xyz="0.018393 -0.011922 0.000068"/><mass value="0.30000"/><inertia ixx="3.3028e-04" ixy="0" ixz="0" iyy="3.3028e-04" iyz="0" izz="3.3028e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.037851" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016850 0.015584 0.075702"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037851" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016850 0.015584 0.075702"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037851"/><mass value="0.03000"/><inertia ixx="1.7192e-05" ixy="0" ixz="0" iyy="1.7192e-05" iyz="0" izz="1.7192e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.037851" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016850 0.015584 0.075702"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037851" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016850 0.015584 0.075702"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037851"/><mass value="0.03000"/><inertia ixx="1.7192e-05" ixy="0" ixz="0" iyy="1.7192e-05" iyz="0" izz="1.7192e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="1.576480 0.995682 -0.026797"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.038162 -0.023351 0.036941" rpy="1.567703 0.031566 0.995591"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02703" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.037088 -0.025426 -0.036663" rpy="-1.567703 -0.031566 -2.146001"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02703" effort="2" velocity="4"/>
  </joint>
</robot>
