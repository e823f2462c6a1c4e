<?xml version="1.0"?>
<robot name="proc_jaw_9000380">
  <link name="palm">
    <visual><origin xyz="-0.005473 -0.010271 0.004584" rpy="1.191046 -0.151065 -0.429574"/><geometry><box size="0.101893 0.034845 0.025016"/></geometry></visual>
    <collision><origin xyz="-0.005473 -0.010271 0.004584" rpy="1.191046 -0.151065 -0.429574"/><geometry><box size="0.101893 0.034845 0.025016"/></geometry></collision>
    <inertial><origin xyz="-0.005473 -0.010271 0.004584"/><mass value="0.30000"/><inertia ixx="3.1147e-04" ixy="0" ixz="0" iyy="3.1147e-04" iyz="0" izz="3.1147e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.026538" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026437 0.011537 0.053075"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026538" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026437 0.011537 0.053075"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026538"/><mass value="0.03000"/><inertia ixx="8.4510e-06" ixy="0" ixz="0" iyy="8.4510e-06" iyz="0" izz="8.4510e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.026538" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026437 0.011537 0.053075"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026538" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026437 0.011537 0.053075"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026538"/><mass value="0.03000"/><inertia ixx="8.4510e-06" ixy="0" ixz="0" iyy="8.4510e-06" iyz="0" izz="8.4510e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.021086 -0.036237 0.014971" rpy="0.389657 1.163461 -1.639799"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02836" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.018365 -0.018164 0.008365" rpy="-0.389657 -1.163461 1.501793"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02836" effort="2" velocity="4"/>
  </joint>
</robot>
