<?xml version="1.0"?>
<robot name="proc_row_9000088">
  <link name="post">
    <visual><origin xyz="-0.000338 0.054485 0.014811" rpy="-1.132255 0.904886 0.359533"/><geometry><cylinder radius="0.021321" length="0.112926"/></geometry></visual>
    <collision><origin xyz="-0.000338 0.054485 0.014811" rpy="-1.132255 0.904886 0.359533"/><geometry><cylinder radius="0.021321" length="0.112926"/></geometry></collision>
    <inertial><origin xyz="-0.000338 0.054485 0.014811"/><mass value="0.50000"/><inertia ixx="2.5504e-03" ixy="0" ixz="0" iyy="2.5504e-03" iyz="0" izz="2.5504e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.025013 0.013754 -0.026806" rpy="-2.451818 -0.479055 -0.558528"/><geometry><cylinder radius="0.032404" length="0.078316"/></geometry></visual>
    <collision><origin xyz="0.025013 0.013754 -0.026806" rpy="-2.451818 -0.479055 -0.558528"/><geometry><cylinder radius="0.032404" length="0.078316"/></geometry></collision>
    <inertial><origin xyz="0.025013 0.013754 -0.026806"/><mass value="0.30000"/><inertia ixx="7.3600e-04" ixy="0" ixz="0" iyy="7.3600e-04" iyz="0" izz="7.3600e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.175899 -1.104787 2.132522"/><geometry><sphere radius="0.009285"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.175899 -1.104787 2.132522"/><geometry><sphere radius="0.009285"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7244e-07" ixy="0" ixz="0" iyy="1.7244e-07" iyz="0" izz="1.7244e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.018917" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009285" length="0.037834"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018917" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009285" length="0.037834"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018917"/><mass value="0.01000"/><inertia ixx="5.7256e-06" ixy="0" ixz="0" iyy="5.7256e-06" iyz="0" izz="5.7256e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.005206 -0.001530 0.006171" rpy="-0.536877 -0.507587 -2.541405"/><geometry><box size="0.017085 0.017085 0.016436"/></geometry></visual>
    <collision><origin xyz="0.005206 -0.001530 0.006171" rpy="-0.536877 -0.507587 -2.541405"/><geometry><box size="0.017085 0.017085 0.016436"/></geometry></collision>
    <inertial><origin xyz="0.005206 -0.001530 0.006171"/><mass value="0.01000"/><inertia ixx="2.9191e-07" ixy="0" ixz="0" iyy="2.9191e-07" iyz="0" izz="2.9191e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.002710 0.004773 -0.001404" rpy="1.829106 -0.245606 2.561032"/><geometry><cylinder radius="0.007800" length="0.011331"/></geometry></visual>
    <collision><origin xyz="0.002710 0.004773 -0.001404" rpy="1.829106 -0.245606 2.561032"/><geometry><cylinder radius="0.007800" length="0.011331"/></geometry></collision>
    <inertial><origin xyz="0.002710 0.004773 -0.001404"/><mass value="0.01000"/><inertia ixx="5.1361e-07" ixy="0" ixz="0" iyy="5.1361e-07" iyz="0" izz="5.1361e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.009304 -0.011310 -0.008690" rpy="-2.115350 -0.173153 2.557134"/><geometry><cylinder radius="0.008441" length="0.034058"/></geometry></visual>
    <collision><origin xyz="-0.009304 -0.011310 -0.008690" rpy="-2.115350 -0.173153 2.557134"/><geometry><cylinder radius="0.008441" length="0.034058"/></geometry></collision>
    <inertial><origin xyz="-0.009304 -0.011310 -0.008690"/><mass value="0.01000"/><inertia ixx="4.6399e-06" ixy="0" ixz="0" iyy="4.6399e-06" iyz="0" izz="4.6399e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.014521 0.001881 0.002617" rpy="1.223751 1.027159 -1.999821"/><geometry><box size="0.015532 0.015532 0.029748"/></geometry></visual>
    <collision><origin xyz="-0.014521 0.001881 0.002617" rpy="1.223751 1.027159 -1.999821"/><geometry><box size="0.015532 0.015532 0.029748"/></geometry></collision>
    <inertial><origin xyz="-0.014521 0.001881 0.002617"/><mass value="0.01000"/><inertia ixx="8.8497e-07" ixy="0" ixz="0" iyy="8.8497e-07" iyz="0" izz="8.8497e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.013690" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007091" length="0.027381"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013690" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007091" length="0.027381"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013690"/><mass value="0.01000"/><inertia ixx="2.9988e-06" ixy="0" ixz="0" iyy="2.9988e-06" iyz="0" izz="2.9988e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.006477 0.002716 0.004673" rpy="-0.578893 0.847706 2.027598"/><geometry><sphere radius="0.008436"/></geometry></visual>
    <collision><origin xyz="-0.006477 0.002716 0.004673" rpy="-0.578893 0.847706 2.027598"/><geometry><sphere radius="0.008436"/></geometry></collision>
    <inertial><origin xyz="-0.006477 0.002716 0.004673"/><mass value="0.01000"/><inertia ixx="2.8467e-07" ixy="0" ixz="0" iyy="2.8467e-07" iyz="0" izz="2.8467e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.012975 0.002363 -0.019042" rpy="2.903471 0.562425 -0.607299"/><geometry><box size="0.016883 0.016883 0.046326"/></geometry></visual>
    <collision><origin xyz="-0.012975 0.002363 -0.019042" rpy="2.903471 0.562425 -0.607299"/><geometry><box size="0.016883 0.016883 0.046326"/></geometry></collision>
    <inertial><origin xyz="-0.012975 0.002363 -0.019042"/><mass value="0.01000"/><inertia ixx="2.1461e-06" ixy="0" ixz="0" iyy="2.1461e-06" iyz="0" izz="2.1461e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.002080 -0.010554 0.019571" rpy="-0.433426 0.262924 -2.824413"/><geometry><cylinder radius="0.007766" length="0.044665"/></geometry></visual>
    <collision><origin xyz="-0.002080 -0.010554 0.019571" rpy="-0.433426 0.262924 -2.824413"/><geometry><cylinder radius="0.007766" length="0.044665"/></geometry></collision>
    <inertial><origin xyz="-0.002080 -0.010554 0.019571"/><mass value="0.01000"/><inertia ixx="7.9797e-06" ixy="0" ixz="0" iyy="7.9797e-06" iyz="0" izz="7.9797e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.014403 0.012423 -0.000196" rpy="-1.601865 1.233135 0.829745"/><geometry><box size="0.016883 0.016883 0.038044"/></geometry></visual>
    <collision><origin xyz="-0.014403 0.012423 -0.000196" rpy="-1.601865 1.233135 0.829745"/><geometry><box size="0.016883 0.016883 0.038044"/></geometry></collision>
    <inertial><origin xyz="-0.014403 0.012423 -0.000196"/><mass value="0.01000"/><inertia ixx="1.4473e-06" ixy="0" ixz="0" iyy="1.4473e-06" iyz="0" izz="1.4473e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016902" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015532 0.015532 0.033804"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016902" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015532 0.015532 0.033804"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016902"/><mass value="0.01000"/><inertia ixx="1.1427e-06" ixy="0" ixz="0" iyy="1.1427e-06" iyz="0" izz="1.1427e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.018961 -0.029745 -0.022166" rpy="2.764478 0.280149 -0.088293"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.009822 -0.017982 -0.034383" rpy="2.260571 -0.479055 -0.558528"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.025650 0.004165 -0.084606" rpy="1.470213 0.409697 -1.531929"/>
    <axis xyz="-0.916549 -0.392117 -0.078629"/>
    <limit lower="-0.64174" upper="0.64174" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.175899 -1.104787 2.132522"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14605" upper="0.78776" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.037834" rpy="-0.242995 -0.686139 2.771037"/>
    <axis xyz="-0.721184 -0.493588 0.486070"/>
    <limit lower="-0.06564" upper="0.80709" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.010413 -0.003060 0.012343" rpy="2.089395 0.186561 0.025712"/>
    <axis xyz="0.811062 -0.532033 -0.243144"/>
    <limit lower="-0.89200" upper="-0.09066" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.80361" offset="-0.19341"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.005421 0.009547 -0.002808" rpy="-1.998790 0.892058 1.283543"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.013974 -0.065262 -0.032753" rpy="2.594378 -0.163648 2.600639"/>
    <axis xyz="-0.821539 0.543497 0.172289"/>
    <limit lower="0.04497" upper="0.64712" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.018609 -0.022619 -0.017380" rpy="2.402053 -0.503592 0.633284"/>
    <axis xyz="0.215169 0.470375 0.855833"/>
    <limit lower="-0.69048" upper="-0.02220" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.029042 0.003763 0.005234" rpy="1.223751 1.027159 -1.999821"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19972" upper="0.63176" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.027381" rpy="0.526507 0.875441 -2.043808"/>
    <axis xyz="0.291864 -0.593859 0.749765"/>
    <limit lower="-0.69273" upper="0.11741" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.012955 0.005432 0.009345" rpy="-0.578893 0.847706 2.027598"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.065262 -0.032985" rpy="-1.345284 0.468177 0.753536"/>
    <axis xyz="0.694700 -0.482751 -0.533239"/>
    <limit lower="-0.04324" upper="1.12915" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.025949 0.004726 -0.038085" rpy="2.616637 -0.698354 3.014594"/>
    <axis xyz="-0.917467 -0.301170 -0.259906"/>
    <limit lower="-0.07395" upper="1.11892" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.004159 -0.021109 0.039142" rpy="-0.433426 0.262924 -2.824413"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.013974 -0.065262 -0.036471" rpy="-2.003573 0.660763 1.349372"/>
    <axis xyz="0.223636 0.244406 -0.943532"/>
    <limit lower="-0.11115" upper="1.43297" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.028806 0.024847 -0.000392" rpy="-1.601865 1.233135 0.829745"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16396" upper="1.40071" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.033804" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
