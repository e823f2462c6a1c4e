<?xml version="1.0"?>
<robot name="proc_jaw_9000434">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.113597" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021678" length="0.227194"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.113597" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021678" length="0.227194"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.113597"/><mass value="0.50000"/><inertia ixx="1.0323e-02" ixy="0" ixz="0" iyy="1.0323e-02" iyz="0" izz="1.0323e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.008129 -0.003325 -0.011145" rpy="2.793066 0.581460 2.168871"/><geometry><box size="0.148379 0.041773 0.028379"/></geometry></visual>
    <collision><origin xyz="0.008129 -0.003325 -0.011145" rpy="2.793066 0.581460 2.168871"/><geometry><box size="0.148379 0.041773 0.028379"/></geometry></collision>
    <inertial><origin xyz="0.008129 -0.003325 -0.011145"/><mass value="0.30000"/><inertia ixx="6.6049e-04" ixy="0" ixz="0" iyy="6.6049e-04" iyz="0" izz="6.6049e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.025884" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.025192 0.010156 0.051767"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025884" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.025192 0.010156 0.051767"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025884"/><mass value="0.03000"/><inertia ixx="8.0396e-06" ixy="0" ixz="0" iyy="8.0396e-06" iyz="0" izz="8.0396e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000476 0.009348 0.024132" rpy="0.314141 -0.198800 -2.646290"/><geometry><box size="0.025192 0.010156 0.051767"/></geometry></visual>
    <collision><origin xyz="0.000476 0.009348 0.024132" rpy="0.314141 -0.198800 -2.646290"/><geometry><box size="0.025192 0.010156 0.051767"/></geometry></collision>
    <inertial><origin xyz="0.000476 0.009348 0.024132"/><mass value="0.03000"/><inertia ixx="8.0396e-06" ixy="0" ixz="0" iyy="8.0396e-06" iyz="0" izz="8.0396e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="0.289939 0.610033 2.530130"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.013501 -0.001996 -0.026963" rpy="-2.531336 0.289413 -2.346533"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04420" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.020162 -0.011773 -0.019188" rpy="-2.105526 -0.017179 -1.907519"/>
    <axis xyz="0.505730 -0.807763 0.302914"/>
    <limit lower="0.00000" upper="0.04420" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
