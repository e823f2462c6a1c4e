<?xml version="1.0"?>
<robot name="proc_jaw_9000471">
  <link name="palm">
    <visual><origin xyz="0.015844 0.017035 0.002704" rpy="1.453822 -0.146046 2.409502"/><geometry><box size="0.143261 0.040678 0.046841"/></geometry></visual>
    <collision><origin xyz="0.015844 0.017035 0.002704" rpy="1.453822 -0.146046 2.409502"/><geometry><box size="0.143261 0.040678 0.046841"/></geometry></collision>
    <inertial><origin xyz="0.015844 0.017035 0.002704"/><mass value="0.30000"/><inertia ixx="6.1571e-04" ixy="0" ixz="0" iyy="6.1571e-04" iyz="0" izz="6.1571e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.023325" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.025688 0.013141 0.046650"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023325" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.025688 0.013141 0.046650"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023325"/><mass value="0.03000"/><inertia ixx="6.5287e-06" ixy="0" ixz="0" iyy="6.5287e-06" iyz="0" izz="6.5287e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.023325" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.025688 0.013141 0.046650"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023325" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.025688 0.013141 0.046650"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023325"/><mass value="0.03000"/><inertia ixx="6.5287e-06" ixy="0" ixz="0" iyy="6.5287e-06" iyz="0" izz="6.5287e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.007257 0.070403 0.013359" rpy="0.900077 1.383942 1.730215"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04527" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.071985 -0.000810 -0.002312" rpy="-0.900077 -1.383942 -1.411377"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.04527" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
