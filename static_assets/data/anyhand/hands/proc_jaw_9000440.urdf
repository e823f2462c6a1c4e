<?xml version="1.0"?>
<robot name="proc_jaw_9000440">
  <link name="palm">
    <visual><origin xyz="0.001427 -0.012797 -0.003328" rpy="1.838894 0.334102 0.200912"/><geometry><box size="0.126764 0.046532 0.026598"/></geometry></visual>
    <collision><origin xyz="0.001427 -0.012797 -0.003328" rpy="1.838894 0.334102 0.200912"/><geometry><box size="0.126764 0.046532 0.026598"/></geometry></collision>
    <inertial><origin xyz="0.001427 -0.012797 -0.003328"/><mass value="0.30000"/><inertia ixx="4.8207e-04" ixy="0" ixz="0" iyy="4.8207e-04" iyz="0" izz="4.8207e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.029982" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021155 0.011379 0.059965"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029982" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021155 0.011379 0.059965"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029982"/><mass value="0.03000"/><inertia ixx="1.0787e-05" ixy="0" ixz="0" iyy="1.0787e-05" iyz="0" izz="1.0787e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.007959 0.023120 -0.017351" rpy="2.529177 0.785213 -2.021513"/><geometry><box size="0.021155 0.011379 0.059965"/></geometry></visual>
    <collision><origin xyz="-0.007959 0.023120 -0.017351" rpy="2.529177 0.785213 -2.021513"/><geometry><box size="0.021155 0.011379 0.059965"/></geometry></collision>
    <inertial><origin xyz="-0.007959 0.023120 -0.017351"/><mass value="0.03000"/><inertia ixx="1.0787e-05" ixy="0" ixz="0" iyy="1.0787e-05" iyz="0" izz="1.0787e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.010080 -0.025106 -0.009428" rpy="-2.222655 1.145598 2.645174"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03929" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.004156 -0.028005 -0.004385" rpy="-2.011401 0.539612 0.605325"/>
    <axis xyz="0.913579 0.009372 -0.406553"/>
    <limit lower="-0.03929" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="-0.00000"/>
  </joint>
</robot>
