<?xml version="1.0"?>
<robot name="proc_jaw_9000462">
  <link name="palm">
    <visual><origin xyz="0.002475 0.013889 -0.003604" rpy="1.919556 0.760911 -3.072279"/><geometry><box size="0.133246 0.031581 0.029122"/></geometry></visual>
    <collision><origin xyz="0.002475 0.013889 -0.003604" rpy="1.919556 0.760911 -3.072279"/><geometry><box size="0.133246 0.031581 0.029122"/></geometry></collision>
    <inertial><origin xyz="0.002475 0.013889 -0.003604"/><mass value="0.30000"/><inertia ixx="5.3263e-04" ixy="0" ixz="0" iyy="5.3263e-04" iyz="0" izz="5.3263e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.007453 0.021071 -0.012001" rpy="2.764004 -1.036866 1.662566"/><geometry><box size="0.017770 0.011638 0.050738"/></geometry></visual>
    <collision><origin xyz="0.007453 0.021071 -0.012001" rpy="2.764004 -1.036866 1.662566"/><geometry><box size="0.017770 0.011638 0.050738"/></geometry></collision>
    <inertial><origin xyz="0.007453 0.021071 -0.012001"/><mass value="0.03000"/><inertia ixx="7.7230e-06" ixy="0" ixz="0" iyy="7.7230e-06" iyz="0" izz="7.7230e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.024243 -0.007340 0.001407" rpy="-1.501297 0.645358 -1.822938"/><geometry><box size="0.017770 0.011638 0.050738"/></geometry></visual>
    <collision><origin xyz="0.024243 -0.007340 0.001407" rpy="-1.501297 0.645358 -1.822938"/><geometry><box size="0.017770 0.011638 0.050738"/></geometry></collision>
    <inertial><origin xyz="0.024243 -0.007340 0.001407"/><mass value="0.03000"/><inertia ixx="7.7230e-06" ixy="0" ixz="0" iyy="7.7230e-06" iyz="0" izz="7.7230e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.000528 0.028340 -0.012847" rpy="-2.562318 0.774463 2.790011"/>
    <axis xyz="0.954728 -0.230845 0.187629"/>
    <limit lower="0.00000" upper="0.04732" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.044959 0.031498 0.030570" rpy="-3.073647 0.224430 1.087835"/>
    <axis xyz="0.216943 0.563735 -0.796956"/>
    <limit lower="-0.04732" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
