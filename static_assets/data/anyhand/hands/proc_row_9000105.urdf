<?xml version="1.0"?>
<robot name="proc_row_9000105">
  <link name="post">
    <visual><origin xyz="-0.012874 0.058142 0.083968" rpy="0.461814 -0.424768 -2.232089"/><geometry><cylinder radius="0.016318" length="0.205882"/></geometry></visual>
    <collision><origin xyz="-0.012874 0.058142 0.083968" rpy="0.461814 -0.424768 -2.232089"/><geometry><cylinder radius="0.016318" length="0.205882"/></geometry></collision>
    <inertial><origin xyz="-0.012874 0.058142 0.083968"/><mass value="0.50000"/><inertia ixx="8.4775e-03" ixy="0" ixz="0" iyy="8.4775e-03" iyz="0" izz="8.4775e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.050662" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.061529 0.022231 0.101325"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050662" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.061529 0.022231 0.101325"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050662"/><mass value="0.30000"/><inertia ixx="3.0800e-04" ixy="0" ixz="0" iyy="3.0800e-04" iyz="0" izz="3.0800e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009732"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009732"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8941e-07" ixy="0" ixz="0" iyy="1.8941e-07" iyz="0" izz="1.8941e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.032334 0.017867 0.005529" rpy="-1.418265 0.227929 1.100691"/><geometry><box size="0.019463 0.019463 0.074707"/></geometry></visual>
    <collision><origin xyz="-0.032334 0.017867 0.005529" rpy="-1.418265 0.227929 1.100691"/><geometry><box size="0.019463 0.019463 0.074707"/></geometry></collision>
    <inertial><origin xyz="-0.032334 0.017867 0.005529"/><mass value="0.01000"/><inertia ixx="5.5811e-06" ixy="0" ixz="0" iyy="5.5811e-06" iyz="0" izz="5.5811e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.006131" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008953" length="0.012261"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006131" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008953" length="0.012261"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006131"/><mass value="0.01000"/><inertia ixx="6.0134e-07" ixy="0" ixz="0" iyy="6.0134e-07" iyz="0" izz="6.0134e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008847"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008847"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5653e-07" ixy="0" ixz="0" iyy="1.5653e-07" iyz="0" izz="1.5653e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.008436 -0.008700 -0.029818" rpy="-2.965668 -0.345405 -2.824238"/><geometry><box size="0.017694 0.017694 0.064372"/></geometry></visual>
    <collision><origin xyz="-0.008436 -0.008700 -0.029818" rpy="-2.965668 -0.345405 -2.824238"/><geometry><box size="0.017694 0.017694 0.064372"/></geometry></collision>
    <inertial><origin xyz="-0.008436 -0.008700 -0.029818"/><mass value="0.01000"/><inertia ixx="4.1438e-06" ixy="0" ixz="0" iyy="4.1438e-06" iyz="0" izz="4.1438e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.014925 0.012908 0.000646" rpy="1.529085 -0.667791 -2.258000"/><geometry><box size="0.016278 0.016278 0.039486"/></geometry></visual>
    <collision><origin xyz="-0.014925 0.012908 0.000646" rpy="1.529085 -0.667791 -2.258000"/><geometry><box size="0.016278 0.016278 0.039486"/></geometry></collision>
    <inertial><origin xyz="-0.014925 0.012908 0.000646"/><mass value="0.01000"/><inertia ixx="1.5592e-06" ixy="0" ixz="0" iyy="1.5592e-06" iyz="0" izz="1.5592e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.311750 -1.235165 2.231586"/><geometry><sphere radius="0.008847"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.311750 -1.235165 2.231586"/><geometry><sphere radius="0.008847"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5653e-07" ixy="0" ixz="0" iyy="1.5653e-07" iyz="0" izz="1.5653e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.030214" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008847" length="0.060429"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030214" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008847" length="0.060429"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030214"/><mass value="0.01000"/><inertia ixx="1.4607e-05" ixy="0" ixz="0" iyy="1.4607e-05" iyz="0" izz="1.4607e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000114 0.004850 -0.002810" rpy="-3.021778 -1.041568 1.408761"/><geometry><box size="0.016278 0.016278 0.011213"/></geometry></visual>
    <collision><origin xyz="0.000114 0.004850 -0.002810" rpy="-3.021778 -1.041568 1.408761"/><geometry><box size="0.016278 0.016278 0.011213"/></geometry></collision>
    <inertial><origin xyz="0.000114 0.004850 -0.002810"/><mass value="0.01000"/><inertia ixx="2.6498e-07" ixy="0" ixz="0" iyy="2.6498e-07" iyz="0" izz="2.6498e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008847"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008847"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5653e-07" ixy="0" ixz="0" iyy="1.5653e-07" iyz="0" izz="1.5653e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.019911 0.015739 0.005718" rpy="-0.629693 1.295382 0.020825"/><geometry><cylinder radius="0.008847" length="0.052034"/></geometry></visual>
    <collision><origin xyz="0.019911 0.015739 0.005718" rpy="-0.629693 1.295382 0.020825"/><geometry><cylinder radius="0.008847" length="0.052034"/></geometry></collision>
    <inertial><origin xyz="0.019911 0.015739 0.005718"/><mass value="0.01000"/><inertia ixx="1.0830e-05" ixy="0" ixz="0" iyy="1.0830e-05" iyz="0" izz="1.0830e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.006045 -0.001099 0.002096" rpy="0.498138 -1.194375 2.432506"/><geometry><box size="0.016278 0.016278 0.012983"/></geometry></visual>
    <collision><origin xyz="0.006045 -0.001099 0.002096" rpy="0.498138 -1.194375 2.432506"/><geometry><box size="0.016278 0.016278 0.012983"/></geometry></collision>
    <inertial><origin xyz="0.006045 -0.001099 0.002096"/><mass value="0.01000"/><inertia ixx="2.6498e-07" ixy="0" ixz="0" iyy="2.6498e-07" iyz="0" izz="2.6498e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008847"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008847"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5653e-07" ixy="0" ixz="0" iyy="1.5653e-07" iyz="0" izz="1.5653e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.012753 0.015888 -0.007243" rpy="-2.669883 -1.185263 1.743923"/><geometry><box size="0.017694 0.017694 0.043244"/></geometry></visual>
    <collision><origin xyz="-0.012753 0.015888 -0.007243" rpy="-2.669883 -1.185263 1.743923"/><geometry><box size="0.017694 0.017694 0.043244"/></geometry></collision>
    <inertial><origin xyz="-0.012753 0.015888 -0.007243"/><mass value="0.01000"/><inertia ixx="1.8700e-06" ixy="0" ixz="0" iyy="1.8700e-06" iyz="0" izz="1.8700e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.001534 -0.005488 0.006149" rpy="0.452538 -0.617144 0.599467"/><geometry><box size="0.016278 0.016278 0.016768"/></geometry></visual>
    <collision><origin xyz="-0.001534 -0.005488 0.006149" rpy="0.452538 -0.617144 0.599467"/><geometry><box size="0.016278 0.016278 0.016768"/></geometry></collision>
    <inertial><origin xyz="-0.001534 -0.005488 0.006149"/><mass value="0.01000"/><inertia ixx="2.8115e-07" ixy="0" ixz="0" iyy="2.8115e-07" iyz="0" izz="2.8115e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.007255" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014863 0.014863 0.014510"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007255" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014863 0.014863 0.014510"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007255"/><mass value="0.01000"/><inertia ixx="2.2090e-07" ixy="0" ixz="0" iyy="2.2090e-07" iyz="0" izz="2.2090e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 0.000000 0.003523" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006724" length="0.007045"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003523" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006724" length="0.007045"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003523"/><mass value="0.01000"/><inertia ixx="1.9854e-07" ixy="0" ixz="0" iyy="1.9854e-07" iyz="0" izz="1.9854e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.003760" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007520"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003760" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007520"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003760"/><mass value="0.00400"/><inertia ixx="9.0476e-08" ixy="0" ixz="0" iyy="9.0476e-08" iyz="0" izz="9.0476e-08"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.461814 -0.424768 -2.232089"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.030397 -0.013116" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.026340 -0.029375 0.020597" rpy="-1.570796 -0.000000 2.282080"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.68092" upper="0.68092" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.270709 1.046382 -0.492220"/>
    <axis xyz="-0.441265 -0.868462 0.225961"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.064667 0.035734 0.011057" rpy="-1.418265 0.227929 1.100691"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.012261" rpy="-1.369107 -0.094519 1.379333"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.016126 -0.001621 0.112172" rpy="0.000000 0.016325 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.39606" upper="0.39606" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.857701 0.265188 -2.755356"/>
    <axis xyz="-0.893952 -0.293624 0.338578"/>
    <limit lower="-0.15904" upper="1.35065" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.016871 -0.017400 -0.059635" rpy="-1.514241 -0.479964 0.986872"/>
    <axis xyz="0.498108 0.606971 -0.619253"/>
    <limit lower="-1.11990" upper="0.01642" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.029851 0.025816 0.001293" rpy="1.529085 -0.667791 -2.258000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.005375 -0.006521 0.112172" rpy="-1.216098 -0.310628 -1.790772"/>
    <axis xyz="-0.929198 -0.355508 -0.101024"/>
    <limit lower="0.00000" upper="0.33170" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.311750 -1.235165 2.231586"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01215" upper="1.08266" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.060429" rpy="2.095956 -0.020298 1.489241"/>
    <axis xyz="-0.081449 -0.498254 -0.863197"/>
    <limit lower="-1.22641" upper="0.15995" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000228 0.009700 -0.005620" rpy="-3.021778 -1.041568 1.408761"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.005375 0.001573 0.112172" rpy="0.000000 0.116297 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.46177" upper="0.46177" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.222315 -0.871535 -1.134692"/>
    <axis xyz="-0.271886 -0.005663 0.962313"/>
    <limit lower="-1.24536" upper="-0.05708" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.039822 0.031479 0.011436" rpy="-3.008081 -0.536034 0.451086"/>
    <axis xyz="0.278989 -0.239356 -0.929986"/>
    <limit lower="-1.19456" upper="-0.00047" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.016126 -0.004231 0.112172" rpy="0.000000 -0.107371 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.24140" upper="0.24140" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.998540 0.630816 1.651101"/>
    <axis xyz="0.064780 -0.370432 -0.926598"/>
    <limit lower="-0.67495" upper="-0.07495" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.025505 0.031775 -0.014486" rpy="1.170864 -0.940113 -2.623415"/>
    <axis xyz="-0.673335 -0.460126 -0.578709"/>
    <limit lower="-0.54100" upper="0.08210" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.003069 -0.010977 0.012298" rpy="0.452538 -0.617144 0.599467"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.52158" upper="0.07842" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.014510" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66457" upper="0.02423" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_pad"/>
    <origin xyz="-0.000000 0.000000 0.007045" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
