<?xml version="1.0"?>
<robot name="proc_jaw_9000395">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.023761" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.146385 0.043180 0.047522"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023761" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.146385 0.043180 0.047522"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023761"/><mass value="0.30000"/><inertia ixx="6.4285e-04" ixy="0" ixz="0" iyy="6.4285e-04" iyz="0" izz="6.4285e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.023998 0.012519 0.009795" rpy="1.223340 -0.036501 2.064843"/><geometry><box size="0.026848 0.010914 0.057570"/></geometry></visual>
    <collision><origin xyz="0.023998 0.012519 0.009795" rpy="1.223340 -0.036501 2.064843"/><geometry><box size="0.026848 0.010914 0.057570"/></geometry></collision>
    <inertial><origin xyz="0.023998 0.012519 0.009795"/><mass value="0.03000"/><inertia ixx="9.9430e-06" ixy="0" ixz="0" iyy="9.9430e-06" iyz="0" izz="9.9430e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.028785" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026848 0.010914 0.057570"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028785" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026848 0.010914 0.057570"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028785"/><mass value="0.03000"/><inertia ixx="9.9430e-06" ixy="0" ixz="0" iyy="9.9430e-06" iyz="0" izz="9.9430e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.037215 0.000000 0.048522" rpy="0.906876 -0.985777 2.109962"/>
    <axis xyz="0.283519 0.191675 -0.939616"/>
    <limit lower="0.00000" upper="0.02976" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.037215 0.000000 0.048522" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02976" effort="2" velocity="4"/>
  </joint>
</robot>
