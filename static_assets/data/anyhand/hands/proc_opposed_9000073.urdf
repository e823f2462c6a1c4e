<?xml version="1.0"?>
<robot name="proc_opposed_9000073">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.061708" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013722" length="0.123416"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.061708" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013722" length="0.123416"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.061708"/><mass value="0.50000"/><inertia ixx="3.0463e-03" ixy="0" ixz="0" iyy="3.0463e-03" iyz="0" izz="3.0463e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.007296 0.005120 -0.009269" rpy="2.454038 0.368913 2.596434"/><geometry><box size="0.082300 0.087600 0.025718"/></geometry></visual>
    <collision><origin xyz="0.007296 0.005120 -0.009269" rpy="2.454038 0.368913 2.596434"/><geometry><box size="0.082300 0.087600 0.025718"/></geometry></collision>
    <inertial><origin xyz="0.007296 0.005120 -0.009269"/><mass value="0.30000"/><inertia ixx="2.3021e-04" ixy="0" ixz="0" iyy="2.3021e-04" iyz="0" izz="2.3021e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003352 0.002161 0.000302" rpy="1.412049 -1.072846 2.283234"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003352 0.002161 0.000302" rpy="1.412049 -1.072846 2.283234"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003352 0.002161 0.000302"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.014649" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015571 0.015571 0.029298"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014649" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015571 0.015571 0.029298"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014649"/><mass value="0.01000"/><inertia ixx="8.5835e-07" ixy="0" ixz="0" iyy="8.5835e-07" iyz="0" izz="8.5835e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.006883" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007163" length="0.013765"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006883" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007163" length="0.013765"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006883"/><mass value="0.01000"/><inertia ixx="7.5791e-07" ixy="0" ixz="0" iyy="7.5791e-07" iyz="0" izz="7.5791e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.003959 -0.003096 -0.003580" rpy="-2.494742 -0.756850 -1.496687"/><geometry><cylinder radius="0.006540" length="0.012341"/></geometry></visual>
    <collision><origin xyz="0.003959 -0.003096 -0.003580" rpy="-2.494742 -0.756850 -1.496687"/><geometry><cylinder radius="0.006540" length="0.012341"/></geometry></collision>
    <inertial><origin xyz="0.003959 -0.003096 -0.003580"/><mass value="0.01000"/><inertia ixx="6.0925e-07" ixy="0" ixz="0" iyy="6.0925e-07" iyz="0" izz="6.0925e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.002228 0.000882 -0.000556" rpy="-2.483771 1.280835 -2.086119"/><geometry><box size="0.011834 0.011834 0.004919"/></geometry></visual>
    <collision><origin xyz="0.002228 0.000882 -0.000556" rpy="-2.483771 1.280835 -2.086119"/><geometry><box size="0.011834 0.011834 0.004919"/></geometry></collision>
    <inertial><origin xyz="0.002228 0.000882 -0.000556"/><mass value="0.01000"/><inertia ixx="1.4004e-07" ixy="0" ixz="0" iyy="1.4004e-07" iyz="0" izz="1.4004e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.003193 0.004939 0.012433" rpy="-0.140191 0.420442 0.664076"/><geometry><box size="0.015571 0.015571 0.027507"/></geometry></visual>
    <collision><origin xyz="0.003193 0.004939 0.012433" rpy="-0.140191 0.420442 0.664076"/><geometry><box size="0.015571 0.015571 0.027507"/></geometry></collision>
    <inertial><origin xyz="0.003193 0.004939 0.012433"/><mass value="0.01000"/><inertia ixx="7.5665e-07" ixy="0" ixz="0" iyy="7.5665e-07" iyz="0" izz="7.5665e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.002282 -0.003170 -0.006354" rpy="3.046104 0.543721 0.763760"/><geometry><cylinder radius="0.007163" length="0.014917"/></geometry></visual>
    <collision><origin xyz="-0.002282 -0.003170 -0.006354" rpy="3.046104 0.543721 0.763760"/><geometry><cylinder radius="0.007163" length="0.014917"/></geometry></collision>
    <inertial><origin xyz="-0.002282 -0.003170 -0.006354"/><mass value="0.01000"/><inertia ixx="8.9011e-07" ixy="0" ixz="0" iyy="8.9011e-07" iyz="0" izz="8.9011e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.004572" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013079 0.013079 0.009144"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004572" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013079 0.013079 0.009144"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004572"/><mass value="0.01000"/><inertia ixx="1.7107e-07" ixy="0" ixz="0" iyy="1.7107e-07" iyz="0" izz="1.7107e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.003957 -0.000687 -0.002012" rpy="2.101848 -0.485440 1.131308"/><geometry><sphere radius="0.005917"/></geometry></visual>
    <collision><origin xyz="0.003957 -0.000687 -0.002012" rpy="2.101848 -0.485440 1.131308"/><geometry><sphere radius="0.005917"/></geometry></collision>
    <inertial><origin xyz="0.003957 -0.000687 -0.002012"/><mass value="0.01000"/><inertia ixx="1.4004e-07" ixy="0" ixz="0" iyy="1.4004e-07" iyz="0" izz="1.4004e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.017036" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015571 0.015571 0.034072"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017036" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015571 0.015571 0.034072"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017036"/><mass value="0.01000"/><inertia ixx="1.1609e-06" ixy="0" ixz="0" iyy="1.1609e-06" iyz="0" izz="1.1609e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.005452 0.012404 -0.002079" rpy="-1.741801 0.470531 -0.492236"/><geometry><box size="0.014325 0.014325 0.027415"/></geometry></visual>
    <collision><origin xyz="0.005452 0.012404 -0.002079" rpy="-1.741801 0.470531 -0.492236"/><geometry><box size="0.014325 0.014325 0.027415"/></geometry></collision>
    <inertial><origin xyz="0.005452 0.012404 -0.002079"/><mass value="0.01000"/><inertia ixx="7.5160e-07" ixy="0" ixz="0" iyy="7.5160e-07" iyz="0" izz="7.5160e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.012710 -0.000207 -0.003393" rpy="1.993040 0.890181 -1.218609"/><geometry><cylinder radius="0.006540" length="0.026313"/></geometry></visual>
    <collision><origin xyz="-0.012710 -0.000207 -0.003393" rpy="1.993040 0.890181 -1.218609"/><geometry><cylinder radius="0.006540" length="0.026313"/></geometry></collision>
    <inertial><origin xyz="-0.012710 -0.000207 -0.003393"/><mass value="0.01000"/><inertia ixx="2.7696e-06" ixy="0" ixz="0" iyy="2.7696e-06" iyz="0" izz="2.7696e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.002691 -0.007060 -0.006308" rpy="-2.320193 -0.345732 -2.472042"/><geometry><sphere radius="0.009843"/></geometry></visual>
    <collision><origin xyz="0.002691 -0.007060 -0.006308" rpy="-2.320193 -0.345732 -2.472042"/><geometry><sphere radius="0.009843"/></geometry></collision>
    <inertial><origin xyz="0.002691 -0.007060 -0.006308"/><mass value="0.01000"/><inertia ixx="3.8750e-07" ixy="0" ixz="0" iyy="3.8750e-07" iyz="0" izz="3.8750e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.019779 -0.027161 0.015558" rpy="0.898478 0.830294 -1.160652"/><geometry><cylinder radius="0.007785" length="0.074053"/></geometry></visual>
    <collision><origin xyz="-0.019779 -0.027161 0.015558" rpy="0.898478 0.830294 -1.160652"/><geometry><cylinder radius="0.007785" length="0.074053"/></geometry></collision>
    <inertial><origin xyz="-0.019779 -0.027161 0.015558"/><mass value="0.01000"/><inertia ixx="2.1935e-05" ixy="0" ixz="0" iyy="2.1935e-05" iyz="0" izz="2.1935e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.687119 -0.448234 0.605493"/>
    <axis xyz="0.740998 0.354968 0.570018"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.000867 -0.000791 0.001619" rpy="-3.085518 -0.233544 -1.559236"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.820009 -1.253976 -1.747016"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.050127 0.024887 0.003949" rpy="2.353272 0.368913 2.596434"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15720" upper="0.98461" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.029298" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02195" upper="-0.01151" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.79737" offset="-0.18686"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.013765" rpy="-2.428476 -0.696570 -1.500563"/>
    <axis xyz="0.053828 -0.725007 0.686634"/>
    <limit lower="-0.32414" upper="1.23424" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.27725" offset="-0.07336"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.007918 -0.006193 -0.007160" rpy="-2.098082 0.463399 -0.184027"/>
    <axis xyz="0.140903 0.248784 0.958255"/>
    <limit lower="-1.24245" upper="-0.17934" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.84350" offset="-0.36193"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.004455 0.001764 -0.001113" rpy="0.343759 -0.106318 -1.074305"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.003290 0.053292 -0.017229" rpy="3.087970 0.989684 -3.069349"/>
    <axis xyz="-0.718903 -0.562654 0.408164"/>
    <limit lower="-0.47902" upper="0.38929" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.006386 0.009879 0.024865" rpy="-2.384064 0.670334 1.700212"/>
    <axis xyz="-0.618086 -0.591900 0.517324"/>
    <limit lower="-0.65400" upper="-0.03665" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.004565 -0.006340 -0.012708" rpy="3.046104 0.543721 0.763760"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.57578" upper="0.17776" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.009144" rpy="-2.812387 -1.077706 0.651763"/>
    <axis xyz="-0.376321 -0.800418 -0.466597"/>
    <limit lower="-0.65092" upper="-0.05092" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.007913 -0.001375 -0.004024" rpy="2.101848 -0.485440 1.131308"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.036998 -0.025021 -0.033953" rpy="-2.490702 -0.368913 -0.545159"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65836" upper="0.16600" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.034072" rpy="1.736875 -0.409025 -0.543062"/>
    <axis xyz="-0.785508 0.421239 0.453360"/>
    <limit lower="-0.70166" upper="0.02692" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.010903 0.024808 -0.004158" rpy="1.685438 -0.172028 -1.720838"/>
    <axis xyz="0.217068 -0.590647 -0.777186"/>
    <limit lower="0.08424" upper="0.87123" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.025420 -0.000413 -0.006786" rpy="2.093239 -0.149054 1.919315"/>
    <axis xyz="-0.737704 -0.583910 0.338885"/>
    <limit lower="0.33080" upper="1.37465" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="1.19931" offset="0.27977"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.005381 -0.014120 -0.012616" rpy="-2.320193 -0.345732 -2.472042"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.009840 0.003385 -0.055131" rpy="2.626200 -0.092049 -1.859185"/>
    <axis xyz="0.269015 -0.618704 -0.738130"/>
    <limit lower="-0.44859" upper="1.59555" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="-0.039558 -0.054321 0.031115" rpy="-1.251877 -0.236339 1.121570"/>
  </joint>
</robot>
