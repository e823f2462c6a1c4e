<?xml version="1.0"?>
<robot name="proc_jaw_9000500">
  <link name="palm">
    <visual><origin xyz="0.000773 -0.005974 -0.010659" rpy="2.775284 -0.369656 -0.626740"/><geometry><box size="0.106909 0.057769 0.024486"/></geometry></visual>
    <collision><origin xyz="0.000773 -0.005974 -0.010659" rpy="2.775284 -0.369656 -0.626740"/><geometry><box size="0.106909 0.057769 0.024486"/></geometry></collision>
    <inertial><origin xyz="0.000773 -0.005974 -0.010659"/><mass value="0.30000"/><inertia ixx="3.4288e-04" ixy="0" ixz="0" iyy="3.4288e-04" iyz="0" izz="3.4288e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.030622" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028256 0.014024 0.061245"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030622" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028256 0.014024 0.061245"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030622"/><mass value="0.03000"/><inertia ixx="1.1253e-05" ixy="0" ixz="0" iyy="1.1253e-05" iyz="0" izz="1.1253e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.030622" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028256 0.014024 0.061245"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030622" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028256 0.014024 0.061245"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030622"/><mass value="0.03000"/><inertia ixx="1.1253e-05" ixy="0" ixz="0" iyy="1.1253e-05" iyz="0" izz="1.1253e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.033545 -0.035562 -0.006910" rpy="2.748222 0.340521 0.806333"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03327" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.030327 0.010690 -0.037466" rpy="-2.748222 -0.340521 -2.335260"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03327" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
