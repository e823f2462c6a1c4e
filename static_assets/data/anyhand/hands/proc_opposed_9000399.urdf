<?xml version="1.0"?>
<robot name="proc_opposed_9000399">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.007869 -0.002161 0.010463" rpy="0.531716 0.415705 -1.904388"/><geometry><box size="0.045073 0.085660 0.026539"/></geometry></visual>
    <collision><origin xyz="-0.007869 -0.002161 0.010463" rpy="0.531716 0.415705 -1.904388"/><geometry><box size="0.045073 0.085660 0.026539"/></geometry></collision>
    <inertial><origin xyz="-0.007869 -0.002161 0.010463"/><mass value="0.30000"/><inertia ixx="2.2013e-04" ixy="0" ixz="0" iyy="2.2013e-04" iyz="0" izz="2.2013e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009465"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009465"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7918e-07" ixy="0" ixz="0" iyy="1.7918e-07" iyz="0" izz="1.7918e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.032875" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018930 0.018930 0.065749"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032875" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018930 0.018930 0.065749"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032875"/><mass value="0.01000"/><inertia ixx="4.3230e-06" ixy="0" ixz="0" iyy="4.3230e-06" iyz="0" izz="4.3230e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.700722 1.484674 2.630786"/><geometry><sphere radius="0.009465"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.700722 1.484674 2.630786"/><geometry><sphere radius="0.009465"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7918e-07" ixy="0" ixz="0" iyy="1.7918e-07" iyz="0" izz="1.7918e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.046253 -0.028634 0.006818" rpy="1.392395 -0.794314 1.144398"/><geometry><box size="0.018930 0.018930 0.109649"/></geometry></visual>
    <collision><origin xyz="0.046253 -0.028634 0.006818" rpy="1.392395 -0.794314 1.144398"/><geometry><box size="0.018930 0.018930 0.109649"/></geometry></collision>
    <inertial><origin xyz="0.046253 -0.028634 0.006818"/><mass value="0.01000"/><inertia ixx="1.2023e-05" ixy="0" ixz="0" iyy="1.2023e-05" iyz="0" izz="1.2023e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009465"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009465"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7918e-07" ixy="0" ixz="0" iyy="1.7918e-07" iyz="0" izz="1.7918e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.035051 0.012225 0.039390" rpy="0.014526 0.755649 2.827189"/><geometry><cylinder radius="0.009465" length="0.108251"/></geometry></visual>
    <collision><origin xyz="-0.035051 0.012225 0.039390" rpy="0.014526 0.755649 2.827189"/><geometry><cylinder radius="0.009465" length="0.108251"/></geometry></collision>
    <inertial><origin xyz="-0.035051 0.012225 0.039390"/><mass value="0.01000"/><inertia ixx="4.6873e-05" ixy="0" ixz="0" iyy="4.6873e-05" iyz="0" izz="4.6873e-05"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009465"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009465"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7918e-07" ixy="0" ixz="0" iyy="1.7918e-07" iyz="0" izz="1.7918e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017193" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018930 0.018930 0.034387"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017193" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018930 0.018930 0.034387"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017193"/><mass value="0.01000"/><inertia ixx="1.1824e-06" ixy="0" ixz="0" iyy="1.1824e-06" iyz="0" izz="1.1824e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000263 0.007378 -0.006252" rpy="2.274377 -0.045965 3.138319"/><geometry><box size="0.017416 0.017416 0.019349"/></geometry></visual>
    <collision><origin xyz="-0.000263 0.007378 -0.006252" rpy="2.274377 -0.045965 3.138319"/><geometry><box size="0.017416 0.017416 0.019349"/></geometry></collision>
    <inertial><origin xyz="-0.000263 0.007378 -0.006252"/><mass value="0.01000"/><inertia ixx="3.7438e-07" ixy="0" ixz="0" iyy="3.7438e-07" iyz="0" izz="3.7438e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.003641 -0.002306 -0.000873" rpy="-1.770750 0.009592 2.133329"/><geometry><box size="0.015901 0.015901 0.008795"/></geometry></visual>
    <collision><origin xyz="-0.003641 -0.002306 -0.000873" rpy="-1.770750 0.009592 2.133329"/><geometry><box size="0.015901 0.015901 0.008795"/></geometry></collision>
    <inertial><origin xyz="-0.003641 -0.002306 -0.000873"/><mass value="0.01000"/><inertia ixx="2.5286e-07" ixy="0" ixz="0" iyy="2.5286e-07" iyz="0" izz="2.5286e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009465"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009465"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7918e-07" ixy="0" ixz="0" iyy="1.7918e-07" iyz="0" izz="1.7918e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.015487 -0.013894 0.045886" rpy="-0.220421 -0.367212 2.968316"/><geometry><cylinder radius="0.009465" length="0.100765"/></geometry></visual>
    <collision><origin xyz="0.015487 -0.013894 0.045886" rpy="-0.220421 -0.367212 2.968316"/><geometry><cylinder radius="0.009465" length="0.100765"/></geometry></collision>
    <inertial><origin xyz="0.015487 -0.013894 0.045886"/><mass value="0.01000"/><inertia ixx="4.0614e-05" ixy="0" ixz="0" iyy="4.0614e-05" iyz="0" izz="4.0614e-05"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.070036 -0.019925 0.035803" rpy="1.670039 0.628702 -3.029910"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.668283 0.482315 2.574778"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.002126 -0.012317 0.047251" rpy="0.473488 0.415705 -1.904388"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.30714" upper="0.30714" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.17165" upper="0.44477" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.000591 -0.020159 0.043588" rpy="-0.946789 0.741386 0.207882"/>
    <axis xyz="0.979549 0.190160 -0.065749"/>
    <limit lower="0.00000" upper="0.45069" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-2.430139 0.209764 2.835166"/>
    <axis xyz="0.289837 0.638028 0.713383"/>
    <limit lower="-0.22708" upper="1.66620" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.092506 -0.057269 0.013636" rpy="1.392395 -0.794314 1.144398"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.003309 -0.028000 0.039924" rpy="0.390396 0.415705 -1.904388"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.40314" upper="0.40314" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.300931 0.704411 -2.710095"/>
    <axis xyz="-0.692149 0.225080 -0.685761"/>
    <limit lower="-0.30612" upper="1.22726" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.041767 0.015620 0.020010" rpy="-0.777407 -0.415705 1.237204"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.38737" upper="0.38737" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.23264" upper="0.82313" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.034387" rpy="2.273796 0.027234 3.104415"/>
    <axis xyz="-0.998938 0.003270 0.045949"/>
    <limit lower="-0.05749" upper="0.95244" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000527 0.014756 -0.012505" rpy="2.510198 -0.697668 -0.748099"/>
    <axis xyz="0.533306 -0.845868 0.009591"/>
    <limit lower="-1.01041" upper="-0.19740" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="-0.70599" offset="-0.28799"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.007283 -0.004611 -0.001747" rpy="-1.770750 0.009592 2.133329"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="-0.047202 -0.000062 0.012684" rpy="-0.693522 -0.415705 1.237204"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.44111" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.294015 -0.312445 -2.880587"/>
    <axis xyz="0.919355 -0.160916 -0.359015"/>
    <limit lower="-1.52054" upper="0.42674" effort="2" velocity="4"/>
  </joint>
</robot>
