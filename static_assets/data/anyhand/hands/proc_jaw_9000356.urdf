<?xml version="1.0"?>
<robot name="proc_jaw_9000356">
  <link name="palm">
    <visual><origin xyz="0.001124 -0.002813 0.017177" rpy="-0.169840 -0.040435 -2.992877"/><geometry><box size="0.109931 0.054420 0.034885"/></geometry></visual>
    <collision><origin xyz="0.001124 -0.002813 0.017177" rpy="-0.169840 -0.040435 -2.992877"/><geometry><box size="0.109931 0.054420 0.034885"/></geometry></collision>
    <inertial><origin xyz="0.001124 -0.002813 0.017177"/><mass value="0.30000"/><inertia ixx="3.6255e-04" ixy="0" ixz="0" iyy="3.6255e-04" iyz="0" izz="3.6255e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.030125" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021874 0.011731 0.060251"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030125" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021874 0.011731 0.060251"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030125"/><mass value="0.03000"/><inertia ixx="1.0890e-05" ixy="0" ixz="0" iyy="1.0890e-05" iyz="0" izz="1.0890e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.024685 -0.016439 -0.005285" rpy="-3.112928 -1.394366 -2.583217"/><geometry><box size="0.021874 0.011731 0.060251"/></geometry></visual>
    <collision><origin xyz="-0.024685 -0.016439 -0.005285" rpy="-3.112928 -1.394366 -2.583217"/><geometry><box size="0.021874 0.011731 0.060251"/></geometry></collision>
    <inertial><origin xyz="-0.024685 -0.016439 -0.005285"/><mass value="0.03000"/><inertia ixx="1.0890e-05" ixy="0" ixz="0" iyy="1.0890e-05" iyz="0" izz="1.0890e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.005460 -0.006951 0.035657" rpy="0.041024 -0.169699 1.712580"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02710" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.010085 -0.004622 0.035021" rpy="-2.118638 0.862479 2.836465"/>
    <axis xyz="-0.553522 0.832819 -0.005030"/>
    <limit lower="0.00000" upper="0.02710" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
