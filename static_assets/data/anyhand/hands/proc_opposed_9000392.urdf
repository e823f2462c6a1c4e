<?xml version="1.0"?>
<robot name="proc_opposed_9000392">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017158" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.058211 0.078211 0.034316"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017158" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.058211 0.078211 0.034316"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017158"/><mass value="0.30000"/><inertia ixx="1.8351e-04" ixy="0" ixz="0" iyy="1.8351e-04" iyz="0" izz="1.8351e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008627"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008627"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4884e-07" ixy="0" ixz="0" iyy="1.4884e-07" iyz="0" izz="1.4884e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.007540 0.006386 0.011644" rpy="-0.703031 0.033333 -0.828788"/><geometry><cylinder radius="0.008627" length="0.030544"/></geometry></visual>
    <collision><origin xyz="0.007540 0.006386 0.011644" rpy="-0.703031 0.033333 -0.828788"/><geometry><cylinder radius="0.008627" length="0.030544"/></geometry></collision>
    <inertial><origin xyz="0.007540 0.006386 0.011644"/><mass value="0.01000"/><inertia ixx="3.7317e-06" ixy="0" ixz="0" iyy="3.7317e-06" iyz="0" izz="3.7317e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005075 0.002777 -0.010467" rpy="-2.816677 0.393562 -1.920090"/><geometry><cylinder radius="0.007936" length="0.023918"/></geometry></visual>
    <collision><origin xyz="0.005075 0.002777 -0.010467" rpy="-2.816677 0.393562 -1.920090"/><geometry><cylinder radius="0.007936" length="0.023918"/></geometry></collision>
    <inertial><origin xyz="0.005075 0.002777 -0.010467"/><mass value="0.01000"/><inertia ixx="2.2883e-06" ixy="0" ixz="0" iyy="2.2883e-06" iyz="0" izz="2.2883e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.002858 -0.009446 0.006360" rpy="-0.962239 0.325229 -2.628683"/><geometry><cylinder radius="0.007246" length="0.023482"/></geometry></visual>
    <collision><origin xyz="0.002858 -0.009446 0.006360" rpy="-0.962239 0.325229 -2.628683"/><geometry><cylinder radius="0.007246" length="0.023482"/></geometry></collision>
    <inertial><origin xyz="0.002858 -0.009446 0.006360"/><mass value="0.01000"/><inertia ixx="2.2055e-06" ixy="0" ixz="0" iyy="2.2055e-06" iyz="0" izz="2.2055e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008627"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008627"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4884e-07" ixy="0" ixz="0" iyy="1.4884e-07" iyz="0" izz="1.4884e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019721" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017253 0.017253 0.039441"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019721" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017253 0.017253 0.039441"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019721"/><mass value="0.01000"/><inertia ixx="1.5556e-06" ixy="0" ixz="0" iyy="1.5556e-06" iyz="0" izz="1.5556e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.018885" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015873 0.015873 0.037770"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.018885" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015873 0.015873 0.037770"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.018885"/><mass value="0.01000"/><inertia ixx="1.4266e-06" ixy="0" ixz="0" iyy="1.4266e-06" iyz="0" izz="1.4266e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.006729" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014493 0.014493 0.013459"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006729" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014493 0.014493 0.013459"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006729"/><mass value="0.01000"/><inertia ixx="2.1004e-07" ixy="0" ixz="0" iyy="2.1004e-07" iyz="0" izz="2.1004e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003666" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007333"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003666" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007333"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003666"/><mass value="0.00400"/><inertia ixx="8.6027e-08" ixy="0" ixz="0" iyy="8.6027e-08" iyz="0" izz="8.6027e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008627"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008627"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4884e-07" ixy="0" ixz="0" iyy="1.4884e-07" iyz="0" izz="1.4884e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.011368 0.003102 0.009997" rpy="0.806493 0.363038 -2.165290"/><geometry><box size="0.017253 0.017253 0.030905"/></geometry></visual>
    <collision><origin xyz="-0.011368 0.003102 0.009997" rpy="0.806493 0.363038 -2.165290"/><geometry><box size="0.017253 0.017253 0.030905"/></geometry></collision>
    <inertial><origin xyz="-0.011368 0.003102 0.009997"/><mass value="0.01000"/><inertia ixx="9.5511e-07" ixy="0" ixz="0" iyy="9.5511e-07" iyz="0" izz="9.5511e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.001654 0.000035 0.009572" rpy="0.059295 -0.160634 2.807416"/><geometry><cylinder radius="0.007936" length="0.019429"/></geometry></visual>
    <collision><origin xyz="0.001654 0.000035 0.009572" rpy="0.059295 -0.160634 2.807416"/><geometry><cylinder radius="0.007936" length="0.019429"/></geometry></collision>
    <inertial><origin xyz="0.001654 0.000035 0.009572"/><mass value="0.01000"/><inertia ixx="1.5099e-06" ixy="0" ixz="0" iyy="1.5099e-06" iyz="0" izz="1.5099e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.008105 0.000349 0.002510" rpy="0.582153 1.209047 0.656337"/><geometry><box size="0.014493 0.014493 0.016985"/></geometry></visual>
    <collision><origin xyz="0.008105 0.000349 0.002510" rpy="0.582153 1.209047 0.656337"/><geometry><box size="0.014493 0.014493 0.016985"/></geometry></collision>
    <inertial><origin xyz="0.008105 0.000349 0.002510"/><mass value="0.01000"/><inertia ixx="2.8849e-07" ixy="0" ixz="0" iyy="2.8849e-07" iyz="0" izz="2.8849e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.003089" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006556"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003089" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006556"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003089"/><mass value="0.01000"/><inertia ixx="1.7194e-07" ixy="0" ixz="0" iyy="1.7194e-07" iyz="0" izz="1.7194e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.264908 0.856833 -0.338154"/><geometry><sphere radius="0.008627"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.264908 0.856833 -0.338154"/><geometry><sphere radius="0.008627"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4884e-07" ixy="0" ixz="0" iyy="1.4884e-07" iyz="0" izz="1.4884e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.033878 -0.016393 0.014092" rpy="-1.075683 -0.740694 -2.370888"/><geometry><cylinder radius="0.008627" length="0.080375"/></geometry></visual>
    <collision><origin xyz="0.033878 -0.016393 0.014092" rpy="-1.075683 -0.740694 -2.370888"/><geometry><cylinder radius="0.008627" length="0.080375"/></geometry></collision>
    <inertial><origin xyz="0.033878 -0.016393 0.014092"/><mass value="0.01000"/><inertia ixx="2.5841e-05" ixy="0" ixz="0" iyy="2.5841e-05" iyz="0" izz="2.5841e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.005312 0.009264 -0.006230" rpy="2.255228 -0.648362 -3.078787"/><geometry><cylinder radius="0.007936" length="0.024727"/></geometry></visual>
    <collision><origin xyz="-0.005312 0.009264 -0.006230" rpy="2.255228 -0.648362 -3.078787"/><geometry><cylinder radius="0.007936" length="0.024727"/></geometry></collision>
    <inertial><origin xyz="-0.005312 0.009264 -0.006230"/><mass value="0.01000"/><inertia ixx="2.4457e-06" ixy="0" ixz="0" iyy="2.4457e-06" iyz="0" izz="2.4457e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.040033 -0.001448 0.076815" rpy="-0.209920 -0.146972 0.424806"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.026479 0.016479 -0.044943" rpy="2.966884 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.28238" upper="0.28238" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.501647 -0.516395 0.681437"/>
    <axis xyz="0.675395 -0.736703 -0.033327"/>
    <limit lower="-0.35365" upper="0.77201" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.015081 0.012772 0.023289" rpy="-2.975230 -1.080898 -3.055095"/>
    <axis xyz="-0.316070 -0.867780 -0.383480"/>
    <limit lower="0.02053" upper="0.70045" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.010149 0.005554 -0.020934" rpy="1.693616 0.046532 1.638538"/>
    <axis xyz="-0.825644 -0.464990 -0.319526"/>
    <limit lower="-0.12627" upper="0.59955" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.92043" offset="-0.09517"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.026479 -0.016479 -0.044943" rpy="3.097070 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.28482" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.44234" upper="0.81149" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.039441" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03514" upper="-0.07452" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.037770" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.26537" upper="0.99479" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-0.65522" offset="0.26654"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.013459" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.026479 0.016479 -0.044943" rpy="2.946932 -0.000000 1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.48568" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.300848 0.826639 2.454332"/>
    <axis xyz="0.523584 0.774437 0.355115"/>
    <limit lower="-0.72089" upper="0.37439" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.022735 0.006203 0.019993" rpy="-0.880602 -0.228381 1.336488"/>
    <axis xyz="-0.932519 0.323768 0.159944"/>
    <limit lower="-0.12442" upper="0.73120" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.003308 0.000070 0.019145" rpy="0.712074 -1.367166 1.905197"/>
    <axis xyz="-0.280380 -0.215963 0.935279"/>
    <limit lower="-0.56888" upper="0.03112" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.016211 0.000699 0.005021" rpy="0.582153 1.209047 0.656337"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01027" upper="0.58973" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.026479 -0.016479 -0.044943" rpy="-1.267553 -0.029711 2.475367"/>
    <axis xyz="-0.201103 0.885484 -0.418899"/>
    <limit lower="-0.34007" upper="0.34007" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.908721 -0.094966 2.011210"/>
    <axis xyz="-0.529457 -0.514121 0.674800"/>
    <limit lower="-0.31551" upper="1.28322" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.067756 -0.032786 0.028183" rpy="-2.276357 1.305166 1.500694"/>
    <axis xyz="-0.795503 -0.050028 0.603881"/>
    <limit lower="0.01546" upper="1.58837" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.010625 0.018528 -0.012461" rpy="2.258584 -0.332663 1.767237"/>
  </joint>
</robot>
