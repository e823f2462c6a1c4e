<?xml version="1.0"?>
<robot name="proc_jaw_9000202">
  <link name="palm">
    <visual><origin xyz="-0.008601 -0.010862 -0.012630" rpy="-2.318635 0.137022 2.345794"/><geometry><box size="0.135340 0.058907 0.037496"/></geometry></visual>
    <collision><origin xyz="-0.008601 -0.010862 -0.012630" rpy="-2.318635 0.137022 2.345794"/><geometry><box size="0.135340 0.058907 0.037496"/></geometry></collision>
    <inertial><origin xyz="-0.008601 -0.010862 -0.012630"/><mass value="0.30000"/><inertia ixx="5.4950e-04" ixy="0" ixz="0" iyy="5.4950e-04" iyz="0" izz="5.4950e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.015420 0.033010 0.000039" rpy="-1.566884 -1.290262 0.433252"/><geometry><box size="0.017647 0.014038 0.072868"/></geometry></visual>
    <collision><origin xyz="-0.015420 0.033010 0.000039" rpy="-1.566884 -1.290262 0.433252"/><geometry><box size="0.017647 0.014038 0.072868"/></geometry></collision>
    <inertial><origin xyz="-0.015420 0.033010 0.000039"/><mass value="0.03000"/><inertia ixx="1.5929e-05" ixy="0" ixz="0" iyy="1.5929e-05" iyz="0" izz="1.5929e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.036434" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017647 0.014038 0.072868"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036434" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017647 0.014038 0.072868"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036434"/><mass value="0.03000"/><inertia ixx="1.5929e-05" ixy="0" ixz="0" iyy="1.5929e-05" iyz="0" izz="1.5929e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.023913 -0.015920 -0.027166" rpy="-0.669365 -0.356217 2.196494"/>
    <axis xyz="-0.870476 -0.406961 0.276867"/>
    <limit lower="-0.04774" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.011410 -0.028686 -0.024702" rpy="2.941548 0.812908 0.628789"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04774" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.00000"/>
  </joint>
</robot>
