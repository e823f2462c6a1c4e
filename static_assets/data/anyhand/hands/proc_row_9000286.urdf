<?xml version="1.0"?>
<robot name="proc_row_9000286">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.093696" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019551" length="0.187392"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.093696" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019551" length="0.187392"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.093696"/><mass value="0.50000"/><inertia ixx="7.0231e-03" ixy="0" ixz="0" iyy="7.0231e-03" iyz="0" izz="7.0231e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.007737 0.005500 -0.033908" rpy="-3.132476 0.272817 -0.584128"/><geometry><box size="0.064133 0.034510 0.070424"/></geometry></visual>
    <collision><origin xyz="-0.007737 0.005500 -0.033908" rpy="-3.132476 0.272817 -0.584128"/><geometry><box size="0.064133 0.034510 0.070424"/></geometry></collision>
    <inertial><origin xyz="-0.007737 0.005500 -0.033908"/><mass value="0.30000"/><inertia ixx="1.4879e-04" ixy="0" ixz="0" iyy="1.4879e-04" iyz="0" izz="1.4879e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007985"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007985"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2753e-07" ixy="0" ixz="0" iyy="1.2753e-07" iyz="0" izz="1.2753e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023613" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007985" length="0.047225"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023613" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007985" length="0.047225"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023613"/><mass value="0.01000"/><inertia ixx="8.9208e-06" ixy="0" ixz="0" iyy="8.9208e-06" iyz="0" izz="8.9208e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.004862 0.004254 0.001964" rpy="-1.005215 -0.997089 -1.341755"/><geometry><sphere radius="0.007346"/></geometry></visual>
    <collision><origin xyz="0.004862 0.004254 0.001964" rpy="-1.005215 -0.997089 -1.341755"/><geometry><sphere radius="0.007346"/></geometry></collision>
    <inertial><origin xyz="0.004862 0.004254 0.001964"/><mass value="0.01000"/><inertia ixx="2.1588e-07" ixy="0" ixz="0" iyy="2.1588e-07" iyz="0" izz="2.1588e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.562146 -0.197337 1.267742"/><geometry><sphere radius="0.007259"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.562146 -0.197337 1.267742"/><geometry><sphere radius="0.007259"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0539e-07" ixy="0" ixz="0" iyy="1.0539e-07" iyz="0" izz="1.0539e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.020078 0.038295 -0.022778" rpy="-2.354029 0.849243 -1.124814"/><geometry><cylinder radius="0.007259" length="0.097744"/></geometry></visual>
    <collision><origin xyz="0.020078 0.038295 -0.022778" rpy="-2.354029 0.849243 -1.124814"/><geometry><cylinder radius="0.007259" length="0.097744"/></geometry></collision>
    <inertial><origin xyz="0.020078 0.038295 -0.022778"/><mass value="0.01000"/><inertia ixx="3.8216e-05" ixy="0" ixz="0" iyy="3.8216e-05" iyz="0" izz="3.8216e-05"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007259"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007259"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0539e-07" ixy="0" ixz="0" iyy="1.0539e-07" iyz="0" izz="1.0539e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.030956" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014519 0.014519 0.061912"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.030956" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014519 0.014519 0.061912"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.030956"/><mass value="0.01000"/><inertia ixx="3.8331e-06" ixy="0" ixz="0" iyy="3.8331e-06" iyz="0" izz="3.8331e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000067 0.008104 -0.006454" rpy="-2.270567 0.256675 -0.218791"/><geometry><cylinder radius="0.006679" length="0.020719"/></geometry></visual>
    <collision><origin xyz="0.000067 0.008104 -0.006454" rpy="-2.270567 0.256675 -0.218791"/><geometry><cylinder radius="0.006679" length="0.020719"/></geometry></collision>
    <inertial><origin xyz="0.000067 0.008104 -0.006454"/><mass value="0.01000"/><inertia ixx="1.7172e-06" ixy="0" ixz="0" iyy="1.7172e-06" iyz="0" izz="1.7172e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.005540" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012196 0.012196 0.011081"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005540" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012196 0.012196 0.011081"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005540"/><mass value="0.01000"/><inertia ixx="1.4873e-07" ixy="0" ixz="0" iyy="1.4873e-07" iyz="0" izz="1.4873e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007259"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007259"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0539e-07" ixy="0" ixz="0" iyy="1.0539e-07" iyz="0" izz="1.0539e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.019830" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007259" length="0.039659"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019830" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007259" length="0.039659"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019830"/><mass value="0.01000"/><inertia ixx="6.2914e-06" ixy="0" ixz="0" iyy="6.2914e-06" iyz="0" izz="6.2914e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.017193" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013357 0.013357 0.034387"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017193" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013357 0.013357 0.034387"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017193"/><mass value="0.01000"/><inertia ixx="1.1825e-06" ixy="0" ixz="0" iyy="1.1825e-06" iyz="0" izz="1.1825e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.009307" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009307"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009307" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009307"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009307"/><mass value="0.01000"/><inertia ixx="3.4651e-07" ixy="0" ixz="0" iyy="3.4651e-07" iyz="0" izz="3.4651e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.021127 -0.019255" rpy="-1.581338 0.586559 0.266993"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.014193 -0.011070 -0.020497" rpy="1.579913 0.272817 -0.584128"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.025560 0.008938 -0.052851" rpy="3.141593 -0.581634 3.141593"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.02158" upper="1.02158" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00172" upper="1.30343" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.047225" rpy="1.138289 -0.803853 1.392272"/>
    <axis xyz="0.123228 -0.528576 0.839895"/>
    <limit lower="0.20917" upper="1.39854" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.83468" offset="0.26060"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.009724 0.008508 0.003928" rpy="-1.005215 -0.997089 -1.341755"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.018726 -0.058556 -0.015084" rpy="-2.873914 -0.980314 0.979076"/>
    <axis xyz="0.830672 -0.147260 -0.536934"/>
    <limit lower="-0.42788" upper="0.42788" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.052975 -0.184830 2.577361"/>
    <axis xyz="0.284925 -0.595941 -0.750781"/>
    <limit lower="-0.18583" upper="1.17517" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.058556 -0.023224" rpy="1.570796 -0.000000 0.016342"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.40701" upper="0.40701" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79921" upper="0.02644" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.061912" rpy="2.243312 -0.006438 -0.335637"/>
    <axis xyz="0.944181 -0.209939 -0.253866"/>
    <limit lower="-0.00846" upper="0.86946" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000133 0.016208 -0.012907" rpy="-2.270567 0.256675 -0.218791"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.20343" upper="0.08035" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.018726 -0.058556 -0.022449" rpy="1.570796 -0.000000 0.012054"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.28659" upper="0.28659" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76832" upper="0.06056" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.039659" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.64694" upper="0.16100" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.034387" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10139" upper="0.83790" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.018615" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
