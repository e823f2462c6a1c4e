<?xml version="1.0"?>
<robot name="proc_jaw_9000135">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.073552" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023903" length="0.147103"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.073552" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023903" length="0.147103"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.073552"/><mass value="0.50000"/><inertia ixx="4.3279e-03" ixy="0" ixz="0" iyy="4.3279e-03" iyz="0" izz="4.3279e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.001509 0.007372 0.008283" rpy="-0.461624 -0.597554 -1.048679"/><geometry><box size="0.131353 0.049788 0.022381"/></geometry></visual>
    <collision><origin xyz="0.001509 0.007372 0.008283" rpy="-0.461624 -0.597554 -1.048679"/><geometry><box size="0.131353 0.049788 0.022381"/></geometry></collision>
    <inertial><origin xyz="0.001509 0.007372 0.008283"/><mass value="0.30000"/><inertia ixx="5.1761e-04" ixy="0" ixz="0" iyy="5.1761e-04" iyz="0" izz="5.1761e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.025245" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024020 0.012837 0.050491"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025245" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024020 0.012837 0.050491"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025245"/><mass value="0.03000"/><inertia ixx="7.6479e-06" ixy="0" ixz="0" iyy="7.6479e-06" iyz="0" izz="7.6479e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.025245" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024020 0.012837 0.050491"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025245" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024020 0.012837 0.050491"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025245"/><mass value="0.03000"/><inertia ixx="7.6479e-06" ixy="0" ixz="0" iyy="7.6479e-06" iyz="0" izz="7.6479e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-2.414341 0.135252 -2.712445"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.006624 0.009370 0.022043" rpy="0.649942 -0.377095 -2.892381"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03938" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.016552 0.049650 -0.009583" rpy="-0.649942 0.377095 0.249211"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.03938" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
