<?xml version="1.0"?>
<robot name="proc_row_9000027">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.051299" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.083930 0.028788 0.102598"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051299" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.083930 0.028788 0.102598"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051299"/><mass value="0.30000"/><inertia ixx="3.1579e-04" ixy="0" ixz="0" iyy="3.1579e-04" iyz="0" izz="3.1579e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.003686 -0.005949 0.000144" rpy="-1.537706 -0.900728 -2.612895"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.003686 -0.005949 0.000144" rpy="-1.537706 -0.900728 -2.612895"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.003686 -0.005949 0.000144"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009831"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009831"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9330e-07" ixy="0" ixz="0" iyy="1.9330e-07" iyz="0" izz="1.9330e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.013308" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019662 0.019662 0.026616"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013308" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019662 0.019662 0.026616"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013308"/><mass value="0.01000"/><inertia ixx="7.0843e-07" ixy="0" ixz="0" iyy="7.0843e-07" iyz="0" izz="7.0843e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.011931" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018089 0.018089 0.023863"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011931" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018089 0.018089 0.023863"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011931"/><mass value="0.01000"/><inertia ixx="5.6944e-07" ixy="0" ixz="0" iyy="5.6944e-07" iyz="0" izz="5.6944e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.008275 -0.007263 -0.000910" rpy="1.972166 -1.358467 -1.243711"/><geometry><cylinder radius="0.008258" length="0.022096"/></geometry></visual>
    <collision><origin xyz="-0.008275 -0.007263 -0.000910" rpy="1.972166 -1.358467 -1.243711"/><geometry><cylinder radius="0.008258" length="0.022096"/></geometry></collision>
    <inertial><origin xyz="-0.008275 -0.007263 -0.000910"/><mass value="0.01000"/><inertia ixx="1.9530e-06" ixy="0" ixz="0" iyy="1.9530e-06" iyz="0" izz="1.9530e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.004178" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008356"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004178" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008356"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004178"/><mass value="0.00400"/><inertia ixx="1.1172e-07" ixy="0" ixz="0" iyy="1.1172e-07" iyz="0" izz="1.1172e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008937"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008937"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5975e-07" ixy="0" ixz="0" iyy="1.5975e-07" iyz="0" izz="1.5975e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.021607 0.017992 -0.003663" rpy="-1.896986 1.155771 0.576239"/><geometry><cylinder radius="0.008937" length="0.056709"/></geometry></visual>
    <collision><origin xyz="-0.021607 0.017992 -0.003663" rpy="-1.896986 1.155771 0.576239"/><geometry><cylinder radius="0.008937" length="0.056709"/></geometry></collision>
    <inertial><origin xyz="-0.021607 0.017992 -0.003663"/><mass value="0.01000"/><inertia ixx="1.2863e-05" ixy="0" ixz="0" iyy="1.2863e-05" iyz="0" izz="1.2863e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.003036 0.004182 -0.005396" rpy="2.378494 -0.038124 -2.553408"/><geometry><cylinder radius="0.008222" length="0.014943"/></geometry></visual>
    <collision><origin xyz="-0.003036 0.004182 -0.005396" rpy="2.378494 -0.038124 -2.553408"/><geometry><cylinder radius="0.008222" length="0.014943"/></geometry></collision>
    <inertial><origin xyz="-0.003036 0.004182 -0.005396"/><mass value="0.01000"/><inertia ixx="8.9312e-07" ixy="0" ixz="0" iyy="8.9312e-07" iyz="0" izz="8.9312e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.006541" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007507" length="0.013082"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006541" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007507" length="0.013082"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006541"/><mass value="0.01000"/><inertia ixx="6.8453e-07" ixy="0" ixz="0" iyy="6.8453e-07" iyz="0" izz="6.8453e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.003910 0.002044 0.001681" rpy="-1.135062 -0.566678 -1.333974"/><geometry><cylinder radius="0.006792" length="0.009443"/></geometry></visual>
    <collision><origin xyz="0.003910 0.002044 0.001681" rpy="-1.135062 -0.566678 -1.333974"/><geometry><cylinder radius="0.006792" length="0.009443"/></geometry></collision>
    <inertial><origin xyz="0.003910 0.002044 0.001681"/><mass value="0.01000"/><inertia ixx="3.5667e-07" ixy="0" ixz="0" iyy="3.5667e-07" iyz="0" izz="3.5667e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.786831 -1.095688 0.509924"/><geometry><sphere radius="0.008937"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.786831 -1.095688 0.509924"/><geometry><sphere radius="0.008937"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5975e-07" ixy="0" ixz="0" iyy="1.5975e-07" iyz="0" izz="1.5975e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.030535" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017874 0.017874 0.061069"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.030535" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017874 0.017874 0.061069"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.030535"/><mass value="0.01000"/><inertia ixx="3.7295e-06" ixy="0" ixz="0" iyy="3.7295e-06" iyz="0" izz="3.7295e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.008749" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008222" length="0.017499"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008749" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008222" length="0.017499"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008749"/><mass value="0.01000"/><inertia ixx="1.2248e-06" ixy="0" ixz="0" iyy="1.2248e-06" iyz="0" izz="1.2248e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000194 0.005397 0.000248" rpy="-1.500308 0.859935 0.089465"/><geometry><cylinder radius="0.007507" length="0.010812"/></geometry></visual>
    <collision><origin xyz="-0.000194 0.005397 0.000248" rpy="-1.500308 0.859935 0.089465"/><geometry><cylinder radius="0.007507" length="0.010812"/></geometry></collision>
    <inertial><origin xyz="-0.000194 0.005397 0.000248"/><mass value="0.01000"/><inertia ixx="4.6764e-07" ixy="0" ixz="0" iyy="4.6764e-07" iyz="0" izz="4.6764e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008937"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008937"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5975e-07" ixy="0" ixz="0" iyy="1.5975e-07" iyz="0" izz="1.5975e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.016445" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017874 0.017874 0.032890"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016445" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017874 0.017874 0.032890"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016445"/><mass value="0.01000"/><inertia ixx="1.0817e-06" ixy="0" ixz="0" iyy="1.0817e-06" iyz="0" izz="1.0817e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015610" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008222" length="0.031219"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015610" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008222" length="0.031219"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015610"/><mass value="0.01000"/><inertia ixx="3.8985e-06" ixy="0" ixz="0" iyy="3.8985e-06" iyz="0" izz="3.8985e-06"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008937"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008937"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5975e-07" ixy="0" ixz="0" iyy="1.5975e-07" iyz="0" izz="1.5975e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.014290 -0.001689 -0.020316" rpy="-2.634345 -0.366461 2.261118"/><geometry><cylinder radius="0.008937" length="0.049792"/></geometry></visual>
    <collision><origin xyz="-0.014290 -0.001689 -0.020316" rpy="-2.634345 -0.366461 2.261118"/><geometry><cylinder radius="0.008937" length="0.049792"/></geometry></collision>
    <inertial><origin xyz="-0.014290 -0.001689 -0.020316"/><mass value="0.01000"/><inertia ixx="9.9169e-06" ixy="0" ixz="0" iyy="9.9169e-06" iyz="0" izz="9.9169e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.008425" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008222" length="0.016850"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008425" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008222" length="0.016850"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008425"/><mass value="0.01000"/><inertia ixx="1.1357e-06" ixy="0" ixz="0" iyy="1.1357e-06" iyz="0" izz="1.1357e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.001532 0.001295 -0.003226" rpy="-2.736559 0.392413 0.140550"/><geometry><sphere radius="0.007597"/></geometry></visual>
    <collision><origin xyz="-0.001532 0.001295 -0.003226" rpy="-2.736559 0.392413 0.140550"/><geometry><sphere radius="0.007597"/></geometry></collision>
    <inertial><origin xyz="-0.001532 0.001295 -0.003226"/><mass value="0.00400"/><inertia ixx="9.2335e-08" ixy="0" ixz="0" iyy="9.2335e-08" iyz="0" izz="9.2335e-08"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.014394 0.030780" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.014394 0.030780" rpy="0.598959 -0.720430 2.365343"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.006018 0.047373 -0.035349" rpy="-2.443884 0.261031 -0.786809"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.03303" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.12179" upper="0.01532" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.026616" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02180" upper="0.12623" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.023863" rpy="-1.695383 0.846585 -1.468426"/>
    <axis xyz="-0.067707 0.199565 -0.977543"/>
    <limit lower="-0.84027" upper="0.00013" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="-0.016551 -0.014526 -0.001819" rpy="1.972166 -1.358467 -1.243711"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.061623 0.054517 0.030618" rpy="0.031891 -0.870591 -2.611347"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.46851" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.771672 0.866432 -1.021456"/>
    <axis xyz="-0.338102 -0.219700 0.915106"/>
    <limit lower="-0.60813" upper="0.12334" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.043213 0.035983 -0.007327" rpy="2.369870 -1.280176 -0.590849"/>
    <axis xyz="0.831345 0.554449 -0.038114"/>
    <limit lower="-0.62544" upper="-0.02544" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.006073 0.008364 -0.010791" rpy="2.378494 -0.038124 -2.553408"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19314" upper="0.51096" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.013082" rpy="0.882488 -0.975703 1.209915"/>
    <axis xyz="0.197942 -0.820140 0.536832"/>
    <limit lower="-0.09863" upper="0.65096" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.007820 0.004088 0.003363" rpy="0.787074 -0.614506 -1.650118"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.050729 0.051569 0.044208" rpy="-0.462494 -0.777855 1.770453"/>
    <axis xyz="0.653444 0.611047 -0.446802"/>
    <limit lower="-0.24602" upper="0.24602" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.786831 -1.095688 0.509924"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87226" upper="0.07434" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.061069" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93911" upper="-0.02998" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.017499" rpy="1.524796 0.035973 -0.862820"/>
    <axis xyz="-0.649877 -0.058297 0.757800"/>
    <limit lower="-0.75410" upper="0.00046" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000389 0.010794 0.000497" rpy="-1.500308 0.859935 0.089465"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.041965 0.045184 0.057882" rpy="0.031676 -0.864866 -2.611066"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.45478" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18541" upper="0.06697" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.032890" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.22883" upper="-0.02249" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.88339" offset="-0.13165"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.033644 0.038084 0.071572" rpy="0.034709 -0.937149 -2.614931"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.48691" upper="0.48691" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.058644 0.611370 2.383301"/>
    <axis xyz="-0.594504 0.719845 0.358314"/>
    <limit lower="0.06966" upper="1.62732" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.028580 -0.003378 -0.040632" rpy="-2.634345 -0.366461 2.261118"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06991" upper="1.31310" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="-0.000000 0.000000 0.016850" rpy="2.759833 0.415026 -0.022353"/>
  </joint>
</robot>
