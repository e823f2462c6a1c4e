<?xml version="1.0"?>
<robot name="proc_jaw_9000297">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012594" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.106228 0.031561 0.025188"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012594" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.106228 0.031561 0.025188"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012594"/><mass value="0.30000"/><inertia ixx="3.3853e-04" ixy="0" ixz="0" iyy="3.3853e-04" iyz="0" izz="3.3853e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.022122" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018510 0.013234 0.044244"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022122" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018510 0.013234 0.044244"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022122"/><mass value="0.03000"/><inertia ixx="5.8727e-06" ixy="0" ixz="0" iyy="5.8727e-06" iyz="0" izz="5.8727e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.010380 0.003228 0.019267" rpy="0.214221 0.470528 -2.995725"/><geometry><box size="0.018510 0.013234 0.044244"/></geometry></visual>
    <collision><origin xyz="-0.010380 0.003228 0.019267" rpy="0.214221 0.470528 -2.995725"/><geometry><box size="0.018510 0.013234 0.044244"/></geometry></collision>
    <inertial><origin xyz="-0.010380 0.003228 0.019267"/><mass value="0.03000"/><inertia ixx="5.8727e-06" ixy="0" ixz="0" iyy="5.8727e-06" iyz="0" izz="5.8727e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.038325 0.000000 0.026188" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02971" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.038325 0.000000 0.026188" rpy="0.166020 0.488373 -1.623674"/>
    <axis xyz="-0.046675 0.980774 -0.189484"/>
    <limit lower="0.00000" upper="0.02971" effort="2" velocity="4"/>
  </joint>
</robot>
