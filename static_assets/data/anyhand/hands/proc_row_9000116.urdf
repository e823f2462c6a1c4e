<?xml version="1.0"?>
<robot name="proc_row_9000116">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.040558" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.088693 0.020143 0.081115"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.040558" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.088693 0.020143 0.081115"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.040558"/><mass value="0.30000"/><inertia ixx="2.3599e-04" ixy="0" ixz="0" iyy="2.3599e-04" iyz="0" izz="2.3599e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.001809 -0.001565 -0.003206" rpy="-2.642681 -0.420805 2.927094"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.001809 -0.001565 -0.003206" rpy="-2.642681 -0.420805 2.927094"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.001809 -0.001565 -0.003206"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.004560 0.000456 0.005291" rpy="0.356695 0.632288 0.662130"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.004560 0.000456 0.005291" rpy="0.356695 0.632288 0.662130"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.004560 0.000456 0.005291"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.195622 0.140067 1.752059"/><geometry><sphere radius="0.007290"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.195622 0.140067 1.752059"/><geometry><sphere radius="0.007290"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0627e-07" ixy="0" ixz="0" iyy="1.0627e-07" iyz="0" izz="1.0627e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.020323" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014579 0.014579 0.040646"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020323" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014579 0.014579 0.040646"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020323"/><mass value="0.01000"/><inertia ixx="1.6521e-06" ixy="0" ixz="0" iyy="1.6521e-06" iyz="0" izz="1.6521e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.008054" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006706" length="0.016108"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008054" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006706" length="0.016108"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008054"/><mass value="0.01000"/><inertia ixx="1.0379e-06" ixy="0" ixz="0" iyy="1.0379e-06" iyz="0" izz="1.0379e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000105 0.005013 0.000697" rpy="1.429285 0.218059 3.131781"/><geometry><box size="0.012246 0.012246 0.010125"/></geometry></visual>
    <collision><origin xyz="-0.000105 0.005013 0.000697" rpy="1.429285 0.218059 3.131781"/><geometry><box size="0.012246 0.012246 0.010125"/></geometry></collision>
    <inertial><origin xyz="-0.000105 0.005013 0.000697"/><mass value="0.01000"/><inertia ixx="1.4998e-07" ixy="0" ixz="0" iyy="1.4998e-07" iyz="0" izz="1.4998e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003098" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006196"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003098" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006196"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003098"/><mass value="0.00400"/><inertia ixx="6.1427e-08" ixy="0" ixz="0" iyy="6.1427e-08" iyz="0" izz="6.1427e-08"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.247259 -0.372597 -1.833839"/><geometry><sphere radius="0.006627"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.247259 -0.372597 -1.833839"/><geometry><sphere radius="0.006627"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.7831e-08" ixy="0" ixz="0" iyy="8.7831e-08" iyz="0" izz="8.7831e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.015123" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013254 0.013254 0.030247"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015123" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013254 0.013254 0.030247"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015123"/><mass value="0.01000"/><inertia ixx="9.1488e-07" ixy="0" ixz="0" iyy="9.1488e-07" iyz="0" izz="9.1488e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.008799 -0.002484 0.002544" rpy="1.286906 0.294596 1.211194"/><geometry><box size="0.012193 0.012193 0.018981"/></geometry></visual>
    <collision><origin xyz="0.008799 -0.002484 0.002544" rpy="1.286906 0.294596 1.211194"/><geometry><box size="0.012193 0.012193 0.018981"/></geometry></collision>
    <inertial><origin xyz="0.008799 -0.002484 0.002544"/><mass value="0.01000"/><inertia ixx="3.6028e-07" ixy="0" ixz="0" iyy="3.6028e-07" iyz="0" izz="3.6028e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.002574 -0.000940 -0.005125" rpy="2.732977 -0.280217 -1.789235"/><geometry><cylinder radius="0.005567" length="0.011624"/></geometry></visual>
    <collision><origin xyz="-0.002574 -0.000940 -0.005125" rpy="2.732977 -0.280217 -1.789235"/><geometry><cylinder radius="0.005567" length="0.011624"/></geometry></collision>
    <inertial><origin xyz="-0.002574 -0.000940 -0.005125"/><mass value="0.01000"/><inertia ixx="5.4043e-07" ixy="0" ixz="0" iyy="5.4043e-07" iyz="0" izz="5.4043e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.002553 -0.002378 -0.001987" rpy="2.282134 0.710341 1.332839"/><geometry><box size="0.010073 0.010073 0.008030"/></geometry></visual>
    <collision><origin xyz="0.002553 -0.002378 -0.001987" rpy="2.282134 0.710341 1.332839"/><geometry><box size="0.010073 0.010073 0.008030"/></geometry></collision>
    <inertial><origin xyz="0.002553 -0.002378 -0.001987"/><mass value="0.01000"/><inertia ixx="1.0146e-07" ixy="0" ixz="0" iyy="1.0146e-07" iyz="0" izz="1.0146e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006627"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006627"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.7831e-08" ixy="0" ixz="0" iyy="8.7831e-08" iyz="0" izz="8.7831e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016197" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006627" length="0.032393"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016197" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006627" length="0.032393"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016197"/><mass value="0.01000"/><inertia ixx="4.1972e-06" ixy="0" ixz="0" iyy="4.1972e-06" iyz="0" izz="4.1972e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.008717" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012193 0.012193 0.017435"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008717" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012193 0.012193 0.017435"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008717"/><mass value="0.01000"/><inertia ixx="3.0398e-07" ixy="0" ixz="0" iyy="3.0398e-07" iyz="0" izz="3.0398e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.006155" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005567" length="0.012311"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006155" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005567" length="0.012311"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006155"/><mass value="0.01000"/><inertia ixx="6.0622e-07" ixy="0" ixz="0" iyy="6.0622e-07" iyz="0" izz="6.0622e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000162 -0.003587 0.001808" rpy="-0.823439 0.847708 -2.489177"/><geometry><sphere radius="0.005036"/></geometry></visual>
    <collision><origin xyz="0.000162 -0.003587 0.001808" rpy="-0.823439 0.847708 -2.489177"/><geometry><sphere radius="0.005036"/></geometry></collision>
    <inertial><origin xyz="0.000162 -0.003587 0.001808"/><mass value="0.01000"/><inertia ixx="1.0146e-07" ixy="0" ixz="0" iyy="1.0146e-07" iyz="0" izz="1.0146e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.023258 -0.018384 -0.084193" rpy="1.348839 -1.309989 2.466624"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.010072 0.024335" rpy="-1.118833 -0.004063 -2.672216"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.010072 0.024335" rpy="-1.885293 -0.426125 0.797224"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.051064 -0.016978 0.000704" rpy="1.368360 0.096894 -2.313558"/>
    <axis xyz="0.383848 -0.061713 -0.921332"/>
    <limit lower="0.00000" upper="0.60539" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.195622 0.140067 1.752059"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80815" upper="0.10248" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.040646" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13490" upper="-0.04554" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.016108" rpy="1.432628 0.020799 -2.924294"/>
    <axis xyz="-0.976272 0.009579 -0.216335"/>
    <limit lower="0.20879" upper="1.34555" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.95172" offset="0.21545"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="-0.000211 0.010026 0.001394" rpy="1.429285 0.218059 3.131781"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.000007 -0.072461 -0.009464" rpy="1.023496 0.009255 2.597588"/>
    <axis xyz="-0.530693 0.436890 0.726287"/>
    <limit lower="-0.38143" upper="0.38143" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.247259 -0.372597 -1.833839"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10363" upper="0.82189" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.030247" rpy="-0.773443 -1.186837 -0.453427"/>
    <axis xyz="-0.336742 -0.895712 0.290354"/>
    <limit lower="-0.75906" upper="-0.03237" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.017599 -0.004967 0.005087" rpy="1.504075 1.033941 -2.291962"/>
    <axis xyz="-0.208254 -0.938159 0.276564"/>
    <limit lower="-0.16141" upper="0.73211" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.005148 -0.001879 -0.010251" rpy="1.061132 0.226482 -3.099959"/>
    <axis xyz="0.178707 0.736776 -0.652092"/>
    <limit lower="-0.14918" upper="0.77075" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.91764" offset="0.04893"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.005106 -0.004756 -0.003975" rpy="2.282134 0.710341 1.332839"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.039311 -0.042289 -0.044518" rpy="1.936568 0.627584 0.677538"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.48973" upper="0.48973" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04573" upper="0.64573" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.032393" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04829" upper="0.55171" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.017435" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08978" upper="0.71112" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.012311" rpy="-1.103888 -0.040365 2.124958"/>
    <axis xyz="-0.525802 -0.401725 -0.749766"/>
    <limit lower="0.16219" upper="1.00712" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.93013" offset="0.29569"/>
  </joint>
</robot>
