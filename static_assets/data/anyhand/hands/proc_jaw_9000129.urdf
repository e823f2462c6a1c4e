<?xml version="1.0"?>
<robot name="proc_jaw_9000129">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014398" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.132225 0.057995 0.028797"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014398" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.132225 0.057995 0.028797"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014398"/><mass value="0.30000"/><inertia ixx="5.2451e-04" ixy="0" ixz="0" iyy="5.2451e-04" iyz="0" izz="5.2451e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.027404 0.020635 0.011033" rpy="0.967907 -1.000374 2.741356"/><geometry><box size="0.016673 0.008029 0.072070"/></geometry></visual>
    <collision><origin xyz="0.027404 0.020635 0.011033" rpy="0.967907 -1.000374 2.741356"/><geometry><box size="0.016673 0.008029 0.072070"/></geometry></collision>
    <inertial><origin xyz="0.027404 0.020635 0.011033"/><mass value="0.03000"/><inertia ixx="1.5582e-05" ixy="0" ixz="0" iyy="1.5582e-05" iyz="0" izz="1.5582e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.010890 0.011107 -0.032505" rpy="2.801789 -0.295230 -3.054708"/><geometry><box size="0.016673 0.008029 0.072070"/></geometry></visual>
    <collision><origin xyz="-0.010890 0.011107 -0.032505" rpy="2.801789 -0.295230 -3.054708"/><geometry><box size="0.016673 0.008029 0.072070"/></geometry></collision>
    <inertial><origin xyz="-0.010890 0.011107 -0.032505"/><mass value="0.03000"/><inertia ixx="1.5582e-05" ixy="0" ixz="0" iyy="1.5582e-05" iyz="0" izz="1.5582e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.006014 0.000000 0.029797" rpy="1.079788 -0.864045 0.872349"/>
    <axis xyz="0.417562 -0.792342 0.444788"/>
    <limit lower="0.00000" upper="0.03696" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.042972 0.000000 0.029797" rpy="2.812314 0.307010 -1.586321"/>
    <axis xyz="-0.014798 -0.947679 -0.318882"/>
    <limit lower="0.00000" upper="0.03696" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.03696"/>
  </joint>
</robot>
