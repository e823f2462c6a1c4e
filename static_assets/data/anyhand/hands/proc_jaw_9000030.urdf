<?xml version="1.0"?>
<robot name="proc_jaw_9000030">
  <link name="post">
    <visual><origin xyz="0.022357 0.025317 -0.093750" rpy="2.810080 0.100228 2.701097"/><geometry><cylinder radius="0.018922" length="0.199298"/></geometry></visual>
    <collision><origin xyz="0.022357 0.025317 -0.093750" rpy="2.810080 0.100228 2.701097"/><geometry><cylinder radius="0.018922" length="0.199298"/></geometry></collision>
    <inertial><origin xyz="0.022357 0.025317 -0.093750"/><mass value="0.50000"/><inertia ixx="7.9439e-03" ixy="0" ixz="0" iyy="7.9439e-03" iyz="0" izz="7.9439e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.020087 0.004851 0.003471" rpy="-1.402477 -0.149352 -1.359090"/><geometry><box size="0.131450 0.038668 0.041908"/></geometry></visual>
    <collision><origin xyz="0.020087 0.004851 0.003471" rpy="-1.402477 -0.149352 -1.359090"/><geometry><box size="0.131450 0.038668 0.041908"/></geometry></collision>
    <inertial><origin xyz="0.020087 0.004851 0.003471"/><mass value="0.30000"/><inertia ixx="5.1837e-04" ixy="0" ixz="0" iyy="5.1837e-04" iyz="0" izz="5.1837e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.015334 -0.018628 -0.018576" rpy="2.343470 -0.507554 -1.131185"/><geometry><box size="0.022580 0.015483 0.060901"/></geometry></visual>
    <collision><origin xyz="-0.015334 -0.018628 -0.018576" rpy="2.343470 -0.507554 -1.131185"/><geometry><box size="0.022580 0.015483 0.060901"/></geometry></collision>
    <inertial><origin xyz="-0.015334 -0.018628 -0.018576"/><mass value="0.03000"/><inertia ixx="1.1127e-05" ixy="0" ixz="0" iyy="1.1127e-05" iyz="0" izz="1.1127e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.014007 -0.020655 0.017447" rpy="-0.902821 0.389734 2.836917"/><geometry><box size="0.022580 0.015483 0.060901"/></geometry></visual>
    <collision><origin xyz="-0.014007 -0.020655 0.017447" rpy="-0.902821 0.389734 2.836917"/><geometry><box size="0.022580 0.015483 0.060901"/></geometry></collision>
    <inertial><origin xyz="-0.014007 -0.020655 0.017447"/><mass value="0.03000"/><inertia ixx="1.1127e-05" ixy="0" ixz="0" iyy="1.1127e-05" iyz="0" izz="1.1127e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.454918 -1.363767 -2.695946"/>
    <axis xyz="-0.031417 -0.542981 0.839157"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.001970 0.000253 0.000237" rpy="-2.466073 -0.397808 0.205452"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.050845 -0.035253 0.014063" rpy="-1.078992 -0.163877 2.384572"/>
    <axis xyz="-0.779796 0.017854 0.625779"/>
    <limit lower="-0.03700" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.039108 0.019353 0.005659" rpy="-0.456606 -0.877833 3.009016"/>
    <axis xyz="0.098737 -0.680351 -0.726205"/>
    <limit lower="0.00000" upper="0.03700" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.03700"/>
  </joint>
</robot>
