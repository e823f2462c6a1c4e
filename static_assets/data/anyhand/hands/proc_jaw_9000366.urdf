<?xml version="1.0"?>
<robot name="proc_jaw_9000366">
  <link name="palm">
    <visual><origin xyz="0.006712 0.009596 -0.004437" rpy="-1.933268 -0.040118 -0.595191"/><geometry><box size="0.149384 0.030550 0.025046"/></geometry></visual>
    <collision><origin xyz="0.006712 0.009596 -0.004437" rpy="-1.933268 -0.040118 -0.595191"/><geometry><box size="0.149384 0.030550 0.025046"/></geometry></collision>
    <inertial><origin xyz="0.006712 0.009596 -0.004437"/><mass value="0.30000"/><inertia ixx="6.6947e-04" ixy="0" ixz="0" iyy="6.6947e-04" iyz="0" izz="6.6947e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.037879" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015004 0.012304 0.075758"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037879" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015004 0.012304 0.075758"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037879"/><mass value="0.03000"/><inertia ixx="1.7218e-05" ixy="0" ixz="0" iyy="1.7218e-05" iyz="0" izz="1.7218e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.035243 0.003231 -0.013503" rpy="-2.266092 -0.980651 -0.873257"/><geometry><box size="0.015004 0.012304 0.075758"/></geometry></visual>
    <collision><origin xyz="0.035243 0.003231 -0.013503" rpy="-2.266092 -0.980651 -0.873257"/><geometry><box size="0.015004 0.012304 0.075758"/></geometry></collision>
    <inertial><origin xyz="0.035243 0.003231 -0.013503"/><mass value="0.03000"/><inertia ixx="1.7218e-05" ixy="0" ixz="0" iyy="1.7218e-05" iyz="0" izz="1.7218e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.020706 0.015391 -0.008901" rpy="3.028872 -1.206209 1.080974"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04152" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.007216 0.024525 -0.009555" rpy="2.572987 0.721268 0.831625"/>
    <axis xyz="-0.081181 -0.900457 -0.427302"/>
    <limit lower="0.00000" upper="0.04152" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
