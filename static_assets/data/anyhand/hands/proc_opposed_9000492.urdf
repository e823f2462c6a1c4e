<?xml version="1.0"?>
<robot name="proc_opposed_9000492">
  <link name="post">
    <visual><origin xyz="-0.039161 -0.047100 -0.044390" rpy="2.578508 -0.803845 -1.544627"/><geometry><cylinder radius="0.022125" length="0.151294"/></geometry></visual>
    <collision><origin xyz="-0.039161 -0.047100 -0.044390" rpy="2.578508 -0.803845 -1.544627"/><geometry><cylinder radius="0.022125" length="0.151294"/></geometry></collision>
    <inertial><origin xyz="-0.039161 -0.047100 -0.044390"/><mass value="0.50000"/><inertia ixx="4.5780e-03" ixy="0" ixz="0" iyy="4.5780e-03" iyz="0" izz="4.5780e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.001000 0.017989 -0.006093" rpy="-1.922108 0.373965 -0.077595"/><geometry><box size="0.084631 0.082083 0.038038"/></geometry></visual>
    <collision><origin xyz="-0.001000 0.017989 -0.006093" rpy="-1.922108 0.373965 -0.077595"/><geometry><box size="0.084631 0.082083 0.038038"/></geometry></collision>
    <inertial><origin xyz="-0.001000 0.017989 -0.006093"/><mass value="0.30000"/><inertia ixx="2.1487e-04" ixy="0" ixz="0" iyy="2.1487e-04" iyz="0" izz="2.1487e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.019710 0.010460 -0.000023" rpy="-1.572410 0.888805 1.081639"/><geometry><cylinder radius="0.010142" length="0.044628"/></geometry></visual>
    <collision><origin xyz="-0.019710 0.010460 -0.000023" rpy="-1.572410 0.888805 1.081639"/><geometry><cylinder radius="0.010142" length="0.044628"/></geometry></collision>
    <inertial><origin xyz="-0.019710 0.010460 -0.000023"/><mass value="0.01000"/><inertia ixx="7.9665e-06" ixy="0" ixz="0" iyy="7.9665e-06" iyz="0" izz="7.9665e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013761" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013761"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013761" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013761"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013761"/><mass value="0.01000"/><inertia ixx="7.5741e-07" ixy="0" ixz="0" iyy="7.5741e-07" iyz="0" izz="7.5741e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 -0.000000 0.004310" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008621"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004310" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008621"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004310"/><mass value="0.00400"/><inertia ixx="1.1891e-07" ixy="0" ixz="0" iyy="1.1891e-07" iyz="0" izz="1.1891e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.030488" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020284 0.020284 0.060975"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030488" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020284 0.020284 0.060975"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030488"/><mass value="0.01000"/><inertia ixx="3.7180e-06" ixy="0" ixz="0" iyy="3.7180e-06" iyz="0" izz="3.7180e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.005391 0.016612 0.001393" rpy="-1.481313 -0.474560 0.272825"/><geometry><cylinder radius="0.009331" length="0.035041"/></geometry></visual>
    <collision><origin xyz="-0.005391 0.016612 0.001393" rpy="-1.481313 -0.474560 0.272825"/><geometry><cylinder radius="0.009331" length="0.035041"/></geometry></collision>
    <inertial><origin xyz="-0.005391 0.016612 0.001393"/><mass value="0.01000"/><inertia ixx="4.9116e-06" ixy="0" ixz="0" iyy="4.9116e-06" iyz="0" izz="4.9116e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.008212 0.008682 0.019077" rpy="0.038402 -0.558457 -2.400753"/><geometry><cylinder radius="0.010142" length="0.045022"/></geometry></visual>
    <collision><origin xyz="0.008212 0.008682 0.019077" rpy="0.038402 -0.558457 -2.400753"/><geometry><cylinder radius="0.010142" length="0.045022"/></geometry></collision>
    <inertial><origin xyz="0.008212 0.008682 0.019077"/><mass value="0.01000"/><inertia ixx="8.1081e-06" ixy="0" ixz="0" iyy="8.1081e-06" iyz="0" izz="8.1081e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.019708" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009331" length="0.039416"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019708" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009331" length="0.039416"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019708"/><mass value="0.01000"/><inertia ixx="6.2146e-06" ixy="0" ixz="0" iyy="6.2146e-06" iyz="0" izz="6.2146e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000487 0.004251 -0.000522" rpy="2.315867 -1.391167 2.518682"/><geometry><sphere radius="0.008621"/></geometry></visual>
    <collision><origin xyz="-0.000487 0.004251 -0.000522" rpy="2.315867 -1.391167 2.518682"/><geometry><sphere radius="0.008621"/></geometry></collision>
    <inertial><origin xyz="-0.000487 0.004251 -0.000522"/><mass value="0.00400"/><inertia ixx="1.1891e-07" ixy="0" ixz="0" iyy="1.1891e-07" iyz="0" izz="1.1891e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.006551 0.022244 0.006422" rpy="1.291907 -0.247767 -2.785082"/><geometry><cylinder radius="0.010142" length="0.048123"/></geometry></visual>
    <collision><origin xyz="-0.006551 0.022244 0.006422" rpy="1.291907 -0.247767 -2.785082"/><geometry><cylinder radius="0.010142" length="0.048123"/></geometry></collision>
    <inertial><origin xyz="-0.006551 0.022244 0.006422"/><mass value="0.01000"/><inertia ixx="9.2634e-06" ixy="0" ixz="0" iyy="9.2634e-06" iyz="0" izz="9.2634e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.012308 0.003056 0.004159" rpy="-0.854106 1.076570 -0.673148"/><geometry><cylinder radius="0.009331" length="0.026692"/></geometry></visual>
    <collision><origin xyz="0.012308 0.003056 0.004159" rpy="-0.854106 1.076570 -0.673148"/><geometry><cylinder radius="0.009331" length="0.026692"/></geometry></collision>
    <inertial><origin xyz="0.012308 0.003056 0.004159"/><mass value="0.01000"/><inertia ixx="2.8498e-06" ixy="0" ixz="0" iyy="2.8498e-06" iyz="0" izz="2.8498e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.010229 0.003977 0.000251" rpy="1.536362 0.844079 -1.967357"/><geometry><box size="0.017039 0.017039 0.021956"/></geometry></visual>
    <collision><origin xyz="-0.010229 0.003977 0.000251" rpy="1.536362 0.844079 -1.967357"/><geometry><box size="0.017039 0.017039 0.021956"/></geometry></collision>
    <inertial><origin xyz="-0.010229 0.003977 0.000251"/><mass value="0.01000"/><inertia ixx="4.8208e-07" ixy="0" ixz="0" iyy="4.8208e-07" iyz="0" izz="4.8208e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.004310" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008621"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004310" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008621"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004310"/><mass value="0.00400"/><inertia ixx="1.1891e-07" ixy="0" ixz="0" iyy="1.1891e-07" iyz="0" izz="1.1891e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.020200" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020284 0.020284 0.040400"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.020200" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020284 0.020284 0.040400"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.020200"/><mass value="0.01000"/><inertia ixx="1.6322e-06" ixy="0" ixz="0" iyy="1.6322e-06" iyz="0" izz="1.6322e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.010696" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018662 0.018662 0.021391"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010696" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018662 0.018662 0.021391"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010696"/><mass value="0.01000"/><inertia ixx="4.5758e-07" ixy="0" ixz="0" iyy="4.5758e-07" iyz="0" izz="4.5758e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.002268 0.004382 -0.001016" rpy="1.852538 -0.759078 2.467349"/><geometry><sphere radius="0.008519"/></geometry></visual>
    <collision><origin xyz="0.002268 0.004382 -0.001016" rpy="1.852538 -0.759078 2.467349"/><geometry><sphere radius="0.008519"/></geometry></collision>
    <inertial><origin xyz="0.002268 0.004382 -0.001016"/><mass value="0.01000"/><inertia ixx="2.9032e-07" ixy="0" ixz="0" iyy="2.9032e-07" iyz="0" izz="2.9032e-07"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.002529 0.003489 -0.000114" rpy="-1.630794 1.115529 -0.681148"/><geometry><sphere radius="0.008621"/></geometry></visual>
    <collision><origin xyz="0.002529 0.003489 -0.000114" rpy="-1.630794 1.115529 -0.681148"/><geometry><sphere radius="0.008621"/></geometry></collision>
    <inertial><origin xyz="0.002529 0.003489 -0.000114"/><mass value="0.00400"/><inertia ixx="1.1891e-07" ixy="0" ixz="0" iyy="1.1891e-07" iyz="0" izz="1.1891e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.578508 -0.803845 -1.544627"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.244234 -0.052577 -1.192701"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.038700 0.040982 -0.029294" rpy="0.262111 -0.543288 -0.993986"/>
    <axis xyz="0.296185 0.556420 -0.776319"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.039420 0.020920 -0.000045" rpy="-1.572410 0.888805 1.081639"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.027521" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.012553 0.038949 -0.039586" rpy="-2.041582 0.373965 -0.077595"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.060975" rpy="1.487157 0.312774 0.450401"/>
    <axis xyz="-0.856595 -0.239677 -0.456947"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.010782 0.033225 0.002785" rpy="-1.481313 -0.474560 0.272825"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.013594 0.036916 -0.049878" rpy="2.193505 0.515061 2.960047"/>
    <axis xyz="-0.625795 -0.572372 0.529878"/>
    <limit lower="-0.47512" upper="1.32926" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.016424 0.017365 0.038154" rpy="0.038402 -0.558457 -2.400753"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13590" upper="1.64210" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.039416" rpy="1.693020 0.113238 1.717364"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.018868 0.058010 0.017728" rpy="-0.405668 0.007109 -0.309678"/>
    <axis xyz="-0.908503 -0.338349 0.245240"/>
    <limit lower="-0.19632" upper="1.16998" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.013102 0.044489 0.012843" rpy="2.070889 -0.237309 2.266162"/>
    <axis xyz="0.370877 -0.295734 -0.880336"/>
    <limit lower="-0.11911" upper="0.95608" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.024615 0.006112 0.008317" rpy="1.128822 -0.027406 -2.756428"/>
    <axis xyz="-0.256631 -0.612858 -0.747359"/>
    <limit lower="-0.08987" upper="0.84008" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_pad"/>
    <origin xyz="-0.020459 0.007955 0.000502" rpy="1.536362 0.844079 -1.967357"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.033426 0.053944 -0.002856" rpy="1.859669 -0.373965 3.063998"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14392" upper="0.15162" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.040400" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.22886" upper="1.18184" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.01170" offset="-0.02547"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 -0.000000 0.021391" rpy="1.798652 -0.467000 2.258394"/>
    <axis xyz="0.566723 -0.452916 -0.688253"/>
    <limit lower="-1.56324" upper="-0.12789" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="1.03073" offset="-0.33417"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_pad"/>
    <origin xyz="0.004536 0.008765 -0.002032" rpy="3.133829 0.405963 2.065363"/>
  </joint>
</robot>
