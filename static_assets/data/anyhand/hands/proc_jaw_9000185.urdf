<?xml version="1.0"?>
<robot name="proc_jaw_9000185">
  <link name="post">
    <visual><origin xyz="0.081478 0.005182 -0.009258" rpy="-1.706423 0.585669 -1.582567"/><geometry><cylinder radius="0.022842" length="0.164332"/></geometry></visual>
    <collision><origin xyz="0.081478 0.005182 -0.009258" rpy="-1.706423 0.585669 -1.582567"/><geometry><cylinder radius="0.022842" length="0.164332"/></geometry></collision>
    <inertial><origin xyz="0.081478 0.005182 -0.009258"/><mass value="0.50000"/><inertia ixx="5.4010e-03" ixy="0" ixz="0" iyy="5.4010e-03" iyz="0" izz="5.4010e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.001142 0.006993 -0.008560" rpy="2.760797 -0.592112 2.354857"/><geometry><box size="0.155397 0.031090 0.022223"/></geometry></visual>
    <collision><origin xyz="-0.001142 0.006993 -0.008560" rpy="2.760797 -0.592112 2.354857"/><geometry><box size="0.155397 0.031090 0.022223"/></geometry></collision>
    <inertial><origin xyz="-0.001142 0.006993 -0.008560"/><mass value="0.30000"/><inertia ixx="7.2445e-04" ixy="0" ixz="0" iyy="7.2445e-04" iyz="0" izz="7.2445e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.035149" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017998 0.014236 0.070297"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035149" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017998 0.014236 0.070297"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035149"/><mass value="0.03000"/><inertia ixx="1.4825e-05" ixy="0" ixz="0" iyy="1.4825e-05" iyz="0" izz="1.4825e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.019881 0.005161 0.028522" rpy="-0.564202 0.282680 1.731946"/><geometry><box size="0.017998 0.014236 0.070297"/></geometry></visual>
    <collision><origin xyz="-0.019881 0.005161 0.028522" rpy="-0.564202 0.282680 1.731946"/><geometry><box size="0.017998 0.014236 0.070297"/></geometry></collision>
    <inertial><origin xyz="-0.019881 0.005161 0.028522"/><mass value="0.03000"/><inertia ixx="1.4825e-05" ixy="0" ixz="0" iyy="1.4825e-05" iyz="0" izz="1.4825e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.706423 0.585669 -1.582567"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.684991 -0.102915 2.511694"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.007728 0.019972 -0.012801" rpy="2.514601 0.313500 -2.577355"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03773" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.002957 0.009258 -0.022978" rpy="2.470573 -0.997931 3.064732"/>
    <axis xyz="-0.810135 -0.282808 -0.513518"/>
    <limit lower="0.00000" upper="0.03773" effort="2" velocity="4"/>
  </joint>
</robot>
