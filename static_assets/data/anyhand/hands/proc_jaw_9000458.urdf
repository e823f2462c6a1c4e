<?xml version="1.0"?>
<robot name="proc_jaw_9000458">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.011915 0.000935 0.008972" rpy="-0.914083 0.182624 -1.353357"/><geometry><box size="0.127736 0.043917 0.029889"/></geometry></visual>
    <collision><origin xyz="0.011915 0.000935 0.008972" rpy="-0.914083 0.182624 -1.353357"/><geometry><box size="0.127736 0.043917 0.029889"/></geometry></collision>
    <inertial><origin xyz="0.011915 0.000935 0.008972"/><mass value="0.30000"/><inertia ixx="4.8950e-04" ixy="0" ixz="0" iyy="4.8950e-04" iyz="0" izz="4.8950e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.023707" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017197 0.008098 0.047414"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023707" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017197 0.008098 0.047414"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023707"/><mass value="0.03000"/><inertia ixx="6.7442e-06" ixy="0" ixz="0" iyy="6.7442e-06" iyz="0" izz="6.7442e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.023707" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017197 0.008098 0.047414"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023707" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017197 0.008098 0.047414"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023707"/><mass value="0.03000"/><inertia ixx="6.7442e-06" ixy="0" ixz="0" iyy="6.7442e-06" iyz="0" izz="6.7442e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.006304 0.000782 0.033063" rpy="-2.254070 -0.324866 -1.399170"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.032103 -0.031905 0.012144" rpy="-0.293750 -0.892802 -2.692775"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02919" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.017151 0.035772 0.024945" rpy="0.293750 0.892802 0.448817"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02919" effort="2" velocity="4"/>
  </joint>
</robot>
