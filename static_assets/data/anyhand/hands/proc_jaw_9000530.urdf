<?xml version="1.0"?>
<robot name="proc_jaw_9000530">
  <link name="palm">
    <visual><origin xyz="-0.017091 0.009075 -0.004284" rpy="1.802313 -0.341948 -2.137819"/><geometry><box size="0.152381 0.040892 0.039639"/></geometry></visual>
    <collision><origin xyz="-0.017091 0.009075 -0.004284" rpy="1.802313 -0.341948 -2.137819"/><geometry><box size="0.152381 0.040892 0.039639"/></geometry></collision>
    <inertial><origin xyz="-0.017091 0.009075 -0.004284"/><mass value="0.30000"/><inertia ixx="6.9660e-04" ixy="0" ixz="0" iyy="6.9660e-04" iyz="0" izz="6.9660e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.028685" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028251 0.014617 0.057371"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028685" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028251 0.014617 0.057371"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028685"/><mass value="0.03000"/><inertia ixx="9.8742e-06" ixy="0" ixz="0" iyy="9.8742e-06" iyz="0" izz="9.8742e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.028685" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028251 0.014617 0.057371"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028685" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028251 0.014617 0.057371"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028685"/><mass value="0.03000"/><inertia ixx="9.8742e-06" ixy="0" ixz="0" iyy="9.8742e-06" iyz="0" izz="9.8742e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.057419 -0.016530 0.006042" rpy="2.143409 1.160412 -1.525059"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03491" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.012669 0.053746 -0.023612" rpy="-2.143409 -1.160412 1.616534"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03491" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
