<?xml version="1.0"?>
<robot name="proc_circle_9000110">
  <link name="post">
    <visual><origin xyz="-0.106789 0.011920 -0.026674" rpy="-1.814188 -0.024133 1.465626"/><geometry><cylinder radius="0.018428" length="0.221427"/></geometry></visual>
    <collision><origin xyz="-0.106789 0.011920 -0.026674" rpy="-1.814188 -0.024133 1.465626"/><geometry><cylinder radius="0.018428" length="0.221427"/></geometry></collision>
    <inertial><origin xyz="-0.106789 0.011920 -0.026674"/><mass value="0.50000"/><inertia ixx="9.8060e-03" ixy="0" ixz="0" iyy="9.8060e-03" iyz="0" izz="9.8060e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012807" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.120453 0.120453 0.025615"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012807" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.120453 0.120453 0.025615"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012807"/><mass value="0.30000"/><inertia ixx="4.3527e-04" ixy="0" ixz="0" iyy="4.3527e-04" iyz="0" izz="4.3527e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.006197 0.002095 0.002493" rpy="0.339767 1.183489 -3.102910"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.006197 0.002095 0.002493" rpy="0.339767 1.183489 -3.102910"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.006197 0.002095 0.002493"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007549"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007549"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1398e-07" ixy="0" ixz="0" iyy="1.1398e-07" iyz="0" izz="1.1398e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.029292" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015098 0.015098 0.058585"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.029292" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015098 0.015098 0.058585"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.029292"/><mass value="0.01000"/><inertia ixx="3.4322e-06" ixy="0" ixz="0" iyy="3.4322e-06" iyz="0" izz="3.4322e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.005092 -0.007505 0.019212" rpy="0.205388 0.393112 -1.668841"/><geometry><cylinder radius="0.006945" length="0.042490"/></geometry></visual>
    <collision><origin xyz="-0.005092 -0.007505 0.019212" rpy="0.205388 0.393112 -1.668841"/><geometry><cylinder radius="0.006945" length="0.042490"/></geometry></collision>
    <inertial><origin xyz="-0.005092 -0.007505 0.019212"/><mass value="0.01000"/><inertia ixx="7.2214e-06" ixy="0" ixz="0" iyy="7.2214e-06" iyz="0" izz="7.2214e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007549"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007549"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1398e-07" ixy="0" ixz="0" iyy="1.1398e-07" iyz="0" izz="1.1398e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.023584" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015098 0.015098 0.047167"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.023584" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015098 0.015098 0.047167"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.023584"/><mass value="0.01000"/><inertia ixx="2.2247e-06" ixy="0" ixz="0" iyy="2.2247e-06" iyz="0" izz="2.2247e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012785" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006945" length="0.025569"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012785" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006945" length="0.025569"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012785"/><mass value="0.01000"/><inertia ixx="2.6152e-06" ixy="0" ixz="0" iyy="2.6152e-06" iyz="0" izz="2.6152e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.009332" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012683 0.012683 0.018665"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.009332" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012683 0.012683 0.018665"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.009332"/><mass value="0.01000"/><inertia ixx="3.4836e-07" ixy="0" ixz="0" iyy="3.4836e-07" iyz="0" izz="3.4836e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.007045" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007045"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.007045" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007045"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.007045"/><mass value="0.01000"/><inertia ixx="1.9855e-07" ixy="0" ixz="0" iyy="1.9855e-07" iyz="0" izz="1.9855e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007549"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007549"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1398e-07" ixy="0" ixz="0" iyy="1.1398e-07" iyz="0" izz="1.1398e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.038445" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015098 0.015098 0.076890"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038445" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015098 0.015098 0.076890"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038445"/><mass value="0.01000"/><inertia ixx="5.9120e-06" ixy="0" ixz="0" iyy="5.9120e-06" iyz="0" izz="5.9120e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007549"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007549"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1398e-07" ixy="0" ixz="0" iyy="1.1398e-07" iyz="0" izz="1.1398e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016269" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015098 0.015098 0.032538"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016269" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015098 0.015098 0.032538"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016269"/><mass value="0.01000"/><inertia ixx="1.0588e-06" ixy="0" ixz="0" iyy="1.0588e-06" iyz="0" izz="1.0588e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.007083" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.013891 0.013891 0.014166"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007083" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.013891 0.013891 0.014166"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007083"/><mass value="0.01000"/><inertia ixx="2.0069e-07" ixy="0" ixz="0" iyy="2.0069e-07" iyz="0" izz="2.0069e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.006710" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.012683 0.012683 0.013420"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006710" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.012683 0.012683 0.013420"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006710"/><mass value="0.01000"/><inertia ixx="1.8011e-07" ixy="0" ixz="0" iyy="1.8011e-07" iyz="0" izz="1.8011e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.002207 0.001927 -0.000844" rpy="-2.951644 1.285061 -2.226126"/><geometry><box size="0.011475 0.011475 0.006098"/></geometry></visual>
    <collision><origin xyz="0.002207 0.001927 -0.000844" rpy="-2.951644 1.285061 -2.226126"/><geometry><box size="0.011475 0.011475 0.006098"/></geometry></collision>
    <inertial><origin xyz="0.002207 0.001927 -0.000844"/><mass value="0.01000"/><inertia ixx="1.3167e-07" ixy="0" ixz="0" iyy="1.3167e-07" iyz="0" izz="1.3167e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.001929 -0.000215 0.000482" rpy="-0.099824 -1.326234 3.133295"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.442721 -1.086992 0.946510"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.015186 -0.054301 -0.015365" rpy="3.045948 -1.201163 -0.507372"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.26265" upper="0.26265" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32920" upper="1.05646" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.058585" rpy="-0.372403 0.242033 1.664067"/>
    <axis xyz="-0.090421 -0.919285 -0.383065"/>
    <limit lower="-0.25761" upper="1.30124" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05282" offset="0.13898"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.010184 -0.015009 0.038424" rpy="0.205388 0.393112 -1.668841"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.015758 -0.004103 -0.056126" rpy="-2.037988 0.023223 -1.905642"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.40555" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.26952" upper="0.64428" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.047167" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.89700" upper="0.16191" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.025569" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06734" upper="0.66734" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 -0.000000 0.018665" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.10069" upper="0.76598" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.94214" offset="0.08724"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.044846 0.033972 -0.015812" rpy="-3.136080 1.199296 3.024925"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.31023" upper="0.31023" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06660" upper="0.26063" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.076890" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.041393 -0.029445 0.028895" rpy="1.708054 -0.297421 1.127728"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.34145" upper="0.34145" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.70942" upper="0.27436" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.032538" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76065" upper="0.05017" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.014166" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68626" upper="-0.08626" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.000000 0.000000 0.013420" rpy="1.983622 -0.809426 -1.822421"/>
    <axis xyz="0.171773 0.223474 0.959455"/>
    <limit lower="-0.82959" upper="-0.08153" effort="2" velocity="4"/>
  </joint>
</robot>
