<?xml version="1.0"?>
<robot name="proc_row_9000017">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.116600" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016598" length="0.233201"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.116600" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016598" length="0.233201"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.116600"/><mass value="0.50000"/><inertia ixx="1.0876e-02" ixy="0" ixz="0" iyy="1.0876e-02" iyz="0" izz="1.0876e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.018785 -0.026018 0.016191" rpy="-1.101711 -0.084381 -2.558933"/><geometry><box size="0.077362 0.033651 0.071888"/></geometry></visual>
    <collision><origin xyz="0.018785 -0.026018 0.016191" rpy="-1.101711 -0.084381 -2.558933"/><geometry><box size="0.077362 0.033651 0.071888"/></geometry></collision>
    <inertial><origin xyz="0.018785 -0.026018 0.016191"/><mass value="0.30000"/><inertia ixx="1.7954e-04" ixy="0" ixz="0" iyy="1.7954e-04" iyz="0" izz="1.7954e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.032197" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021869 0.021869 0.064393"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032197" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021869 0.021869 0.064393"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032197"/><mass value="0.01000"/><inertia ixx="4.1465e-06" ixy="0" ixz="0" iyy="4.1465e-06" iyz="0" izz="4.1465e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.003727 0.005328 0.007180" rpy="0.706565 0.226402 2.274051"/><geometry><box size="0.020119 0.020119 0.019373"/></geometry></visual>
    <collision><origin xyz="0.003727 0.005328 0.007180" rpy="0.706565 0.226402 2.274051"/><geometry><box size="0.020119 0.020119 0.019373"/></geometry></collision>
    <inertial><origin xyz="0.003727 0.005328 0.007180"/><mass value="0.01000"/><inertia ixx="4.0479e-07" ixy="0" ixz="0" iyy="4.0479e-07" iyz="0" izz="4.0479e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009940"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009940"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9762e-07" ixy="0" ixz="0" iyy="1.9762e-07" iyz="0" izz="1.9762e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.012518" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009940" length="0.025036"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012518" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009940" length="0.025036"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012518"/><mass value="0.01000"/><inertia ixx="2.5073e-06" ixy="0" ixz="0" iyy="2.5073e-06" iyz="0" izz="2.5073e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.003095 0.004827 -0.009738" rpy="-2.683610 0.281132 -1.082861"/><geometry><cylinder radius="0.009145" length="0.022602"/></geometry></visual>
    <collision><origin xyz="0.003095 0.004827 -0.009738" rpy="-2.683610 0.281132 -1.082861"/><geometry><cylinder radius="0.009145" length="0.022602"/></geometry></collision>
    <inertial><origin xyz="0.003095 0.004827 -0.009738"/><mass value="0.01000"/><inertia ixx="2.0434e-06" ixy="0" ixz="0" iyy="2.0434e-06" iyz="0" izz="2.0434e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010083" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008350" length="0.020166"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010083" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008350" length="0.020166"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010083"/><mass value="0.01000"/><inertia ixx="1.6267e-06" ixy="0" ixz="0" iyy="1.6267e-06" iyz="0" izz="1.6267e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000036 -0.002325 0.003641" rpy="-0.568060 0.016710 -3.130811"/><geometry><cylinder radius="0.007555" length="0.008641"/></geometry></visual>
    <collision><origin xyz="-0.000036 -0.002325 0.003641" rpy="-0.568060 0.016710 -3.130811"/><geometry><cylinder radius="0.007555" length="0.008641"/></geometry></collision>
    <inertial><origin xyz="-0.000036 -0.002325 0.003641"/><mass value="0.01000"/><inertia ixx="2.9864e-07" ixy="0" ixz="0" iyy="2.9864e-07" iyz="0" izz="2.9864e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004225" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008449"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004225" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008449"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004225"/><mass value="0.00400"/><inertia ixx="1.1423e-07" ixy="0" ixz="0" iyy="1.1423e-07" iyz="0" izz="1.1423e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.908069 -0.225797 -2.069334"/><geometry><sphere radius="0.009940"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.908069 -0.225797 -2.069334"/><geometry><sphere radius="0.009940"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9762e-07" ixy="0" ixz="0" iyy="1.9762e-07" iyz="0" izz="1.9762e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.020232 -0.016677 -0.016681" rpy="2.243471 -0.532560 0.497051"/><geometry><cylinder radius="0.009940" length="0.062152"/></geometry></visual>
    <collision><origin xyz="0.020232 -0.016677 -0.016681" rpy="2.243471 -0.532560 0.497051"/><geometry><cylinder radius="0.009940" length="0.062152"/></geometry></collision>
    <inertial><origin xyz="0.020232 -0.016677 -0.016681"/><mass value="0.01000"/><inertia ixx="1.5452e-05" ixy="0" ixz="0" iyy="1.5452e-05" iyz="0" izz="1.5452e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009940"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009940"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9762e-07" ixy="0" ixz="0" iyy="1.9762e-07" iyz="0" izz="1.9762e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.004916 -0.012139 0.004597" rpy="1.222305 -0.245721 -0.296654"/><geometry><box size="0.019881 0.019881 0.027761"/></geometry></visual>
    <collision><origin xyz="-0.004916 -0.012139 0.004597" rpy="1.222305 -0.245721 -0.296654"/><geometry><box size="0.019881 0.019881 0.027761"/></geometry></collision>
    <inertial><origin xyz="-0.004916 -0.012139 0.004597"/><mass value="0.01000"/><inertia ixx="7.7066e-07" ixy="0" ixz="0" iyy="7.7066e-07" iyz="0" izz="7.7066e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012565" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009145" length="0.025129"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012565" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009145" length="0.025129"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012565"/><mass value="0.01000"/><inertia ixx="2.5259e-06" ixy="0" ixz="0" iyy="2.5259e-06" iyz="0" izz="2.5259e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.012341" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008350" length="0.024681"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012341" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008350" length="0.024681"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012341"/><mass value="0.01000"/><inertia ixx="2.4367e-06" ixy="0" ixz="0" iyy="2.4367e-06" iyz="0" izz="2.4367e-06"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009940"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009940"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9762e-07" ixy="0" ixz="0" iyy="1.9762e-07" iyz="0" izz="1.9762e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.023161" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019881 0.019881 0.046322"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023161" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019881 0.019881 0.046322"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023161"/><mass value="0.01000"/><inertia ixx="2.1457e-06" ixy="0" ixz="0" iyy="2.1457e-06" iyz="0" izz="2.1457e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017645" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018290 0.018290 0.035290"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017645" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018290 0.018290 0.035290"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017645"/><mass value="0.01000"/><inertia ixx="1.2454e-06" ixy="0" ixz="0" iyy="1.2454e-06" iyz="0" izz="1.2454e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.006288 -0.000201 0.004864" rpy="-0.758635 -0.568455 -2.119307"/><geometry><sphere radius="0.008350"/></geometry></visual>
    <collision><origin xyz="0.006288 -0.000201 0.004864" rpy="-0.758635 -0.568455 -2.119307"/><geometry><sphere radius="0.008350"/></geometry></collision>
    <inertial><origin xyz="0.006288 -0.000201 0.004864"/><mass value="0.01000"/><inertia ixx="2.7889e-07" ixy="0" ixz="0" iyy="2.7889e-07" iyz="0" izz="2.7889e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.950756 -0.693398 -1.943055"/>
    <axis xyz="0.716403 -0.470048 0.515578"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.027483 0.007391 0.003096" rpy="0.187699 -0.484701 0.608449"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.014400 -0.022658 -0.005240" rpy="-2.672507 -0.084381 -2.558933"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.033849 0.004995 -0.053557" rpy="3.141593 -0.799277 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.064393" rpy="0.638467 -0.394966 -2.322338"/>
    <axis xyz="0.630200 -0.743276 0.224473"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.007454 0.010657 0.014359" rpy="0.706565 0.226402 2.274051"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.022266 -0.062262 -0.015023" rpy="1.570796 -0.000000 -0.045542"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.24838" upper="0.24838" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67349" upper="-0.03283" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.025036" rpy="2.681459 -0.277426 -1.083425"/>
    <axis xyz="-0.450399 0.848626 0.277444"/>
    <limit lower="-0.67764" upper="-0.07764" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.006190 0.009653 -0.019477" rpy="-2.683610 0.281132 -1.082861"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.58072" upper="0.06390" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.020166" rpy="-0.568225 0.008284 3.123514"/>
    <axis xyz="0.999802 0.010780 0.016709"/>
    <limit lower="-1.11561" upper="-0.22943" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="1.21961" offset="-0.35736"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.000072 -0.004650 0.007283" rpy="-0.568060 0.016710 -3.130811"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.007422 -0.062262 -0.017334" rpy="-0.179205 -0.674835 2.214095"/>
    <axis xyz="-0.624768 0.139177 -0.768306"/>
    <limit lower="-0.32817" upper="0.32817" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.200014 -0.546859 -2.761608"/>
    <axis xyz="-0.757261 -0.410799 -0.507740"/>
    <limit lower="-1.67621" upper="-0.02402" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.040464 -0.033355 -0.033363" rpy="2.243471 -0.532560 0.497051"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.007422 -0.062262 -0.021341" rpy="1.570796 -0.000000 -0.031606"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.44024" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.208756 0.362047 -0.127406"/>
    <axis xyz="-0.927594 0.283541 -0.243256"/>
    <limit lower="-0.94590" upper="0.18116" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.009833 -0.024278 0.009195" rpy="1.222305 -0.245721 -0.296654"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09929" upper="0.78356" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.025129" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.18351" upper="0.80780" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="0.76620" offset="0.15744"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.022266 -0.062262 -0.025794" rpy="1.570796 -0.000000 -0.048291"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.31631" upper="0.31631" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07558" upper="0.93823" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.046322" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08646" upper="1.22094" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.035290" rpy="-0.041354 -0.912008 2.371453"/>
    <axis xyz="-0.439416 -0.719106 0.538331"/>
    <limit lower="0.04907" upper="1.13659" effort="2" velocity="4"/>
  </joint>
</robot>
