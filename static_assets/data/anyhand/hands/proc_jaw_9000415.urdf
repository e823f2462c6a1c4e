<?xml version="1.0"?>
<robot name="proc_jaw_9000415">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015509" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.153867 0.030361 0.031019"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015509" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.153867 0.030361 0.031019"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015509"/><mass value="0.30000"/><inertia ixx="7.1025e-04" ixy="0" ixz="0" iyy="7.1025e-04" iyz="0" izz="7.1025e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.034395" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.023187 0.008492 0.068791"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034395" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.023187 0.008492 0.068791"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034395"/><mass value="0.03000"/><inertia ixx="1.4196e-05" ixy="0" ixz="0" iyy="1.4196e-05" iyz="0" izz="1.4196e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.034395" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.023187 0.008492 0.068791"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034395" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.023187 0.008492 0.068791"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034395"/><mass value="0.03000"/><inertia ixx="1.4196e-05" ixy="0" ixz="0" iyy="1.4196e-05" iyz="0" izz="1.4196e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.053467 0.000000 0.032019" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04722" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.053467 0.000000 0.032019" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04722" effort="2" velocity="4"/>
  </joint>
</robot>
