<?xml version="1.0"?>
<robot name="proc_jaw_9000061">
  <link name="palm">
    <visual><origin xyz="0.010927 0.009001 -0.005551" rpy="-2.659531 1.146163 -1.931308"/><geometry><box size="0.119407 0.044985 0.030412"/></geometry></visual>
    <collision><origin xyz="0.010927 0.009001 -0.005551" rpy="-2.659531 1.146163 -1.931308"/><geometry><box size="0.119407 0.044985 0.030412"/></geometry></collision>
    <inertial><origin xyz="0.010927 0.009001 -0.005551"/><mass value="0.30000"/><inertia ixx="4.2774e-04" ixy="0" ixz="0" iyy="4.2774e-04" iyz="0" izz="4.2774e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.022740" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028767 0.008963 0.045480"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022740" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028767 0.008963 0.045480"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022740"/><mass value="0.03000"/><inertia ixx="6.2054e-06" ixy="0" ixz="0" iyy="6.2054e-06" iyz="0" izz="6.2054e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.022740" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028767 0.008963 0.045480"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022740" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028767 0.008963 0.045480"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022740"/><mass value="0.03000"/><inertia ixx="6.2054e-06" ixy="0" ixz="0" iyy="6.2054e-06" iyz="0" izz="6.2054e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.021631 0.016094 -0.017372" rpy="-1.951833 -0.192181 -0.805400"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.02806" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.023514 0.021092 -0.005561" rpy="1.951833 0.192181 2.336193"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02806" effort="2" velocity="4"/>
  </joint>
</robot>
