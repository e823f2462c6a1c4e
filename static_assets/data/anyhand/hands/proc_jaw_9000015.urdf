<?xml version="1.0"?>
<robot name="proc_jaw_9000015">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017663" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.107157 0.046618 0.035326"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017663" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.107157 0.046618 0.035326"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017663"/><mass value="0.30000"/><inertia ixx="3.4448e-04" ixy="0" ixz="0" iyy="3.4448e-04" iyz="0" izz="3.4448e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000250 0.016867 -0.015973" rpy="-2.335736 0.119322 -0.128573"/><geometry><box size="0.028470 0.010586 0.046463"/></geometry></visual>
    <collision><origin xyz="0.000250 0.016867 -0.015973" rpy="-2.335736 0.119322 -0.128573"/><geometry><box size="0.028470 0.010586 0.046463"/></geometry></collision>
    <inertial><origin xyz="0.000250 0.016867 -0.015973"/><mass value="0.03000"/><inertia ixx="6.4764e-06" ixy="0" ixz="0" iyy="6.4764e-06" iyz="0" izz="6.4764e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.023231" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028470 0.010586 0.046463"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023231" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028470 0.010586 0.046463"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023231"/><mass value="0.03000"/><inertia ixx="6.4764e-06" ixy="0" ixz="0" iyy="6.4764e-06" iyz="0" izz="6.4764e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.035261 0.000000 0.036326" rpy="2.328988 -0.010747 -1.745655"/>
    <axis xyz="0.173959 0.675767 0.716294"/>
    <limit lower="0.00000" upper="0.02797" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.035261 0.000000 0.036326" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02797" effort="2" velocity="4"/>
  </joint>
</robot>
