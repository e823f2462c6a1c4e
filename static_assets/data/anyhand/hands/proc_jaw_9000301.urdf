<?xml version="1.0"?>
<robot name="proc_jaw_9000301">
  <link name="post">
    <visual><origin xyz="0.003080 0.010354 -0.032295" rpy="2.822479 -0.049364 2.704214"/><geometry><cylinder radius="0.023876" length="0.068108"/></geometry></visual>
    <collision><origin xyz="0.003080 0.010354 -0.032295" rpy="2.822479 -0.049364 2.704214"/><geometry><cylinder radius="0.023876" length="0.068108"/></geometry></collision>
    <inertial><origin xyz="0.003080 0.010354 -0.032295"/><mass value="0.50000"/><inertia ixx="9.2774e-04" ixy="0" ixz="0" iyy="9.2774e-04" iyz="0" izz="9.2774e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015599" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.104997 0.036412 0.031198"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015599" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.104997 0.036412 0.031198"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015599"/><mass value="0.30000"/><inertia ixx="3.3073e-04" ixy="0" ixz="0" iyy="3.3073e-04" iyz="0" izz="3.3073e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.024776" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.027694 0.008347 0.049553"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024776" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.027694 0.008347 0.049553"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024776"/><mass value="0.03000"/><inertia ixx="7.3665e-06" ixy="0" ixz="0" iyy="7.3665e-06" iyz="0" izz="7.3665e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.024776" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.027694 0.008347 0.049553"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024776" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.027694 0.008347 0.049553"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024776"/><mass value="0.03000"/><inertia ixx="7.3665e-06" ixy="0" ixz="0" iyy="7.3665e-06" iyz="0" izz="7.3665e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.822479 -0.049364 2.704214"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.006174 0.000000 0.032198" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03009" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.006174 0.000000 0.032198" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.03009" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
