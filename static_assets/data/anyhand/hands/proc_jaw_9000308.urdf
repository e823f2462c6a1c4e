<?xml version="1.0"?>
<robot name="proc_jaw_9000308">
  <link name="post">
    <visual><origin xyz="0.002740 0.066657 -0.019741" rpy="1.920945 -0.596736 2.898100"/><geometry><cylinder radius="0.021322" length="0.139146"/></geometry></visual>
    <collision><origin xyz="0.002740 0.066657 -0.019741" rpy="1.920945 -0.596736 2.898100"/><geometry><cylinder radius="0.021322" length="0.139146"/></geometry></collision>
    <inertial><origin xyz="0.002740 0.066657 -0.019741"/><mass value="0.50000"/><inertia ixx="3.8723e-03" ixy="0" ixz="0" iyy="3.8723e-03" iyz="0" izz="3.8723e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018041" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.148562 0.050542 0.036081"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018041" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.148562 0.050542 0.036081"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018041"/><mass value="0.30000"/><inertia ixx="6.6212e-04" ixy="0" ixz="0" iyy="6.6212e-04" iyz="0" izz="6.6212e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.028394" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024344 0.010594 0.056788"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028394" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024344 0.010594 0.056788"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028394"/><mass value="0.03000"/><inertia ixx="9.6745e-06" ixy="0" ixz="0" iyy="9.6745e-06" iyz="0" izz="9.6745e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.028394" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024344 0.010594 0.056788"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028394" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024344 0.010594 0.056788"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028394"/><mass value="0.03000"/><inertia ixx="9.6745e-06" ixy="0" ixz="0" iyy="9.6745e-06" iyz="0" izz="9.6745e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.920945 -0.596736 2.898100"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.007297 0.000000 0.037081" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02508" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.007297 0.000000 0.037081" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.02508" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="-0.00000"/>
  </joint>
</robot>
