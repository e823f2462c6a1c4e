<?xml version="1.0"?>
<robot name="proc_jaw_9000095">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.013552" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.126643 0.053001 0.027104"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013552" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.126643 0.053001 0.027104"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013552"/><mass value="0.30000"/><inertia ixx="4.8115e-04" ixy="0" ixz="0" iyy="4.8115e-04" iyz="0" izz="4.8115e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.020073" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024067 0.015845 0.040146"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020073" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024067 0.015845 0.040146"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020073"/><mass value="0.03000"/><inertia ixx="4.8350e-06" ixy="0" ixz="0" iyy="4.8350e-06" iyz="0" izz="4.8350e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.011670 -0.015976 0.003393" rpy="-1.349152 -0.693802 2.367583"/><geometry><box size="0.024067 0.015845 0.040146"/></geometry></visual>
    <collision><origin xyz="-0.011670 -0.015976 0.003393" rpy="-1.349152 -0.693802 2.367583"/><geometry><box size="0.024067 0.015845 0.040146"/></geometry></collision>
    <inertial><origin xyz="-0.011670 -0.015976 0.003393"/><mass value="0.03000"/><inertia ixx="4.8350e-06" ixy="0" ixz="0" iyy="4.8350e-06" iyz="0" izz="4.8350e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.009922 0.000000 0.028104" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.02828" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.009922 0.000000 0.028104" rpy="-1.361546 0.620425 -0.741952"/>
    <axis xyz="-0.599770 0.278850 -0.750013"/>
    <limit lower="0.00000" upper="0.02828" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.00000"/>
  </joint>
</robot>
