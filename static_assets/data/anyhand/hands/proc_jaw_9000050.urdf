<?xml version="1.0"?>
<robot name="proc_jaw_9000050">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.072799" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013194" length="0.145598"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.072799" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013194" length="0.145598"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.072799"/><mass value="0.50000"/><inertia ixx="4.2398e-03" ixy="0" ixz="0" iyy="4.2398e-03" iyz="0" izz="4.2398e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.012162 0.003922 0.000682" rpy="-1.513863 -0.356401 1.238959"/><geometry><box size="0.119934 0.042863 0.025594"/></geometry></visual>
    <collision><origin xyz="-0.012162 0.003922 0.000682" rpy="-1.513863 -0.356401 1.238959"/><geometry><box size="0.119934 0.042863 0.025594"/></geometry></collision>
    <inertial><origin xyz="-0.012162 0.003922 0.000682"/><mass value="0.30000"/><inertia ixx="4.3152e-04" ixy="0" ixz="0" iyy="4.3152e-04" iyz="0" izz="4.3152e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.024113" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016102 0.014981 0.048226"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024113" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016102 0.014981 0.048226"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024113"/><mass value="0.03000"/><inertia ixx="6.9773e-06" ixy="0" ixz="0" iyy="6.9773e-06" iyz="0" izz="6.9773e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.010987 0.021357 0.002151" rpy="1.463949 0.580245 -2.725184"/><geometry><box size="0.016102 0.014981 0.048226"/></geometry></visual>
    <collision><origin xyz="-0.010987 0.021357 0.002151" rpy="1.463949 0.580245 -2.725184"/><geometry><box size="0.016102 0.014981 0.048226"/></geometry></collision>
    <inertial><origin xyz="-0.010987 0.021357 0.002151"/><mass value="0.03000"/><inertia ixx="6.9773e-06" ixy="0" ixz="0" iyy="6.9773e-06" iyz="0" izz="6.9773e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.811432 -0.150253 1.884738"/>
    <axis xyz="-0.940408 -0.245975 -0.234798"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.000299 -0.000641 0.001871" rpy="-0.062228 1.353116 2.197333"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.022377 0.016559 0.004729" rpy="1.419128 -1.210069 -1.740708"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02560" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.028172 -0.000258 -0.001893" rpy="1.123765 -1.016409 -0.004242"/>
    <axis xyz="-0.455387 -0.318014 0.831559"/>
    <limit lower="0.00000" upper="0.02560" effort="2" velocity="4"/>
  </joint>
</robot>
