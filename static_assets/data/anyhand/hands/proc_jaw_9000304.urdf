<?xml version="1.0"?>
<robot name="proc_jaw_9000304">
  <link name="post">
    <visual><origin xyz="-0.054900 0.002721 0.020638" rpy="-1.041583 -0.800667 1.123801"/><geometry><cylinder radius="0.022970" length="0.117428"/></geometry></visual>
    <collision><origin xyz="-0.054900 0.002721 0.020638" rpy="-1.041583 -0.800667 1.123801"/><geometry><cylinder radius="0.022970" length="0.117428"/></geometry></collision>
    <inertial><origin xyz="-0.054900 0.002721 0.020638"/><mass value="0.50000"/><inertia ixx="2.7579e-03" ixy="0" ixz="0" iyy="2.7579e-03" iyz="0" izz="2.7579e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.008563 -0.006832 0.012202" rpy="-0.729733 0.057595 2.308473"/><geometry><box size="0.155373 0.043012 0.032796"/></geometry></visual>
    <collision><origin xyz="-0.008563 -0.006832 0.012202" rpy="-0.729733 0.057595 2.308473"/><geometry><box size="0.155373 0.043012 0.032796"/></geometry></collision>
    <inertial><origin xyz="-0.008563 -0.006832 0.012202"/><mass value="0.30000"/><inertia ixx="7.2423e-04" ixy="0" ixz="0" iyy="7.2423e-04" iyz="0" izz="7.2423e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.037763" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019102 0.014565 0.075527"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037763" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019102 0.014565 0.075527"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037763"/><mass value="0.03000"/><inertia ixx="1.7113e-05" ixy="0" ixz="0" iyy="1.7113e-05" iyz="0" izz="1.7113e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.033917 0.014239 0.008541" rpy="-0.976187 -1.155179 -1.727353"/><geometry><box size="0.019102 0.014565 0.075527"/></geometry></visual>
    <collision><origin xyz="0.033917 0.014239 0.008541" rpy="-0.976187 -1.155179 -1.727353"/><geometry><box size="0.019102 0.014565 0.075527"/></geometry></collision>
    <inertial><origin xyz="0.033917 0.014239 0.008541"/><mass value="0.03000"/><inertia ixx="1.7113e-05" ixy="0" ixz="0" iyy="1.7113e-05" iyz="0" izz="1.7113e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.041583 -0.800667 1.123801"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="2.631179 -0.549446 0.906484"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.023881 -0.007222 0.024614" rpy="-0.077204 -0.728251 0.789118"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03419" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.011416 -0.020938 0.025682" rpy="2.316487 -0.826069 -1.784476"/>
    <axis xyz="0.435172 -0.835921 -0.334457"/>
    <limit lower="0.00000" upper="0.03419" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
