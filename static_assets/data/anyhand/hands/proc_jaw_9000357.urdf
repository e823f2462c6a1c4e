<?xml version="1.0"?>
<robot name="proc_jaw_9000357">
  <link name="post">
    <visual><origin xyz="-0.076107 0.030650 -0.082932" rpy="-3.019185 0.772386 -0.208354"/><geometry><cylinder radius="0.017202" length="0.233319"/></geometry></visual>
    <collision><origin xyz="-0.076107 0.030650 -0.082932" rpy="-3.019185 0.772386 -0.208354"/><geometry><cylinder radius="0.017202" length="0.233319"/></geometry></collision>
    <inertial><origin xyz="-0.076107 0.030650 -0.082932"/><mass value="0.50000"/><inertia ixx="1.0888e-02" ixy="0" ixz="0" iyy="1.0888e-02" iyz="0" izz="1.0888e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.017789 -0.001977 0.004145" rpy="1.342650 -0.071667 -1.443468"/><geometry><box size="0.132131 0.059620 0.036745"/></geometry></visual>
    <collision><origin xyz="-0.017789 -0.001977 0.004145" rpy="1.342650 -0.071667 -1.443468"/><geometry><box size="0.132131 0.059620 0.036745"/></geometry></collision>
    <inertial><origin xyz="-0.017789 -0.001977 0.004145"/><mass value="0.30000"/><inertia ixx="5.2376e-04" ixy="0" ixz="0" iyy="5.2376e-04" iyz="0" izz="5.2376e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.017230 -0.006108 0.012905" rpy="-0.350141 0.909715 3.048947"/><geometry><box size="0.022125 0.011816 0.044753"/></geometry></visual>
    <collision><origin xyz="-0.017230 -0.006108 0.012905" rpy="-0.350141 0.909715 3.048947"/><geometry><box size="0.022125 0.011816 0.044753"/></geometry></collision>
    <inertial><origin xyz="-0.017230 -0.006108 0.012905"/><mass value="0.03000"/><inertia ixx="6.0086e-06" ixy="0" ixz="0" iyy="6.0086e-06" iyz="0" izz="6.0086e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.022377" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.022125 0.011816 0.044753"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022377" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.022125 0.011816 0.044753"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022377"/><mass value="0.03000"/><inertia ixx="6.0086e-06" ixy="0" ixz="0" iyy="6.0086e-06" iyz="0" izz="6.0086e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.001305 -0.000525 0.001422" rpy="-0.111668 0.554916 2.642141"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.035545 -0.011886 0.009081" rpy="-0.207348 -0.448203 -0.042211"/>
    <axis xyz="-0.182703 0.960345 0.210610"/>
    <limit lower="-0.03192" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.041591 0.035341 0.005663" rpy="-0.307355 -1.331846 0.426469"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.03192" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="-0.03192"/>
  </joint>
</robot>
