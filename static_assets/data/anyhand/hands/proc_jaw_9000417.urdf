<?xml version="1.0"?>
<robot name="proc_jaw_9000417">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.021724" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.135385 0.057864 0.043448"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021724" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.135385 0.057864 0.043448"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021724"/><mass value="0.30000"/><inertia ixx="5.4988e-04" ixy="0" ixz="0" iyy="5.4988e-04" iyz="0" izz="5.4988e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.014057 -0.028486 -0.018706" rpy="2.864439 -1.015072 -0.789248"/><geometry><box size="0.016704 0.008296 0.073728"/></geometry></visual>
    <collision><origin xyz="0.014057 -0.028486 -0.018706" rpy="2.864439 -1.015072 -0.789248"/><geometry><box size="0.016704 0.008296 0.073728"/></geometry></collision>
    <inertial><origin xyz="0.014057 -0.028486 -0.018706"/><mass value="0.03000"/><inertia ixx="1.6308e-05" ixy="0" ixz="0" iyy="1.6308e-05" iyz="0" izz="1.6308e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.036864" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016704 0.008296 0.073728"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036864" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016704 0.008296 0.073728"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036864"/><mass value="0.03000"/><inertia ixx="1.6308e-05" ixy="0" ixz="0" iyy="1.6308e-05" iyz="0" izz="1.6308e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.006148 0.000000 0.044448" rpy="-2.151845 -0.391231 -2.727921"/>
    <axis xyz="0.846465 0.512504 -0.144350"/>
    <limit lower="-0.04962" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.055769 0.000000 0.044448" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.04962" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
