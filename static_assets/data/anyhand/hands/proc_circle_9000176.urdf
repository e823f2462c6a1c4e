<?xml version="1.0"?>
<robot name="proc_circle_9000176">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.009090 -0.004453 -0.010056" rpy="2.450302 0.415789 -0.661253"/><geometry><cylinder radius="0.047876" length="0.028537"/></geometry></visual>
    <collision><origin xyz="-0.009090 -0.004453 -0.010056" rpy="2.450302 0.415789 -0.661253"/><geometry><cylinder radius="0.047876" length="0.028537"/></geometry></collision>
    <inertial><origin xyz="-0.009090 -0.004453 -0.010056"/><mass value="0.30000"/><inertia ixx="2.7506e-04" ixy="0" ixz="0" iyy="2.7506e-04" iyz="0" izz="2.7506e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008313"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008313"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3821e-07" ixy="0" ixz="0" iyy="1.3821e-07" iyz="0" izz="1.3821e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.043716" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016626 0.016626 0.087433"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.043716" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016626 0.016626 0.087433"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.043716"/><mass value="0.01000"/><inertia ixx="7.6445e-06" ixy="0" ixz="0" iyy="7.6445e-06" iyz="0" izz="7.6445e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.475863 0.894807 -1.481934"/><geometry><sphere radius="0.008313"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.475863 0.894807 -1.481934"/><geometry><sphere radius="0.008313"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3821e-07" ixy="0" ixz="0" iyy="1.3821e-07" iyz="0" izz="1.3821e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.035722" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016626 0.016626 0.071444"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.035722" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016626 0.016626 0.071444"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.035722"/><mass value="0.01000"/><inertia ixx="5.1043e-06" ixy="0" ixz="0" iyy="5.1043e-06" iyz="0" izz="5.1043e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013519" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015296 0.015296 0.027037"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013519" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015296 0.015296 0.027037"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013519"/><mass value="0.01000"/><inertia ixx="7.3101e-07" ixy="0" ixz="0" iyy="7.3101e-07" iyz="0" izz="7.3101e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.841642 0.564339 1.897021"/><geometry><sphere radius="0.008313"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.841642 0.564339 1.897021"/><geometry><sphere radius="0.008313"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3821e-07" ixy="0" ixz="0" iyy="1.3821e-07" iyz="0" izz="1.3821e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.023162 0.006186 -0.002149" rpy="1.672124 -0.489259 1.784030"/><geometry><box size="0.016626 0.016626 0.048141"/></geometry></visual>
    <collision><origin xyz="0.023162 0.006186 -0.002149" rpy="1.672124 -0.489259 1.784030"/><geometry><box size="0.016626 0.016626 0.048141"/></geometry></collision>
    <inertial><origin xyz="0.023162 0.006186 -0.002149"/><mass value="0.01000"/><inertia ixx="2.3175e-06" ixy="0" ixz="0" iyy="2.3175e-06" iyz="0" izz="2.3175e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.020418" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015296 0.015296 0.040836"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020418" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015296 0.015296 0.040836"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020418"/><mass value="0.01000"/><inertia ixx="1.6676e-06" ixy="0" ixz="0" iyy="1.6676e-06" iyz="0" izz="1.6676e-06"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008313"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008313"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3821e-07" ixy="0" ixz="0" iyy="1.3821e-07" iyz="0" izz="1.3821e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.019583" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008313" length="0.039166"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019583" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008313" length="0.039166"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019583"/><mass value="0.01000"/><inertia ixx="6.1359e-06" ixy="0" ixz="0" iyy="6.1359e-06" iyz="0" izz="6.1359e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.014852" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007648" length="0.029705"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014852" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007648" length="0.029705"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014852"/><mass value="0.01000"/><inertia ixx="3.5294e-06" ixy="0" ixz="0" iyy="3.5294e-06" iyz="0" izz="3.5294e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.006474 0.011945 0.000134" rpy="1.542884 1.208450 2.618809"/><geometry><sphere radius="0.013588"/></geometry></visual>
    <collision><origin xyz="0.006474 0.011945 0.000134" rpy="1.542884 1.208450 2.618809"/><geometry><sphere radius="0.013588"/></geometry></collision>
    <inertial><origin xyz="0.006474 0.011945 0.000134"/><mass value="0.01000"/><inertia ixx="7.3851e-07" ixy="0" ixz="0" iyy="7.3851e-07" iyz="0" izz="7.3851e-07"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008313"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008313"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3821e-07" ixy="0" ixz="0" iyy="1.3821e-07" iyz="0" izz="1.3821e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023760" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.016626 0.016626 0.047520"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023760" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.016626 0.016626 0.047520"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023760"/><mass value="0.01000"/><inertia ixx="2.2581e-06" ixy="0" ixz="0" iyy="2.2581e-06" iyz="0" izz="2.2581e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.007689 -0.011967 -0.011573" rpy="-2.282107 0.258709 -2.787483"/><geometry><box size="0.015296 0.015296 0.036675"/></geometry></visual>
    <collision><origin xyz="0.007689 -0.011967 -0.011573" rpy="-2.282107 0.258709 -2.787483"/><geometry><box size="0.015296 0.015296 0.036675"/></geometry></collision>
    <inertial><origin xyz="0.007689 -0.011967 -0.011573"/><mass value="0.01000"/><inertia ixx="1.3450e-06" ixy="0" ixz="0" iyy="1.3450e-06" iyz="0" izz="1.3450e-06"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.003430 0.000840 -0.000094" rpy="1.609963 0.820490 1.839712"/><geometry><sphere radius="0.007066"/></geometry></visual>
    <collision><origin xyz="0.003430 0.000840 -0.000094" rpy="1.609963 0.820490 1.839712"/><geometry><sphere radius="0.007066"/></geometry></collision>
    <inertial><origin xyz="0.003430 0.000840 -0.000094"/><mass value="0.00400"/><inertia ixx="7.9888e-08" ixy="0" ixz="0" iyy="7.9888e-08" iyz="0" izz="7.9888e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.013934 -0.034318 0.009742" rpy="1.972520 -0.165247 2.796460"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000549 -0.026994 -0.043667" rpy="-2.613090 0.543945 1.381691"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.37739" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02454" upper="0.36308" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.087433" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.021255 -0.043701 -0.016559" rpy="0.287283 0.880069 2.462987"/>
    <axis xyz="0.560749 0.665905 -0.492068"/>
    <limit lower="0.00000" upper="0.27394" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.475863 0.894807 -1.481934"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.38600" upper="1.00563" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.071444" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.69594" upper="-0.03589" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.043281 -0.027338 -0.003894" rpy="-1.245194 1.166633 1.887868"/>
    <axis xyz="0.592210 0.576535 0.562934"/>
    <limit lower="0.00000" upper="0.27816" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.168293 -0.872982 0.749577"/>
    <axis xyz="0.186795 -0.862690 -0.469972"/>
    <limit lower="-1.40421" upper="0.48691" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.046325 0.012372 -0.004298" rpy="1.672124 -0.489259 1.784030"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.83271" upper="0.64510" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.25736" offset="-0.01712"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.041584 0.016814 -0.024977" rpy="2.939506 -0.783552 -2.543150"/>
    <axis xyz="-0.000000 -0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.43558" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.71109" upper="0.16032" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.039166" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.10882" upper="0.89663" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 -0.000000 0.029705" rpy="1.559544 -0.496657 -1.927651"/>
    <axis xyz="-0.307123 0.176984 -0.935068"/>
    <limit lower="-0.18095" upper="0.66510" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="-0.012058 0.010370 -0.048815" rpy="-2.648672 -0.314084 2.354844"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.32499" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.000000 0.000000 0.047520" rpy="-2.339453 -0.432698 -3.092445"/>
    <axis xyz="0.906742 0.335215 0.255833"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_pad"/>
    <origin xyz="0.015378 -0.023934 -0.023145" rpy="-1.907771 0.468830 -0.865403"/>
  </joint>
</robot>
