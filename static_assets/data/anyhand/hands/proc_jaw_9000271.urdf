<?xml version="1.0"?>
<robot name="proc_jaw_9000271">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.062225" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014545" length="0.124450"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.062225" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014545" length="0.124450"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.062225"/><mass value="0.50000"/><inertia ixx="3.0975e-03" ixy="0" ixz="0" iyy="3.0975e-03" iyz="0" izz="3.0975e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.017644 -0.008633 -0.009065" rpy="2.965720 1.131165 0.261136"/><geometry><box size="0.134895 0.048106 0.043267"/></geometry></visual>
    <collision><origin xyz="-0.017644 -0.008633 -0.009065" rpy="2.965720 1.131165 0.261136"/><geometry><box size="0.134895 0.048106 0.043267"/></geometry></collision>
    <inertial><origin xyz="-0.017644 -0.008633 -0.009065"/><mass value="0.30000"/><inertia ixx="5.4590e-04" ixy="0" ixz="0" iyy="5.4590e-04" iyz="0" izz="5.4590e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.025518" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018249 0.014385 0.051036"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025518" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018249 0.014385 0.051036"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025518"/><mass value="0.03000"/><inertia ixx="7.8141e-06" ixy="0" ixz="0" iyy="7.8141e-06" iyz="0" izz="7.8141e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.025518" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018249 0.014385 0.051036"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025518" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018249 0.014385 0.051036"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025518"/><mass value="0.03000"/><inertia ixx="7.8141e-06" ixy="0" ixz="0" iyy="7.8141e-06" iyz="0" izz="7.8141e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="0.760979 -0.953716 -2.351283"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.020723 -0.013555 -0.052396" rpy="-2.004470 0.074536 1.991377"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.02821" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.039882 -0.018675 -0.010231" rpy="2.004470 -0.074536 -1.150215"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.02821" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="-0.02821"/>
  </joint>
</robot>
