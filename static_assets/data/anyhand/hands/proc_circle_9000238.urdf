<?xml version="1.0"?>
<robot name="proc_circle_9000238">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010989" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.124777 0.124777 0.021978"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010989" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.124777 0.124777 0.021978"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010989"/><mass value="0.30000"/><inertia ixx="4.6708e-04" ixy="0" ixz="0" iyy="4.6708e-04" iyz="0" izz="4.6708e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.003054 0.005060 0.003751" rpy="-0.212182 -0.990568 -0.775677"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.003054 0.005060 0.003751" rpy="-0.212182 -0.990568 -0.775677"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.003054 0.005060 0.003751"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007672"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007672"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1770e-07" ixy="0" ixz="0" iyy="1.1770e-07" iyz="0" izz="1.1770e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.027183" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007672" length="0.054366"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.027183" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007672" length="0.054366"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.027183"/><mass value="0.01000"/><inertia ixx="1.1823e-05" ixy="0" ixz="0" iyy="1.1823e-05" iyz="0" izz="1.1823e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.024432" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014116 0.014116 0.048864"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.024432" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014116 0.014116 0.048864"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.024432"/><mass value="0.01000"/><inertia ixx="2.3877e-06" ixy="0" ixz="0" iyy="2.3877e-06" iyz="0" izz="2.3877e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007672"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007672"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1770e-07" ixy="0" ixz="0" iyy="1.1770e-07" iyz="0" izz="1.1770e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.020245" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015343 0.015343 0.040489"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020245" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015343 0.015343 0.040489"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020245"/><mass value="0.01000"/><inertia ixx="1.6394e-06" ixy="0" ixz="0" iyy="1.6394e-06" iyz="0" izz="1.6394e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.006663 0.015054 -0.003998" rpy="3.100625 1.332369 -1.196275"/><geometry><box size="0.014116 0.014116 0.033882"/></geometry></visual>
    <collision><origin xyz="-0.006663 0.015054 -0.003998" rpy="3.100625 1.332369 -1.196275"/><geometry><box size="0.014116 0.014116 0.033882"/></geometry></collision>
    <inertial><origin xyz="-0.006663 0.015054 -0.003998"/><mass value="0.01000"/><inertia ixx="1.1480e-06" ixy="0" ixz="0" iyy="1.1480e-06" iyz="0" izz="1.1480e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="2.630808 0.052620 -0.450846"/><geometry><sphere radius="0.007672"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="2.630808 0.052620 -0.450846"/><geometry><sphere radius="0.007672"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1770e-07" ixy="0" ixz="0" iyy="1.1770e-07" iyz="0" izz="1.1770e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.007008 0.019340 -0.009771" rpy="2.954501 -1.118887 1.430549"/><geometry><box size="0.015343 0.015343 0.045546"/></geometry></visual>
    <collision><origin xyz="0.007008 0.019340 -0.009771" rpy="2.954501 -1.118887 1.430549"/><geometry><box size="0.015343 0.015343 0.045546"/></geometry></collision>
    <inertial><origin xyz="0.007008 0.019340 -0.009771"/><mass value="0.01000"/><inertia ixx="2.0745e-06" ixy="0" ixz="0" iyy="2.0745e-06" iyz="0" izz="2.0745e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.003296 0.006919 -0.015470" rpy="3.080135 0.456113 -1.265080"/><geometry><box size="0.014116 0.014116 0.034529"/></geometry></visual>
    <collision><origin xyz="-0.003296 0.006919 -0.015470" rpy="3.080135 0.456113 -1.265080"/><geometry><box size="0.014116 0.014116 0.034529"/></geometry></collision>
    <inertial><origin xyz="-0.003296 0.006919 -0.015470"/><mass value="0.01000"/><inertia ixx="1.1922e-06" ixy="0" ixz="0" iyy="1.1922e-06" iyz="0" izz="1.1922e-06"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007672"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007672"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1770e-07" ixy="0" ixz="0" iyy="1.1770e-07" iyz="0" izz="1.1770e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.023033" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015343 0.015343 0.046066"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023033" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015343 0.015343 0.046066"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023033"/><mass value="0.01000"/><inertia ixx="2.1220e-06" ixy="0" ixz="0" iyy="2.1220e-06" iyz="0" izz="2.1220e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016441" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014116 0.014116 0.032882"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016441" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014116 0.014116 0.032882"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016441"/><mass value="0.01000"/><inertia ixx="1.0812e-06" ixy="0" ixz="0" iyy="1.0812e-06" iyz="0" izz="1.0812e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.014337" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.012888 0.012888 0.028674"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014337" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.012888 0.012888 0.028674"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014337"/><mass value="0.01000"/><inertia ixx="8.2218e-07" ixy="0" ixz="0" iyy="8.2218e-07" iyz="0" izz="8.2218e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.208788 -0.451430 -2.691588"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.053075 -0.020481 0.011772" rpy="2.087631 0.648614 1.045009"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.30644" upper="0.30644" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.17036" upper="0.40076" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.054366" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11617" upper="1.04481" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.67530" offset="0.20446"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.005545 -0.056448 0.012565" rpy="2.139075 -0.628283 0.063721"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.30644" upper="0.30644" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.040489" rpy="1.830361 0.404215 -1.476685"/>
    <axis xyz="-0.086399 0.219803 0.971711"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.021567 -0.019516 -0.050289" rpy="1.311770 -0.968509 -2.159013"/>
    <axis xyz="-0.254308 -0.420022 -0.871154"/>
    <limit lower="-0.30644" upper="0.30644" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.188475 -0.193445 -1.948971"/>
    <axis xyz="-0.061043 -0.432396 -0.899615"/>
    <limit lower="-1.17036" upper="0.40076" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.014016 0.038679 -0.019542" rpy="-1.578326 -0.250963 2.890479"/>
    <axis xyz="0.270208 -0.856143 -0.440462"/>
    <limit lower="0.07300" upper="1.24554" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.039493 0.010639 -0.041257" rpy="-2.514350 0.749443 3.052693"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.30644" upper="0.30644" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40076" upper="1.17036" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.046066" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.88620" upper="0.19631" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.032882" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13198" upper="1.31384" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="-1.24324" offset="0.16209"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.028674" rpy="0.092553 1.335423 2.727605"/>
  </joint>
</robot>
