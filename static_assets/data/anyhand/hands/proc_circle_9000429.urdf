<?xml version="1.0"?>
<robot name="proc_circle_9000429">
  <link name="palm">
    <visual><origin xyz="-0.007757 0.012367 -0.009441" rpy="2.145120 0.027577 -2.563572"/><geometry><box size="0.099392 0.099392 0.034770"/></geometry></visual>
    <collision><origin xyz="-0.007757 0.012367 -0.009441" rpy="2.145120 0.027577 -2.563572"/><geometry><box size="0.099392 0.099392 0.034770"/></geometry></collision>
    <inertial><origin xyz="-0.007757 0.012367 -0.009441"/><mass value="0.30000"/><inertia ixx="2.9636e-04" ixy="0" ixz="0" iyy="2.9636e-04" iyz="0" izz="2.9636e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.197895 -0.120371 0.433536"/><geometry><sphere radius="0.008593"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.197895 -0.120371 0.433536"/><geometry><sphere radius="0.008593"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4769e-07" ixy="0" ixz="0" iyy="1.4769e-07" iyz="0" izz="1.4769e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.016202" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008593" length="0.032404"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.016202" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008593" length="0.032404"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.016202"/><mass value="0.01000"/><inertia ixx="4.2000e-06" ixy="0" ixz="0" iyy="4.2000e-06" iyz="0" izz="4.2000e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.011416" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015812 0.015812 0.022832"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011416" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015812 0.015812 0.022832"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011416"/><mass value="0.01000"/><inertia ixx="5.2130e-07" ixy="0" ixz="0" iyy="5.2130e-07" iyz="0" izz="5.2130e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.008510" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007218" length="0.017020"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008510" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007218" length="0.017020"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008510"/><mass value="0.01000"/><inertia ixx="1.1587e-06" ixy="0" ixz="0" iyy="1.1587e-06" iyz="0" izz="1.1587e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003652" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007304"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003652" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007304"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003652"/><mass value="0.00400"/><inertia ixx="8.5367e-08" ixy="0" ixz="0" iyy="8.5367e-08" iyz="0" izz="8.5367e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.289019 0.777017 1.669409"/><geometry><sphere radius="0.008593"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.289019 0.777017 1.669409"/><geometry><sphere radius="0.008593"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4769e-07" ixy="0" ixz="0" iyy="1.4769e-07" iyz="0" izz="1.4769e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.017109 0.008175 0.001529" rpy="1.459771 -0.759266 -1.939952"/><geometry><box size="0.017187 0.017187 0.038046"/></geometry></visual>
    <collision><origin xyz="-0.017109 0.008175 0.001529" rpy="1.459771 -0.759266 -1.939952"/><geometry><box size="0.017187 0.017187 0.038046"/></geometry></collision>
    <inertial><origin xyz="-0.017109 0.008175 0.001529"/><mass value="0.01000"/><inertia ixx="1.4475e-06" ixy="0" ixz="0" iyy="1.4475e-06" iyz="0" izz="1.4475e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.005978 0.011662 0.011145" rpy="0.366325 -0.803937 -2.533958"/><geometry><cylinder radius="0.007906" length="0.034406"/></geometry></visual>
    <collision><origin xyz="0.005978 0.011662 0.011145" rpy="0.366325 -0.803937 -2.533958"/><geometry><cylinder radius="0.007906" length="0.034406"/></geometry></collision>
    <inertial><origin xyz="0.005978 0.011662 0.011145"/><mass value="0.01000"/><inertia ixx="4.7350e-06" ixy="0" ixz="0" iyy="4.7350e-06" iyz="0" izz="4.7350e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.010304" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010304"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010304" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010304"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010304"/><mass value="0.01000"/><inertia ixx="4.2472e-07" ixy="0" ixz="0" iyy="4.2472e-07" iyz="0" izz="4.2472e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008593"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008593"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4769e-07" ixy="0" ixz="0" iyy="1.4769e-07" iyz="0" izz="1.4769e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.021579" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017187 0.017187 0.043157"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021579" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017187 0.017187 0.043157"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021579"/><mass value="0.01000"/><inertia ixx="1.8625e-06" ixy="0" ixz="0" iyy="1.8625e-06" iyz="0" izz="1.8625e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.014291 0.013025 -0.006861" rpy="-2.048222 -0.755715 -0.490766"/><geometry><box size="0.015812 0.015812 0.041033"/></geometry></visual>
    <collision><origin xyz="0.014291 0.013025 -0.006861" rpy="-2.048222 -0.755715 -0.490766"/><geometry><box size="0.015812 0.015812 0.041033"/></geometry></collision>
    <inertial><origin xyz="0.014291 0.013025 -0.006861"/><mass value="0.01000"/><inertia ixx="1.6837e-06" ixy="0" ixz="0" iyy="1.6837e-06" iyz="0" izz="1.6837e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008593"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008593"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4769e-07" ixy="0" ixz="0" iyy="1.4769e-07" iyz="0" izz="1.4769e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.012191 -0.015966 0.011425" rpy="-0.829885 0.748853 -1.932467"/><geometry><cylinder radius="0.008593" length="0.046220"/></geometry></visual>
    <collision><origin xyz="0.012191 -0.015966 0.011425" rpy="-0.829885 0.748853 -1.932467"/><geometry><cylinder radius="0.008593" length="0.046220"/></geometry></collision>
    <inertial><origin xyz="0.012191 -0.015966 0.011425"/><mass value="0.01000"/><inertia ixx="8.5451e-06" ixy="0" ixz="0" iyy="8.5451e-06" iyz="0" izz="8.5451e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.013338 0.006771 -0.011140" rpy="-2.581449 0.788298 0.254384"/><geometry><box size="0.015812 0.015812 0.037302"/></geometry></visual>
    <collision><origin xyz="-0.013338 0.006771 -0.011140" rpy="-2.581449 0.788298 0.254384"/><geometry><box size="0.015812 0.015812 0.037302"/></geometry></collision>
    <inertial><origin xyz="-0.013338 0.006771 -0.011140"/><mass value="0.01000"/><inertia ixx="1.3915e-06" ixy="0" ixz="0" iyy="1.3915e-06" iyz="0" izz="1.3915e-06"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008593"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008593"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4769e-07" ixy="0" ixz="0" iyy="1.4769e-07" iyz="0" izz="1.4769e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.010365 -0.016350 -0.000207" rpy="1.593677 1.084838 0.585229"/><geometry><cylinder radius="0.008593" length="0.038719"/></geometry></visual>
    <collision><origin xyz="0.010365 -0.016350 -0.000207" rpy="1.593677 1.084838 0.585229"/><geometry><cylinder radius="0.008593" length="0.038719"/></geometry></collision>
    <inertial><origin xyz="0.010365 -0.016350 -0.000207"/><mass value="0.01000"/><inertia ixx="5.9965e-06" ixy="0" ixz="0" iyy="5.9965e-06" iyz="0" izz="5.9965e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.005209 0.004596 -0.011344" rpy="-2.711078 -0.352705 -0.203007"/><geometry><box size="0.015812 0.015812 0.026605"/></geometry></visual>
    <collision><origin xyz="0.005209 0.004596 -0.011344" rpy="-2.711078 -0.352705 -0.203007"/><geometry><box size="0.015812 0.015812 0.026605"/></geometry></collision>
    <inertial><origin xyz="0.005209 0.004596 -0.011344"/><mass value="0.01000"/><inertia ixx="7.0782e-07" ixy="0" ixz="0" iyy="7.0782e-07" iyz="0" izz="7.0782e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.050731 0.995885 -0.950190"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.001205 0.035082 -0.045364" rpy="2.782336 0.037952 -2.728525"/>
    <axis xyz="0.024254 0.227876 -0.973388"/>
    <limit lower="0.00000" upper="0.28397" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.197895 -0.120371 0.433536"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.31316" upper="0.73720" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.032404" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07086" upper="0.70089" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.022832" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76450" upper="0.14459" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.017020" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.031874 0.014705 -0.045364" rpy="-2.332068 0.403808 -2.632934"/>
    <axis xyz="0.217460 0.696869 0.683436"/>
    <limit lower="0.00000" upper="0.48021" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.877020 0.368254 -2.159599"/>
    <axis xyz="0.261724 0.676477 -0.688389"/>
    <limit lower="-0.87248" upper="0.19661" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.034217 0.016350 0.003058" rpy="-0.740665 -0.173549 1.471732"/>
    <axis xyz="0.569674 0.396153 -0.720093"/>
    <limit lower="-0.96021" upper="0.04258" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.011955 0.023324 0.022289" rpy="0.366325 -0.803937 -2.533958"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.78823" upper="-0.02680" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.025138 -0.024501 -0.045364" rpy="3.087384 -0.000000 0.798235"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.35856" upper="0.35856" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.31310" upper="1.53972" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.043157" rpy="2.055631 -0.770554 0.463308"/>
    <axis xyz="-0.641883 0.343005 -0.685809"/>
    <limit lower="-1.11024" upper="-0.07388" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.028581 0.026049 -0.013722" rpy="2.052552 -0.225747 1.536510"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="-0.022011 -0.027344 -0.045364" rpy="2.883389 -0.000000 -0.677756"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.31710" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.949672 -0.555688 1.880816"/>
    <axis xyz="0.259175 0.685085 0.680799"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.024382 -0.031932 0.022851" rpy="0.956672 0.827521 -3.129189"/>
    <axis xyz="-0.682364 -0.177426 0.709154"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f4_spread"/>
    <origin xyz="-0.034815 0.004487 -0.045364" rpy="3.073304 -0.000000 -1.698964"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.47134" upper="0.47134" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.583448 -0.564960 1.091720"/>
    <axis xyz="0.389331 0.257997 -0.884228"/>
    <limit lower="-0.35591" upper="1.36248" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.020729 -0.032700 -0.000414" rpy="-2.635530 0.990972 -0.208311"/>
    <axis xyz="-0.919170 0.189205 -0.345438"/>
    <limit lower="-1.72597" upper="0.09916" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.00392" offset="-0.30815"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="0.010419 0.009191 -0.022689" rpy="-2.711078 -0.352705 -0.203007"/>
  </joint>
</robot>
