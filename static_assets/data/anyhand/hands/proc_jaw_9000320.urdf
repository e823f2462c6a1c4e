<?xml version="1.0"?>
<robot name="proc_jaw_9000320">
  <link name="palm">
    <visual><origin xyz="-0.004469 -0.015456 -0.014014" rpy="-2.391961 -0.457119 -2.980355"/><geometry><box size="0.109992 0.045483 0.042673"/></geometry></visual>
    <collision><origin xyz="-0.004469 -0.015456 -0.014014" rpy="-2.391961 -0.457119 -2.980355"/><geometry><box size="0.109992 0.045483 0.042673"/></geometry></collision>
    <inertial><origin xyz="-0.004469 -0.015456 -0.014014"/><mass value="0.30000"/><inertia ixx="3.6295e-04" ixy="0" ixz="0" iyy="3.6295e-04" iyz="0" izz="3.6295e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.028548 -0.018465 -0.000456" rpy="1.584268 0.096508 -0.995374"/><geometry><box size="0.026138 0.015238 0.068004"/></geometry></visual>
    <collision><origin xyz="-0.028548 -0.018465 -0.000456" rpy="1.584268 0.096508 -0.995374"/><geometry><box size="0.026138 0.015238 0.068004"/></geometry></collision>
    <inertial><origin xyz="-0.028548 -0.018465 -0.000456"/><mass value="0.03000"/><inertia ixx="1.3874e-05" ixy="0" ixz="0" iyy="1.3874e-05" iyz="0" izz="1.3874e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.034002" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026138 0.015238 0.068004"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034002" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026138 0.015238 0.068004"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034002"/><mass value="0.03000"/><inertia ixx="1.3874e-05" ixy="0" ixz="0" iyy="1.3874e-05" iyz="0" izz="1.3874e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.041699 -0.036931 -0.012463" rpy="-0.459992 -1.121527 0.577507"/>
    <axis xyz="-0.041131 0.088164 -0.995256"/>
    <limit lower="0.00000" upper="0.02713" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.023403 -0.026342 -0.044905" rpy="-2.549905 0.657843 2.121876"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.02713" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="-0.00000"/>
  </joint>
</robot>
