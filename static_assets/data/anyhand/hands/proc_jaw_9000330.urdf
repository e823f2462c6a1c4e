<?xml version="1.0"?>
<robot name="proc_jaw_9000330">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.115511" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017097" length="0.231022"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.115511" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017097" length="0.231022"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.115511"/><mass value="0.50000"/><inertia ixx="1.0674e-02" ixy="0" ixz="0" iyy="1.0674e-02" iyz="0" izz="1.0674e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.008392 0.013006 -0.003101" rpy="1.907066 0.933106 2.842353"/><geometry><box size="0.159590 0.052518 0.031572"/></geometry></visual>
    <collision><origin xyz="0.008392 0.013006 -0.003101" rpy="1.907066 0.933106 2.842353"/><geometry><box size="0.159590 0.052518 0.031572"/></geometry></collision>
    <inertial><origin xyz="0.008392 0.013006 -0.003101"/><mass value="0.30000"/><inertia ixx="7.6407e-04" ixy="0" ixz="0" iyy="7.6407e-04" iyz="0" izz="7.6407e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.005619 -0.031790 0.005199" rpy="1.156113 -1.165115 0.559310"/><geometry><box size="0.018414 0.008690 0.065398"/></geometry></visual>
    <collision><origin xyz="0.005619 -0.031790 0.005199" rpy="1.156113 -1.165115 0.559310"/><geometry><box size="0.018414 0.008690 0.065398"/></geometry></collision>
    <inertial><origin xyz="0.005619 -0.031790 0.005199"/><mass value="0.03000"/><inertia ixx="1.2831e-05" ixy="0" ixz="0" iyy="1.2831e-05" iyz="0" izz="1.2831e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.032699" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018414 0.008690 0.065398"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032699" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018414 0.008690 0.065398"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032699"/><mass value="0.03000"/><inertia ixx="1.2831e-05" ixy="0" ixz="0" iyy="1.2831e-05" iyz="0" izz="1.2831e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.336732 0.560514 0.736448"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.013706 0.027949 -0.011497" rpy="2.955856 -0.550064 -0.238392"/>
    <axis xyz="0.926593 0.104706 -0.361196"/>
    <limit lower="-0.02643" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.020926 0.025722 -0.001301" rpy="1.810585 -0.596798 2.432007"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02643" effort="2" velocity="4"/>
  </joint>
</robot>
