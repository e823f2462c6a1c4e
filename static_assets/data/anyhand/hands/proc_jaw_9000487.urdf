<?xml version="1.0"?>
<robot name="proc_jaw_9000487">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.028788" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021360" length="0.057576"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028788" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021360" length="0.057576"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028788"/><mass value="0.50000"/><inertia ixx="6.6300e-04" ixy="0" ixz="0" iyy="6.6300e-04" iyz="0" izz="6.6300e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.011241" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.141214 0.047428 0.022482"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011241" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.141214 0.047428 0.022482"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011241"/><mass value="0.30000"/><inertia ixx="5.9824e-04" ixy="0" ixz="0" iyy="5.9824e-04" iyz="0" izz="5.9824e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.020960" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018612 0.010936 0.041921"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020960" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018612 0.010936 0.041921"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020960"/><mass value="0.03000"/><inertia ixx="5.2721e-06" ixy="0" ixz="0" iyy="5.2721e-06" iyz="0" izz="5.2721e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.004479 -0.018021 0.009722" rpy="-0.502380 1.013134 -1.901815"/><geometry><box size="0.018612 0.010936 0.041921"/></geometry></visual>
    <collision><origin xyz="0.004479 -0.018021 0.009722" rpy="-0.502380 1.013134 -1.901815"/><geometry><box size="0.018612 0.010936 0.041921"/></geometry></collision>
    <inertial><origin xyz="0.004479 -0.018021 0.009722"/><mass value="0.03000"/><inertia ixx="5.2721e-06" ixy="0" ixz="0" iyy="5.2721e-06" iyz="0" izz="5.2721e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.058832 0.000000 0.023482" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.05136" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.058832 0.000000 0.023482" rpy="-1.076081 -0.215340 -2.964609"/>
    <axis xyz="-0.961644 -0.101532 0.254819"/>
    <limit lower="0.00000" upper="0.05136" effort="2" velocity="4"/>
  </joint>
</robot>
