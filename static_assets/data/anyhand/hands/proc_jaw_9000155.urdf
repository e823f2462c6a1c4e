<?xml version="1.0"?>
<robot name="proc_jaw_9000155">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.024430" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.122515 0.056814 0.048861"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024430" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.122515 0.056814 0.048861"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024430"/><mass value="0.30000"/><inertia ixx="4.5030e-04" ixy="0" ixz="0" iyy="4.5030e-04" iyz="0" izz="4.5030e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.000378 -0.019880 -0.003026" rpy="1.926258 -1.123680 -0.342004"/><geometry><box size="0.027049 0.008270 0.040226"/></geometry></visual>
    <collision><origin xyz="-0.000378 -0.019880 -0.003026" rpy="1.926258 -1.123680 -0.342004"/><geometry><box size="0.027049 0.008270 0.040226"/></geometry></collision>
    <inertial><origin xyz="-0.000378 -0.019880 -0.003026"/><mass value="0.03000"/><inertia ixx="4.8543e-06" ixy="0" ixz="0" iyy="4.8543e-06" iyz="0" izz="4.8543e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.020113" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.027049 0.008270 0.040226"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020113" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.027049 0.008270 0.040226"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020113"/><mass value="0.03000"/><inertia ixx="4.8543e-06" ixy="0" ixz="0" iyy="4.8543e-06" iyz="0" izz="4.8543e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.011103 0.069227 0.035382" rpy="1.501920 -0.193054 2.253800"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.006135 0.000000 0.049861" rpy="-1.721871 0.018774 -2.721989"/>
    <axis xyz="-0.913090 -0.044365 0.405338"/>
    <limit lower="0.00000" upper="0.03550" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.041639 0.000000 0.049861" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03550" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.03550"/>
  </joint>
</robot>
