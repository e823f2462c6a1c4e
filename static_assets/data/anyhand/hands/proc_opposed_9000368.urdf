<?xml version="1.0"?>
<robot name="proc_opposed_9000368">
  <link name="post">
    <visual><origin xyz="-0.015070 -0.018259 -0.017121" rpy="2.896858 0.922298 0.577114"/><geometry><cylinder radius="0.015749" length="0.058433"/></geometry></visual>
    <collision><origin xyz="-0.015070 -0.018259 -0.017121" rpy="2.896858 0.922298 0.577114"/><geometry><cylinder radius="0.015749" length="0.058433"/></geometry></collision>
    <inertial><origin xyz="-0.015070 -0.018259 -0.017121"/><mass value="0.50000"/><inertia ixx="6.8288e-04" ixy="0" ixz="0" iyy="6.8288e-04" iyz="0" izz="6.8288e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.022074" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.055475 0.073569 0.044149"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022074" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.055475 0.073569 0.044149"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022074"/><mass value="0.30000"/><inertia ixx="1.6237e-04" ixy="0" ixz="0" iyy="1.6237e-04" iyz="0" izz="1.6237e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003717 -0.000062 -0.001476" rpy="2.422086 1.058178 2.336878"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003717 -0.000062 -0.001476" rpy="2.422086 1.058178 2.336878"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003717 -0.000062 -0.001476"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.026557 -0.517822 0.095254"/><geometry><sphere radius="0.010624"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.026557 -0.517822 0.095254"/><geometry><sphere radius="0.010624"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2573e-07" ixy="0" ixz="0" iyy="2.2573e-07" iyz="0" izz="2.2573e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.011809" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010624" length="0.023618"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011809" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010624" length="0.023618"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011809"/><mass value="0.01000"/><inertia ixx="2.2313e-06" ixy="0" ixz="0" iyy="2.2313e-06" iyz="0" izz="2.2313e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.006686" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019548 0.019548 0.013372"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006686" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019548 0.019548 0.013372"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006686"/><mass value="0.01000"/><inertia ixx="3.8211e-07" ixy="0" ixz="0" iyy="3.8211e-07" iyz="0" izz="3.8211e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005986" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017848 0.017848 0.011971"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005986" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017848 0.017848 0.011971"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005986"/><mass value="0.01000"/><inertia ixx="3.1855e-07" ixy="0" ixz="0" iyy="3.1855e-07" iyz="0" izz="3.1855e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000100 0.005020 0.002506" rpy="-1.106498 -0.073039 -0.016613"/><geometry><box size="0.016148 0.016148 0.011224"/></geometry></visual>
    <collision><origin xyz="-0.000100 0.005020 0.002506" rpy="-1.106498 -0.073039 -0.016613"/><geometry><box size="0.016148 0.016148 0.011224"/></geometry></collision>
    <inertial><origin xyz="-0.000100 0.005020 0.002506"/><mass value="0.01000"/><inertia ixx="2.6076e-07" ixy="0" ixz="0" iyy="2.6076e-07" iyz="0" izz="2.6076e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 -0.000000 0.004515" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009030"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004515" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009030"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004515"/><mass value="0.00400"/><inertia ixx="1.3047e-07" ixy="0" ixz="0" iyy="1.3047e-07" iyz="0" izz="1.3047e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010624"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010624"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2573e-07" ixy="0" ixz="0" iyy="2.2573e-07" iyz="0" izz="2.2573e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.004405 0.001488 0.018104" rpy="-0.108288 0.227308 -0.123679"/><geometry><cylinder radius="0.010624" length="0.037383"/></geometry></visual>
    <collision><origin xyz="0.004405 0.001488 0.018104" rpy="-0.108288 0.227308 -0.123679"/><geometry><cylinder radius="0.010624" length="0.037383"/></geometry></collision>
    <inertial><origin xyz="0.004405 0.001488 0.018104"/><mass value="0.01000"/><inertia ixx="5.5899e-06" ixy="0" ixz="0" iyy="5.5899e-06" iyz="0" izz="5.5899e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.010161 0.006042 -0.004294" rpy="1.921406 -0.109616 2.067226"/><geometry><box size="0.019548 0.019548 0.025154"/></geometry></visual>
    <collision><origin xyz="0.010161 0.006042 -0.004294" rpy="1.921406 -0.109616 2.067226"/><geometry><box size="0.019548 0.019548 0.025154"/></geometry></collision>
    <inertial><origin xyz="0.010161 0.006042 -0.004294"/><mass value="0.01000"/><inertia ixx="6.3275e-07" ixy="0" ixz="0" iyy="6.3275e-07" iyz="0" izz="6.3275e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.008225 -0.000919 -0.001729" rpy="3.097102 1.364638 0.065764"/><geometry><cylinder radius="0.008924" length="0.016909"/></geometry></visual>
    <collision><origin xyz="-0.008225 -0.000919 -0.001729" rpy="3.097102 1.364638 0.065764"/><geometry><cylinder radius="0.008924" length="0.016909"/></geometry></collision>
    <inertial><origin xyz="-0.008225 -0.000919 -0.001729"/><mass value="0.01000"/><inertia ixx="1.1437e-06" ixy="0" ixz="0" iyy="1.1437e-06" iyz="0" izz="1.1437e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.005376" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008074" length="0.010752"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005376" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008074" length="0.010752"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005376"/><mass value="0.01000"/><inertia ixx="4.6242e-07" ixy="0" ixz="0" iyy="4.6242e-07" iyz="0" izz="4.6242e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.002652 -0.001801 -0.003179" rpy="-3.100293 0.788750 0.654713"/><geometry><sphere radius="0.009030"/></geometry></visual>
    <collision><origin xyz="-0.002652 -0.001801 -0.003179" rpy="-3.100293 0.788750 0.654713"/><geometry><sphere radius="0.009030"/></geometry></collision>
    <inertial><origin xyz="-0.002652 -0.001801 -0.003179"/><mass value="0.00400"/><inertia ixx="1.3047e-07" ixy="0" ixz="0" iyy="1.3047e-07" iyz="0" izz="1.3047e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010624"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010624"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2573e-07" ixy="0" ixz="0" iyy="2.2573e-07" iyz="0" izz="2.2573e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.020766" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010624" length="0.041531"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020766" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010624" length="0.041531"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020766"/><mass value="0.01000"/><inertia ixx="6.8994e-06" ixy="0" ixz="0" iyy="6.8994e-06" iyz="0" izz="6.8994e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.013911" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009774" length="0.027822"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013911" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009774" length="0.027822"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013911"/><mass value="0.01000"/><inertia ixx="3.0964e-06" ixy="0" ixz="0" iyy="3.0964e-06" iyz="0" izz="3.0964e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.003369 0.009117 0.008346" rpy="-0.393882 0.787688 1.394371"/><geometry><cylinder radius="0.008924" length="0.025622"/></geometry></visual>
    <collision><origin xyz="-0.003369 0.009117 0.008346" rpy="-0.393882 0.787688 1.394371"/><geometry><cylinder radius="0.008924" length="0.025622"/></geometry></collision>
    <inertial><origin xyz="-0.003369 0.009117 0.008346"/><mass value="0.01000"/><inertia ixx="2.6260e-06" ixy="0" ixz="0" iyy="2.6260e-06" iyz="0" izz="2.6260e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="2.896858 0.922298 0.577114"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.041823 1.192634 1.970960"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.013114 0.022161 0.056772" rpy="-0.206605 0.495519 -0.183452"/>
    <axis xyz="0.490046 0.073496 -0.868593"/>
    <limit lower="0.00000" upper="0.31320" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.026557 -0.517822 0.095254"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68943" upper="0.39123" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.023618" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10259" upper="0.72835" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.013372" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01878" upper="0.61878" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 -0.000000 0.011971" rpy="1.107753 0.017820 0.072754"/>
    <axis xyz="-0.997196 0.016568 -0.072974"/>
    <limit lower="-0.71309" upper="0.04870" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.000200 0.010041 0.005013" rpy="-1.106498 -0.073039 -0.016613"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.013114 0.022161 0.056772" rpy="-0.017219 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.31572" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.082012 -0.237895 0.101500"/>
    <axis xyz="0.966834 -0.120191 -0.225356"/>
    <limit lower="-0.24318" upper="0.88384" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.008810 0.002976 0.036208" rpy="2.620188 -1.020260 2.031936"/>
    <axis xyz="-0.473430 0.874011 0.109396"/>
    <limit lower="-0.17373" upper="0.61123" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.020322 0.012083 -0.008588" rpy="-1.603127 -0.473849 -2.820559"/>
    <axis xyz="0.204259 0.013452 -0.978825"/>
    <limit lower="0.08237" upper="0.92043" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.016450 -0.001837 -0.003458" rpy="3.097102 1.364638 0.065764"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06483" upper="0.66483" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.010752" rpy="-2.626158 0.627881 0.808264"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.000000 -0.022161 0.056772" rpy="-0.046453 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.41019" upper="0.41019" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83417" upper="0.19638" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.041531" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90733" upper="0.07048" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.027822" rpy="0.829525 0.266084 -1.442104"/>
    <axis xyz="-0.123821 -0.694535 0.708724"/>
    <limit lower="-0.96824" upper="-0.05874" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.006737 0.018234 0.016692" rpy="-0.393882 0.787688 1.394371"/>
  </joint>
</robot>
