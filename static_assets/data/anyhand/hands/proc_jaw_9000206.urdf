<?xml version="1.0"?>
<robot name="proc_jaw_9000206">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.022809" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.145051 0.038958 0.045618"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022809" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.145051 0.038958 0.045618"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022809"/><mass value="0.30000"/><inertia ixx="6.3119e-04" ixy="0" ixz="0" iyy="6.3119e-04" iyz="0" izz="6.3119e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.021990" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018583 0.008709 0.043979"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021990" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018583 0.008709 0.043979"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021990"/><mass value="0.03000"/><inertia ixx="5.8025e-06" ixy="0" ixz="0" iyy="5.8025e-06" iyz="0" izz="5.8025e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.021990" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018583 0.008709 0.043979"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021990" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018583 0.008709 0.043979"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021990"/><mass value="0.03000"/><inertia ixx="5.8025e-06" ixy="0" ixz="0" iyy="5.8025e-06" iyz="0" izz="5.8025e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.077743 0.046074 0.011998" rpy="-2.160015 -1.148455 0.233779"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.039148 0.000000 0.046618" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.03279" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.006354 0.000000 0.046618" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03279" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.03279"/>
  </joint>
</robot>
