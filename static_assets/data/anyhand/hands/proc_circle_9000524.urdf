<?xml version="1.0"?>
<robot name="proc_circle_9000524">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000214 -0.011388 -0.010536" rpy="-2.995114 0.814258 1.789730"/><geometry><cylinder radius="0.064725" length="0.031032"/></geometry></visual>
    <collision><origin xyz="0.000214 -0.011388 -0.010536" rpy="-2.995114 0.814258 1.789730"/><geometry><cylinder radius="0.064725" length="0.031032"/></geometry></collision>
    <inertial><origin xyz="0.000214 -0.011388 -0.010536"/><mass value="0.30000"/><inertia ixx="5.0273e-04" ixy="0" ixz="0" iyy="5.0273e-04" iyz="0" izz="5.0273e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010598"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010598"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.2464e-07" ixy="0" ixz="0" iyy="2.2464e-07" iyz="0" izz="2.2464e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.021722" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.021196 0.021196 0.043445"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.021722" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.021196 0.021196 0.043445"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.021722"/><mass value="0.01000"/><inertia ixx="1.8874e-06" ixy="0" ixz="0" iyy="1.8874e-06" iyz="0" izz="1.8874e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.019801" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.019500 0.019500 0.039602"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019801" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.019500 0.019500 0.039602"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019801"/><mass value="0.01000"/><inertia ixx="1.5683e-06" ixy="0" ixz="0" iyy="1.5683e-06" iyz="0" izz="1.5683e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.005836 -0.006486 0.002585" rpy="1.225503 0.574870 -0.925802"/><geometry><box size="0.017805 0.017805 0.018200"/></geometry></visual>
    <collision><origin xyz="-0.005836 -0.006486 0.002585" rpy="1.225503 0.574870 -0.925802"/><geometry><box size="0.017805 0.017805 0.018200"/></geometry></collision>
    <inertial><origin xyz="-0.005836 -0.006486 0.002585"/><mass value="0.01000"/><inertia ixx="3.3124e-07" ixy="0" ixz="0" iyy="3.3124e-07" iyz="0" izz="3.3124e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010598"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010598"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.2464e-07" ixy="0" ixz="0" iyy="2.2464e-07" iyz="0" izz="2.2464e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.025959" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010598" length="0.051918"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025959" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010598" length="0.051918"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025959"/><mass value="0.01000"/><inertia ixx="1.0782e-05" ixy="0" ixz="0" iyy="1.0782e-05" iyz="0" izz="1.0782e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.016420 0.003377 0.012633" rpy="0.823983 -0.482279 -1.368130"/><geometry><cylinder radius="0.009750" length="0.041981"/></geometry></visual>
    <collision><origin xyz="-0.016420 0.003377 0.012633" rpy="0.823983 -0.482279 -1.368130"/><geometry><cylinder radius="0.009750" length="0.041981"/></geometry></collision>
    <inertial><origin xyz="-0.016420 0.003377 0.012633"/><mass value="0.01000"/><inertia ixx="7.0497e-06" ixy="0" ixz="0" iyy="7.0497e-06" iyz="0" izz="7.0497e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.071182 0.033964 -0.059307" rpy="-1.529691 -0.408995 -1.872657"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.005230 -0.064525 0.005384" rpy="2.285919 -0.098389 -0.072663"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.30461" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.87420" upper="0.31875" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.043445" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.01564" upper="0.70579" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.039602" rpy="-1.191551 0.696185 0.853190"/>
    <axis xyz="-0.504560 0.670657 0.543726"/>
    <limit lower="-0.71503" upper="0.15308" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.019244 -0.001702 -0.062021" rpy="-2.484182 0.297352 2.872958"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.23632" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.63389" upper="0.46434" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.051918" rpy="0.261245 0.898275 1.280484"/>
    <axis xyz="0.178323 -0.867808 0.463799"/>
    <limit lower="-0.16460" upper="1.07685" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.032840 0.006755 0.025265" rpy="1.025209 0.991525 1.339502"/>
  </joint>
</robot>
