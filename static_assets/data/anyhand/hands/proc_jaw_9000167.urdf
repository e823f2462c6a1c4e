<?xml version="1.0"?>
<robot name="proc_jaw_9000167">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.012892 0.019202 0.004429" rpy="-1.206397 -1.014878 0.277954"/><geometry><box size="0.146253 0.030742 0.047096"/></geometry></visual>
    <collision><origin xyz="-0.012892 0.019202 0.004429" rpy="-1.206397 -1.014878 0.277954"/><geometry><box size="0.146253 0.030742 0.047096"/></geometry></collision>
    <inertial><origin xyz="-0.012892 0.019202 0.004429"/><mass value="0.30000"/><inertia ixx="6.4170e-04" ixy="0" ixz="0" iyy="6.4170e-04" iyz="0" izz="6.4170e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.027271" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015501 0.014379 0.054543"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027271" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015501 0.014379 0.054543"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027271"/><mass value="0.03000"/><inertia ixx="8.9248e-06" ixy="0" ixz="0" iyy="8.9248e-06" iyz="0" izz="8.9248e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.021184 -0.003524 -0.016810" rpy="-2.310011 -0.415497 2.088254"/><geometry><box size="0.015501 0.014379 0.054543"/></geometry></visual>
    <collision><origin xyz="-0.021184 -0.003524 -0.016810" rpy="-2.310011 -0.415497 2.088254"/><geometry><box size="0.015501 0.014379 0.054543"/></geometry></collision>
    <inertial><origin xyz="-0.021184 -0.003524 -0.016810"/><mass value="0.03000"/><inertia ixx="8.9248e-06" ixy="0" ixz="0" iyy="8.9248e-06" iyz="0" izz="8.9248e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.013196 0.019882 0.055766" rpy="-1.471702 -0.086123 -2.984690"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.021668 0.040549 0.016852" rpy="1.352896 -0.515617 -2.441572"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02517" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.030995 0.037888 0.001240" rpy="-1.295918 0.299387 -1.673676"/>
    <axis xyz="0.437948 0.592505 -0.676121"/>
    <limit lower="0.00000" upper="0.02517" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
