<?xml version="1.0"?>
<robot name="proc_circle_9000189">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.016843" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053851" length="0.033685"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016843" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053851" length="0.033685"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016843"/><mass value="0.30000"/><inertia ixx="3.4799e-04" ixy="0" ixz="0" iyy="3.4799e-04" iyz="0" izz="3.4799e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008282"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008282"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3719e-07" ixy="0" ixz="0" iyy="1.3719e-07" iyz="0" izz="1.3719e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.014583" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.016564 0.016564 0.029165"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014583" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.016564 0.016564 0.029165"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014583"/><mass value="0.01000"/><inertia ixx="8.5061e-07" ixy="0" ixz="0" iyy="8.5061e-07" iyz="0" izz="8.5061e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.014510" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007620" length="0.029020"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014510" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007620" length="0.029020"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014510"/><mass value="0.01000"/><inertia ixx="3.3686e-06" ixy="0" ixz="0" iyy="3.3686e-06" iyz="0" izz="3.3686e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.008113" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.013914 0.013914 0.016227"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.008113" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.013914 0.013914 0.016227"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.008113"/><mass value="0.01000"/><inertia ixx="2.6331e-07" ixy="0" ixz="0" iyy="2.6331e-07" iyz="0" izz="2.6331e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.006601" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006294" length="0.013203"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006601" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006294" length="0.013203"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006601"/><mass value="0.01000"/><inertia ixx="6.9724e-07" ixy="0" ixz="0" iyy="6.9724e-07" iyz="0" izz="6.9724e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008282"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008282"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3719e-07" ixy="0" ixz="0" iyy="1.3719e-07" iyz="0" izz="1.3719e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.021842" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016564 0.016564 0.043684"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021842" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016564 0.016564 0.043684"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021842"/><mass value="0.01000"/><inertia ixx="1.9083e-06" ixy="0" ixz="0" iyy="1.9083e-06" iyz="0" izz="1.9083e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.006551 -0.012363 0.004542" rpy="1.238543 0.328111 -0.597997"/><geometry><box size="0.015239 0.015239 0.029419"/></geometry></visual>
    <collision><origin xyz="-0.006551 -0.012363 0.004542" rpy="1.238543 0.328111 -0.597997"/><geometry><box size="0.015239 0.015239 0.029419"/></geometry></collision>
    <inertial><origin xyz="-0.006551 -0.012363 0.004542"/><mass value="0.01000"/><inertia ixx="8.6549e-07" ixy="0" ixz="0" iyy="8.6549e-07" iyz="0" izz="8.6549e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.007759 0.006891 -0.003199" rpy="-2.493607 1.192391 -0.042554"/><geometry><box size="0.013914 0.013914 0.021718"/></geometry></visual>
    <collision><origin xyz="-0.007759 0.006891 -0.003199" rpy="-2.493607 1.192391 -0.042554"/><geometry><box size="0.013914 0.013914 0.021718"/></geometry></collision>
    <inertial><origin xyz="-0.007759 0.006891 -0.003199"/><mass value="0.01000"/><inertia ixx="4.7168e-07" ixy="0" ixz="0" iyy="4.7168e-07" iyz="0" izz="4.7168e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.003620" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006294"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003620" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006294"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003620"/><mass value="0.01000"/><inertia ixx="1.5848e-07" ixy="0" ixz="0" iyy="1.5848e-07" iyz="0" izz="1.5848e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008282"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008282"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3719e-07" ixy="0" ixz="0" iyy="1.3719e-07" iyz="0" izz="1.3719e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.012693" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008282" length="0.025386"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012693" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008282" length="0.025386"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012693"/><mass value="0.01000"/><inertia ixx="2.5777e-06" ixy="0" ixz="0" iyy="2.5777e-06" iyz="0" izz="2.5777e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.008535" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007620" length="0.017070"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.008535" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007620" length="0.017070"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.008535"/><mass value="0.01000"/><inertia ixx="1.1656e-06" ixy="0" ixz="0" iyy="1.1656e-06" iyz="0" izz="1.1656e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.003481 -0.000250 0.005383" rpy="0.269839 -0.514463 -0.440441"/><geometry><box size="0.013914 0.013914 0.012830"/></geometry></visual>
    <collision><origin xyz="-0.003481 -0.000250 0.005383" rpy="0.269839 -0.514463 -0.440441"/><geometry><box size="0.013914 0.013914 0.012830"/></geometry></collision>
    <inertial><origin xyz="-0.003481 -0.000250 0.005383"/><mass value="0.01000"/><inertia ixx="1.9360e-07" ixy="0" ixz="0" iyy="1.9360e-07" iyz="0" izz="1.9360e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.005153" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006294" length="0.010305"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.005153" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006294" length="0.010305"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.005153"/><mass value="0.01000"/><inertia ixx="4.2480e-07" ixy="0" ixz="0" iyy="4.2480e-07" iyz="0" izz="4.2480e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-3.100136 -0.288330 1.921962"/><geometry><sphere radius="0.008282"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-3.100136 -0.288330 1.921962"/><geometry><sphere radius="0.008282"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3719e-07" ixy="0" ixz="0" iyy="1.3719e-07" iyz="0" izz="1.3719e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.001794 -0.035833 -0.007662" rpy="-2.223372 1.219709 2.569133"/><geometry><box size="0.016564 0.016564 0.073373"/></geometry></visual>
    <collision><origin xyz="0.001794 -0.035833 -0.007662" rpy="-2.223372 1.219709 2.569133"/><geometry><box size="0.016564 0.016564 0.073373"/></geometry></collision>
    <inertial><origin xyz="0.001794 -0.035833 -0.007662"/><mass value="0.01000"/><inertia ixx="5.3837e-06" ixy="0" ixz="0" iyy="5.3837e-06" iyz="0" izz="5.3837e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.002068" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007620"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002068" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007620"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002068"/><mass value="0.01000"/><inertia ixx="2.3223e-07" ixy="0" ixz="0" iyy="2.3223e-07" iyz="0" izz="2.3223e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008282"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008282"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3719e-07" ixy="0" ixz="0" iyy="1.3719e-07" iyz="0" izz="1.3719e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017638" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016564 0.016564 0.035276"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017638" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016564 0.016564 0.035276"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017638"/><mass value="0.01000"/><inertia ixx="1.2444e-06" ixy="0" ixz="0" iyy="1.2444e-06" iyz="0" izz="1.2444e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017404" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007620" length="0.034809"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017404" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007620" length="0.034809"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017404"/><mass value="0.01000"/><inertia ixx="4.8467e-06" ixy="0" ixz="0" iyy="4.8467e-06" iyz="0" izz="4.8467e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008476" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013914 0.013914 0.016951"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008476" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013914 0.013914 0.016951"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008476"/><mass value="0.01000"/><inertia ixx="2.8735e-07" ixy="0" ixz="0" iyy="2.8735e-07" iyz="0" izz="2.8735e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="-0.003124 -0.001622 0.007294" rpy="-0.359108 0.276741 2.678859"/><geometry><sphere radius="0.008099"/></geometry></visual>
    <collision><origin xyz="-0.003124 -0.001622 0.007294" rpy="-0.359108 0.276741 2.678859"/><geometry><sphere radius="0.008099"/></geometry></collision>
    <inertial><origin xyz="-0.003124 -0.001622 0.007294"/><mass value="0.01000"/><inertia ixx="2.6238e-07" ixy="0" ixz="0" iyy="2.6238e-07" iyz="0" izz="2.6238e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.062577 -0.073911 0.065356" rpy="1.428612 -0.559757 0.058981"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.035874 -0.016695 0.043967" rpy="-0.188821 0.000000 2.006362"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.40115" upper="0.40115" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.77676" upper="0.43610" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.029165" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.42285" upper="1.18377" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.24221" offset="0.16887"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.029020" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.77096" upper="0.60622" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05304" offset="0.09700"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 -0.000000 0.016227" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.58480" upper="0.38093" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.71380" offset="0.01965"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000360 -0.039567 0.043967" rpy="-0.235683 -0.000000 -3.132497"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.28302" upper="0.28302" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74641" upper="0.21852" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.043684" rpy="-1.218710 0.461539 0.507827"/>
    <axis xyz="-0.782375 0.532954 0.322256"/>
    <limit lower="-0.69899" upper="0.07469" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.013101 -0.024725 0.009084" rpy="-1.552528 1.058047 0.781519"/>
    <axis xyz="-0.369104 0.015716 0.929255"/>
    <limit lower="-0.89882" upper="-0.05287" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.015519 0.013781 -0.006397" rpy="-2.493607 1.192391 -0.042554"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73629" upper="-0.08322" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.65379" offset="-0.09865"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.038887 -0.007315 0.043967" rpy="-0.052788 -0.000000 -1.756737"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.24032" upper="0.24032" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65407" upper="0.27306" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.025386" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04052" upper="0.71611" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.017070" rpy="-0.046375 0.573590 0.355374"/>
    <axis xyz="0.787475 -0.371152 0.492067"/>
    <limit lower="-0.07989" upper="0.75723" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.006962 -0.000500 0.010765" rpy="0.269839 -0.514463 -0.440441"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07109" upper="0.90254" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="0.87377" offset="0.19089"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.010305" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.021615 0.033143 0.043967" rpy="2.931083 0.266320 1.341790"/>
    <axis xyz="-0.136646 0.252512 -0.957896"/>
    <limit lower="-0.49366" upper="0.49366" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.627728 0.167812 0.092711"/>
    <axis xyz="-0.289089 0.186302 -0.938999"/>
    <limit lower="-0.32826" upper="1.11290" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.003587 -0.071666 -0.015323" rpy="-2.223372 1.219709 2.569133"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.11190" upper="0.27113" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.89027" offset="-0.07112"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.000000 -0.000000 0.004136" rpy="-0.115330 -0.130345 -1.361513"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="-0.030660 0.025013 0.043967" rpy="-0.097150 0.000000 0.886469"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.24106" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.52740" upper="0.44762" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.000000 -0.000000 0.035276" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.90696" upper="0.22419" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="1.05757" offset="-0.29920"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.000000 0.000000 0.034809" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.33991" upper="0.74738" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.01259" offset="0.16334"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="-0.000000 0.000000 0.016951" rpy="-0.218843 0.396047 -2.773483"/>
    <axis xyz="-0.860788 0.429411 -0.273222"/>
    <limit lower="-0.40155" upper="0.53363" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.85658" offset="0.03187"/>
  </joint>
</robot>
