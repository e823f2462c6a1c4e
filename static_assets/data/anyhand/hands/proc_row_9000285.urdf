<?xml version="1.0"?>
<robot name="proc_row_9000285">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.031530" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.098746 0.021347 0.063060"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031530" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.098746 0.021347 0.063060"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031530"/><mass value="0.30000"/><inertia ixx="2.9252e-04" ixy="0" ixz="0" iyy="2.9252e-04" iyz="0" izz="2.9252e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.000935 -0.002070 -0.006621" rpy="2.879367 0.203361 0.220923"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.000935 -0.002070 -0.006621" rpy="2.879367 0.203361 0.220923"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.000935 -0.002070 -0.006621"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000928 0.015815 -0.008856" rpy="-2.103216 0.279144 -0.219517"/><geometry><cylinder radius="0.008180" length="0.036298"/></geometry></visual>
    <collision><origin xyz="0.000928 0.015815 -0.008856" rpy="-2.103216 0.279144 -0.219517"/><geometry><cylinder radius="0.008180" length="0.036298"/></geometry></collision>
    <inertial><origin xyz="0.000928 0.015815 -0.008856"/><mass value="0.01000"/><inertia ixx="5.2703e-06" ixy="0" ixz="0" iyy="5.2703e-06" iyz="0" izz="5.2703e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.008044 -0.008800 -0.008538" rpy="2.316124 -0.538547 -1.182680"/><geometry><cylinder radius="0.007526" length="0.029329"/></geometry></visual>
    <collision><origin xyz="-0.008044 -0.008800 -0.008538" rpy="2.316124 -0.538547 -1.182680"/><geometry><cylinder radius="0.007526" length="0.029329"/></geometry></collision>
    <inertial><origin xyz="-0.008044 -0.008800 -0.008538"/><mass value="0.01000"/><inertia ixx="3.4407e-06" ixy="0" ixz="0" iyy="3.4407e-06" iyz="0" izz="3.4407e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.005409 0.000722 0.005262" rpy="-0.582096 -0.589849 -2.139750"/><geometry><sphere radius="0.007581"/></geometry></visual>
    <collision><origin xyz="0.005409 0.000722 0.005262" rpy="-0.582096 -0.589849 -2.139750"/><geometry><sphere radius="0.007581"/></geometry></collision>
    <inertial><origin xyz="0.005409 0.000722 0.005262"/><mass value="0.01000"/><inertia ixx="2.2988e-07" ixy="0" ixz="0" iyy="2.2988e-07" iyz="0" izz="2.2988e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007437"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007437"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1061e-07" ixy="0" ixz="0" iyy="1.1061e-07" iyz="0" izz="1.1061e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.021083" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014873 0.014873 0.042166"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021083" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014873 0.014873 0.042166"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021083"/><mass value="0.01000"/><inertia ixx="1.7780e-06" ixy="0" ixz="0" iyy="1.7780e-06" iyz="0" izz="1.7780e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011071" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006842" length="0.022143"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011071" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006842" length="0.022143"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011071"/><mass value="0.01000"/><inertia ixx="1.9612e-06" ixy="0" ixz="0" iyy="1.9612e-06" iyz="0" izz="1.9612e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007437"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007437"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1061e-07" ixy="0" ixz="0" iyy="1.1061e-07" iyz="0" izz="1.1061e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.013788" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007437" length="0.027575"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013788" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007437" length="0.027575"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013788"/><mass value="0.01000"/><inertia ixx="3.0416e-06" ixy="0" ixz="0" iyy="3.0416e-06" iyz="0" izz="3.0416e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.008973 0.001806 0.001023" rpy="1.343703 1.055006 1.571038"/><geometry><cylinder radius="0.006842" length="0.018420"/></geometry></visual>
    <collision><origin xyz="0.008973 0.001806 0.001023" rpy="1.343703 1.055006 1.571038"/><geometry><cylinder radius="0.006842" length="0.018420"/></geometry></collision>
    <inertial><origin xyz="0.008973 0.001806 0.001023"/><mass value="0.01000"/><inertia ixx="1.3573e-06" ixy="0" ixz="0" iyy="1.3573e-06" iyz="0" izz="1.3573e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.002947 -0.000177 0.005122" rpy="0.164252 0.498683 -2.747867"/><geometry><cylinder radius="0.006247" length="0.011825"/></geometry></visual>
    <collision><origin xyz="-0.002947 -0.000177 0.005122" rpy="0.164252 0.498683 -2.747867"/><geometry><cylinder radius="0.006247" length="0.011825"/></geometry></collision>
    <inertial><origin xyz="-0.002947 -0.000177 0.005122"/><mass value="0.01000"/><inertia ixx="5.5928e-07" ixy="0" ixz="0" iyy="5.5928e-07" iyz="0" izz="5.5928e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.001669" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011304 0.011304 0.003337"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.001669" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011304 0.011304 0.003337"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.001669"/><mass value="0.01000"/><inertia ixx="1.2777e-07" ixy="0" ixz="0" iyy="1.2777e-07" iyz="0" izz="1.2777e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.010673 0.018918" rpy="1.837064 0.265842 -0.138819"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.039466 -0.000690 0.043217" rpy="2.025217 0.932448 -3.108915"/>
    <axis xyz="-0.938223 0.209329 0.275533"/>
    <limit lower="-0.89756" upper="0.19926" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.001855 0.031629 -0.017713" rpy="2.287975 -0.954882 -0.361173"/>
    <axis xyz="0.324878 -0.794606 0.512890"/>
    <limit lower="-0.00983" upper="1.11325" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.016089 -0.017600 -0.017075" rpy="-2.012474 0.309963 -3.117756"/>
    <axis xyz="-0.447715 -0.700109 0.556236"/>
    <limit lower="0.24165" upper="1.57441" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="1.09766" offset="0.30245"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.044763 0.046842 0.007034" rpy="-1.816572 0.223085 0.298618"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.26193" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05159" upper="1.45280" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.042166" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.79974" upper="-0.34746" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.96509" offset="-0.34767"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.022143" rpy="2.437097 -0.629301 0.465204"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.020357 0.061204 -0.007696" rpy="-1.814570 0.225278 0.307622"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.47565" upper="0.47565" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69461" upper="0.09666" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.027575" rpy="1.055522 -1.343493 -1.571326"/>
    <axis xyz="-0.000119 0.493223 -0.869903"/>
    <limit lower="-0.14951" upper="0.88208" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.17734" offset="0.01429"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.017947 0.003612 0.002046" rpy="-0.272581 -0.922849 -2.735878"/>
    <axis xyz="0.811018 0.336910 0.478269"/>
    <limit lower="-0.56944" upper="0.13822" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.76796" offset="0.01399"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.005894 -0.000355 0.010245" rpy="0.164252 0.498683 -2.747867"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06169" upper="-0.08709" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.10532" offset="-0.24393"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.003337" rpy="1.485967 1.379752 -1.208808"/>
  </joint>
</robot>
