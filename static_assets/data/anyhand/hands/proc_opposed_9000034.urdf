<?xml version="1.0"?>
<robot name="proc_opposed_9000034">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012537" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.078829 0.094270 0.025074"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012537" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.078829 0.094270 0.025074"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012537"/><mass value="0.30000"/><inertia ixx="2.6660e-04" ixy="0" ixz="0" iyy="2.6660e-04" iyz="0" izz="2.6660e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010135"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010135"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0544e-07" ixy="0" ixz="0" iyy="2.0544e-07" iyz="0" izz="2.0544e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.047148" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010135" length="0.094296"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.047148" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010135" length="0.094296"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.047148"/><mass value="0.01000"/><inertia ixx="3.5567e-05" ixy="0" ixz="0" iyy="3.5567e-05" iyz="0" izz="3.5567e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.121814 0.820083 -1.894501"/><geometry><sphere radius="0.010135"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.121814 0.820083 -1.894501"/><geometry><sphere radius="0.010135"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.0544e-07" ixy="0" ixz="0" iyy="2.0544e-07" iyz="0" izz="2.0544e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.001549 0.023553 -0.034180" rpy="-3.141324 -0.604373 1.504667"/><geometry><cylinder radius="0.010135" length="0.083077"/></geometry></visual>
    <collision><origin xyz="0.001549 0.023553 -0.034180" rpy="-3.141324 -0.604373 1.504667"/><geometry><cylinder radius="0.010135" length="0.083077"/></geometry></collision>
    <inertial><origin xyz="0.001549 0.023553 -0.034180"/><mass value="0.01000"/><inertia ixx="2.7607e-05" ixy="0" ixz="0" iyy="2.7607e-05" iyz="0" izz="2.7607e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010135"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010135"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0544e-07" ixy="0" ixz="0" iyy="2.0544e-07" iyz="0" izz="2.0544e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.024011" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020270 0.020270 0.048022"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024011" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020270 0.020270 0.048022"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024011"/><mass value="0.01000"/><inertia ixx="2.3061e-06" ixy="0" ixz="0" iyy="2.3061e-06" iyz="0" izz="2.3061e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.013799" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018649 0.018649 0.027598"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013799" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018649 0.018649 0.027598"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013799"/><mass value="0.01000"/><inertia ixx="7.6164e-07" ixy="0" ixz="0" iyy="7.6164e-07" iyz="0" izz="7.6164e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.012770" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012770"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012770" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012770"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012770"/><mass value="0.01000"/><inertia ixx="6.5225e-07" ixy="0" ixz="0" iyy="6.5225e-07" iyz="0" izz="6.5225e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010135"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010135"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.0544e-07" ixy="0" ixz="0" iyy="2.0544e-07" iyz="0" izz="2.0544e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.048943" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010135" length="0.097886"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.048943" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010135" length="0.097886"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.048943"/><mass value="0.01000"/><inertia ixx="3.8327e-05" ixy="0" ixz="0" iyy="3.8327e-05" iyz="0" izz="3.8327e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010135"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010135"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0544e-07" ixy="0" ixz="0" iyy="2.0544e-07" iyz="0" izz="2.0544e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.047540" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020270 0.020270 0.095081"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.047540" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020270 0.020270 0.095081"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.047540"/><mass value="0.01000"/><inertia ixx="9.0404e-06" ixy="0" ixz="0" iyy="9.0404e-06" iyz="0" izz="9.0404e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.034510 0.077250 0.058995" rpy="1.835094 0.556671 2.179449"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.025279 0.033000 0.037209" rpy="-0.163969 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.38528" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49280" upper="1.50082" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.094296" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 0.033000 0.037209" rpy="-0.739485 0.448403 1.813972"/>
    <axis xyz="-0.346060 -0.649439 0.677105"/>
    <limit lower="-0.45823" upper="0.45823" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-2.917306 -0.068248 -0.477475"/>
    <axis xyz="-0.054376 -0.821060 -0.568246"/>
    <limit lower="-1.17047" upper="0.26256" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.003097 0.047106 -0.068361" rpy="-3.141324 -0.604373 1.504667"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.025279 0.033000 0.037209" rpy="-0.020849 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.35437" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.30480" upper="1.09646" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.048022" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83187" upper="-0.09115" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.027598" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.29326" upper="-0.42114" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="1.04239" offset="-0.37613"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.025539" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.025279 -0.033000 0.037209" rpy="-0.246967 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.26052" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.33181" upper="1.48579" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.097886" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="0.025279 -0.033000 0.037209" rpy="-0.241047 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.30344" upper="0.30344" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.20518" upper="1.58528" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_tip"/>
    <origin xyz="0.000000 -0.000000 0.095081" rpy="-1.997182 -0.325722 -1.030599"/>
  </joint>
</robot>
