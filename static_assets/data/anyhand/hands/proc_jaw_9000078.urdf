<?xml version="1.0"?>
<robot name="proc_jaw_9000078">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010337" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.105535 0.045746 0.020675"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010337" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.105535 0.045746 0.020675"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010337"/><mass value="0.30000"/><inertia ixx="3.3413e-04" ixy="0" ixz="0" iyy="3.3413e-04" iyz="0" izz="3.3413e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.037905" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016066 0.012116 0.075810"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037905" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016066 0.012116 0.075810"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037905"/><mass value="0.03000"/><inertia ixx="1.7241e-05" ixy="0" ixz="0" iyy="1.7241e-05" iyz="0" izz="1.7241e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.037905" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016066 0.012116 0.075810"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037905" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016066 0.012116 0.075810"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037905"/><mass value="0.03000"/><inertia ixx="1.7241e-05" ixy="0" ixz="0" iyy="1.7241e-05" iyz="0" izz="1.7241e-05"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.030861 0.078917 0.082006" rpy="-0.380465 -0.045290 2.635911"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.008058 0.000000 0.021675" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02510" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.008058 0.000000 0.021675" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02510" effort="2" velocity="4"/>
  </joint>
</robot>
