<?xml version="1.0"?>
<robot name="proc_jaw_9000439">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020266" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.151726 0.050682 0.040533"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020266" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.151726 0.050682 0.040533"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020266"/><mass value="0.30000"/><inertia ixx="6.9062e-04" ixy="0" ixz="0" iyy="6.9062e-04" iyz="0" izz="6.9062e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.025957" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019518 0.015015 0.051913"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025957" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019518 0.015015 0.051913"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025957"/><mass value="0.03000"/><inertia ixx="8.0849e-06" ixy="0" ixz="0" iyy="8.0849e-06" iyz="0" izz="8.0849e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.018938 0.014039 0.010864" rpy="1.138300 -0.052685 2.233017"/><geometry><box size="0.019518 0.015015 0.051913"/></geometry></visual>
    <collision><origin xyz="0.018938 0.014039 0.010864" rpy="1.138300 -0.052685 2.233017"/><geometry><box size="0.019518 0.015015 0.051913"/></geometry></collision>
    <inertial><origin xyz="0.018938 0.014039 0.010864"/><mass value="0.03000"/><inertia ixx="8.0849e-06" ixy="0" ixz="0" iyy="8.0849e-06" iyz="0" izz="8.0849e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.009508 0.000000 0.041533" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.05187" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.061377 0.000000 0.041533" rpy="0.912178 -0.817715 -1.114814"/>
    <axis xyz="0.301147 0.295421 -0.906662"/>
    <limit lower="0.00000" upper="0.05187" effort="2" velocity="4"/>
  </joint>
</robot>
