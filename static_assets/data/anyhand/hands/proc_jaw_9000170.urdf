<?xml version="1.0"?>
<robot name="proc_jaw_9000170">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.029900" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016789" length="0.059801"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029900" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016789" length="0.059801"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029900"/><mass value="0.50000"/><inertia ixx="7.1522e-04" ixy="0" ixz="0" iyy="7.1522e-04" iyz="0" izz="7.1522e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.017532 -0.004379 -0.001589" rpy="1.925882 1.316174 1.670536"/><geometry><box size="0.128824 0.045670 0.036280"/></geometry></visual>
    <collision><origin xyz="0.017532 -0.004379 -0.001589" rpy="1.925882 1.316174 1.670536"/><geometry><box size="0.128824 0.045670 0.036280"/></geometry></collision>
    <inertial><origin xyz="0.017532 -0.004379 -0.001589"/><mass value="0.30000"/><inertia ixx="4.9787e-04" ixy="0" ixz="0" iyy="4.9787e-04" iyz="0" izz="4.9787e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.025375" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018482 0.009951 0.050749"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025375" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018482 0.009951 0.050749"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025375"/><mass value="0.03000"/><inertia ixx="7.7264e-06" ixy="0" ixz="0" iyy="7.7264e-06" iyz="0" izz="7.7264e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.017724 0.000480 -0.018152" rpy="2.874378 0.735214 -0.414610"/><geometry><box size="0.018482 0.009951 0.050749"/></geometry></visual>
    <collision><origin xyz="-0.017724 0.000480 -0.018152" rpy="2.874378 0.735214 -0.414610"/><geometry><box size="0.018482 0.009951 0.050749"/></geometry></collision>
    <inertial><origin xyz="-0.017724 0.000480 -0.018152"/><mass value="0.03000"/><inertia ixx="7.7264e-06" ixy="0" ixz="0" iyy="7.7264e-06" iyz="0" izz="7.7264e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="1.222831 1.311068 3.043777"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.035855 -0.007252 -0.010015" rpy="-1.661039 0.238419 -1.836959"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.03653" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.037121 -0.019904 0.038838" rpy="-1.476895 -0.002355 2.102777"/>
    <axis xyz="0.226434 0.954135 -0.195840"/>
    <limit lower="0.00000" upper="0.03653" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.03653"/>
  </joint>
</robot>
