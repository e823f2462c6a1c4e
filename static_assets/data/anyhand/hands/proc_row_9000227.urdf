<?xml version="1.0"?>
<robot name="proc_row_9000227">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.006544 0.001130 0.049482" rpy="-0.113143 0.070823 -0.842808"/><geometry><box size="0.067937 0.017061 0.099851"/></geometry></visual>
    <collision><origin xyz="0.006544 0.001130 0.049482" rpy="-0.113143 0.070823 -0.842808"/><geometry><box size="0.067937 0.017061 0.099851"/></geometry></collision>
    <inertial><origin xyz="0.006544 0.001130 0.049482"/><mass value="0.30000"/><inertia ixx="2.9911e-04" ixy="0" ixz="0" iyy="2.9911e-04" iyz="0" izz="2.9911e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009020"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009020"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6271e-07" ixy="0" ixz="0" iyy="1.6271e-07" iyz="0" izz="1.6271e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017527" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009020" length="0.035054"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017527" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009020" length="0.035054"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017527"/><mass value="0.01000"/><inertia ixx="4.9150e-06" ixy="0" ixz="0" iyy="4.9150e-06" iyz="0" izz="4.9150e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.003468 -0.002780 0.008424" rpy="0.389991 -0.296937 1.513769"/><geometry><cylinder radius="0.008298" length="0.019049"/></geometry></visual>
    <collision><origin xyz="0.003468 -0.002780 0.008424" rpy="0.389991 -0.296937 1.513769"/><geometry><cylinder radius="0.008298" length="0.019049"/></geometry></collision>
    <inertial><origin xyz="0.003468 -0.002780 0.008424"/><mass value="0.01000"/><inertia ixx="1.4515e-06" ixy="0" ixz="0" iyy="1.4515e-06" iyz="0" izz="1.4515e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.007290" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007577" length="0.014580"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007290" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007577" length="0.014580"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007290"/><mass value="0.01000"/><inertia ixx="8.5029e-07" ixy="0" ixz="0" iyy="8.5029e-07" iyz="0" izz="8.5029e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.688122 -0.382194 3.053957"/><geometry><sphere radius="0.008200"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.688122 -0.382194 3.053957"/><geometry><sphere radius="0.008200"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3447e-07" ixy="0" ixz="0" iyy="1.3447e-07" iyz="0" izz="1.3447e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.015805" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008200" length="0.031610"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015805" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008200" length="0.031610"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015805"/><mass value="0.01000"/><inertia ixx="3.9969e-06" ixy="0" ixz="0" iyy="3.9969e-06" iyz="0" izz="3.9969e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011025" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015087 0.015087 0.022049"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011025" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015087 0.015087 0.022049"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011025"/><mass value="0.01000"/><inertia ixx="4.8617e-07" ixy="0" ixz="0" iyy="4.8617e-07" iyz="0" izz="4.8617e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000097 0.008699 0.000481" rpy="-1.508902 0.468122 0.016848"/><geometry><cylinder radius="0.006888" length="0.017425"/></geometry></visual>
    <collision><origin xyz="0.000097 0.008699 0.000481" rpy="-1.508902 0.468122 0.016848"/><geometry><cylinder radius="0.006888" length="0.017425"/></geometry></collision>
    <inertial><origin xyz="0.000097 0.008699 0.000481"/><mass value="0.01000"/><inertia ixx="1.2146e-06" ixy="0" ixz="0" iyy="1.2146e-06" iyz="0" izz="1.2146e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.002570 0.005018 0.002350" rpy="-1.153955 0.316867 0.610407"/><geometry><cylinder radius="0.006232" length="0.012215"/></geometry></visual>
    <collision><origin xyz="-0.002570 0.005018 0.002350" rpy="-1.153955 0.316867 0.610407"/><geometry><cylinder radius="0.006232" length="0.012215"/></geometry></collision>
    <inertial><origin xyz="-0.002570 0.005018 0.002350"/><mass value="0.01000"/><inertia ixx="5.9685e-07" ixy="0" ixz="0" iyy="5.9685e-07" iyz="0" izz="5.9685e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.620897 0.020330 -1.348388"/><geometry><sphere radius="0.008200"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.620897 0.020330 -1.348388"/><geometry><sphere radius="0.008200"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3447e-07" ixy="0" ixz="0" iyy="1.3447e-07" iyz="0" izz="1.3447e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.032355" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008200" length="0.064711"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032355" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008200" length="0.064711"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032355"/><mass value="0.01000"/><inertia ixx="1.6750e-05" ixy="0" ixz="0" iyy="1.6750e-05" iyz="0" izz="1.6750e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003485" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006970"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003485" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006970"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003485"/><mass value="0.00400"/><inertia ixx="7.7724e-08" ixy="0" ixz="0" iyy="7.7724e-08" iyz="0" izz="7.7724e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008200"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008200"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3447e-07" ixy="0" ixz="0" iyy="1.3447e-07" iyz="0" izz="1.3447e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.042461" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016399 0.016399 0.084921"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042461" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016399 0.016399 0.084921"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042461"/><mass value="0.01000"/><inertia ixx="7.2116e-06" ixy="0" ixz="0" iyy="7.2116e-06" iyz="0" izz="7.2116e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008200"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008200"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3447e-07" ixy="0" ixz="0" iyy="1.3447e-07" iyz="0" izz="1.3447e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.015454" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008200" length="0.030907"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015454" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008200" length="0.030907"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015454"/><mass value="0.01000"/><inertia ixx="3.8210e-06" ixy="0" ixz="0" iyy="3.8210e-06" iyz="0" izz="3.8210e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.012418" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015087 0.015087 0.024836"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012418" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015087 0.015087 0.024836"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012418"/><mass value="0.01000"/><inertia ixx="6.1684e-07" ixy="0" ixz="0" iyy="6.1684e-07" iyz="0" izz="6.1684e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.011905" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013776 0.013776 0.023809"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011905" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013776 0.013776 0.023809"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011905"/><mass value="0.01000"/><inertia ixx="5.6688e-07" ixy="0" ixz="0" iyy="5.6688e-07" iyz="0" izz="5.6688e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.001415 -0.008685 0.007914" rpy="0.611140 0.615537 -0.527749"/><geometry><sphere radius="0.011835"/></geometry></visual>
    <collision><origin xyz="0.001415 -0.008685 0.007914" rpy="0.611140 0.615537 -0.527749"/><geometry><sphere radius="0.011835"/></geometry></collision>
    <inertial><origin xyz="0.001415 -0.008685 0.007914"/><mass value="0.01000"/><inertia ixx="5.6025e-07" ixy="0" ixz="0" iyy="5.6025e-07" iyz="0" izz="5.6025e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003485" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006970"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003485" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006970"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003485"/><mass value="0.00400"/><inertia ixx="7.7724e-08" ixy="0" ixz="0" iyy="7.7724e-08" iyz="0" izz="7.7724e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.025017 0.041293 -0.123732" rpy="-0.488209 -0.351272 -0.195393"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.010208 0.006369 0.028728" rpy="-1.683939 0.070823 -0.842808"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.029732 -0.004633 -0.034384" rpy="3.141593 -0.888800 3.141593"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.20317" upper="1.20317" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04868" upper="0.92863" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.035054" rpy="-0.318735 -0.372707 -1.512243"/>
    <axis xyz="0.054502 0.954683 0.292592"/>
    <limit lower="0.07362" upper="0.86446" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.006936 -0.005559 0.016848" rpy="0.389991 -0.296937 1.513769"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67649" upper="0.09644" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.014580" rpy="1.391480 0.057527 -0.658518"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.019592 -0.080095 -0.009660" rpy="0.091111 -0.388950 3.117757"/>
    <axis xyz="0.379217 0.084189 0.921470"/>
    <limit lower="0.00000" upper="0.21265" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.688122 -0.382194 3.053957"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02235" upper="0.82659" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.031610" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14192" upper="0.77934" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.022049" rpy="1.515565 -0.011091 -0.468281"/>
    <axis xyz="0.892290 0.015035 -0.451212"/>
    <limit lower="-0.19388" upper="0.54358" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000193 0.017398 0.000962" rpy="-0.358350 -0.040118 -0.448906"/>
    <axis xyz="0.778621 0.544665 -0.311591"/>
    <limit lower="0.03856" upper="0.74310" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.81975" offset="0.24750"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.005140 0.010036 0.004699" rpy="2.735776 -0.780474 -1.561238"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.006531 -0.080095 -0.008079" rpy="2.824393 -0.911975 -1.309112"/>
    <axis xyz="-0.790714 -0.190945 0.581645"/>
    <limit lower="-0.48874" upper="0.48874" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.620897 0.020330 -1.348388"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.41131" upper="0.18360" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.064711" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.006531 -0.080095 -0.009964" rpy="1.570796 -0.000000 -0.018571"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.38520" upper="0.38520" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00086" upper="1.43368" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.084921" rpy="-1.171969 -0.721658 1.242775"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.019592 -0.080095 -0.007994" rpy="1.570796 -0.000000 0.079988"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.47609" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79313" upper="0.15885" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.030907" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76047" upper="0.02633" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.024836" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92928" upper="-0.01258" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.023809" rpy="-0.831846 -0.119871 0.780622"/>
    <axis xyz="0.705378 -0.411163 -0.577397"/>
    <limit lower="-0.02484" upper="0.59251" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_pad"/>
    <origin xyz="0.002831 -0.017370 0.015827" rpy="0.611140 0.615537 -0.527749"/>
  </joint>
</robot>
