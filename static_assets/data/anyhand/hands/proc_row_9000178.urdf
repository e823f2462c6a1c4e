<?xml version="1.0"?>
<robot name="proc_row_9000178">
  <link name="post">
    <visual><origin xyz="0.016563 0.069526 -0.024819" rpy="-2.150427 -0.928636 0.248983"/><geometry><cylinder radius="0.017984" length="0.151316"/></geometry></visual>
    <collision><origin xyz="0.016563 0.069526 -0.024819" rpy="-2.150427 -0.928636 0.248983"/><geometry><cylinder radius="0.017984" length="0.151316"/></geometry></collision>
    <inertial><origin xyz="0.016563 0.069526 -0.024819"/><mass value="0.50000"/><inertia ixx="4.5793e-03" ixy="0" ixz="0" iyy="4.5793e-03" iyz="0" izz="4.5793e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.050408" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.063981 0.019670 0.100817"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050408" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.063981 0.019670 0.100817"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050408"/><mass value="0.30000"/><inertia ixx="3.0492e-04" ixy="0" ixz="0" iyy="3.0492e-04" iyz="0" izz="3.0492e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.019706" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016929 0.016929 0.039411"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019706" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016929 0.016929 0.039411"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019706"/><mass value="0.01000"/><inertia ixx="1.5533e-06" ixy="0" ixz="0" iyy="1.5533e-06" iyz="0" izz="1.5533e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.013644" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015575 0.015575 0.027288"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013644" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015575 0.015575 0.027288"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013644"/><mass value="0.01000"/><inertia ixx="7.4466e-07" ixy="0" ixz="0" iyy="7.4466e-07" iyz="0" izz="7.4466e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.001356 -0.002694 -0.004310" rpy="-2.761939 -0.490419 -2.739856"/><geometry><box size="0.014220 0.014220 0.010522"/></geometry></visual>
    <collision><origin xyz="-0.001356 -0.002694 -0.004310" rpy="-2.761939 -0.490419 -2.739856"/><geometry><box size="0.014220 0.014220 0.010522"/></geometry></collision>
    <inertial><origin xyz="-0.001356 -0.002694 -0.004310"/><mass value="0.01000"/><inertia ixx="2.0222e-07" ixy="0" ixz="0" iyy="2.0222e-07" iyz="0" izz="2.0222e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.002339 0.000942 0.002566" rpy="0.197121 -0.756425 -3.041898"/><geometry><sphere radius="0.007195"/></geometry></visual>
    <collision><origin xyz="0.002339 0.000942 0.002566" rpy="0.197121 -0.756425 -3.041898"/><geometry><sphere radius="0.007195"/></geometry></collision>
    <inertial><origin xyz="0.002339 0.000942 0.002566"/><mass value="0.00400"/><inertia ixx="8.2825e-08" ixy="0" ixz="0" iyy="8.2825e-08" iyz="0" izz="8.2825e-08"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.343824 0.878083 2.079512"/><geometry><sphere radius="0.007695"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.343824 0.878083 2.079512"/><geometry><sphere radius="0.007695"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1843e-07" ixy="0" ixz="0" iyy="1.1843e-07" iyz="0" izz="1.1843e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.014181 0.034943 0.010000" rpy="-1.262022 0.567126 -0.215818"/><geometry><box size="0.015390 0.015390 0.078028"/></geometry></visual>
    <collision><origin xyz="0.014181 0.034943 0.010000" rpy="-1.262022 0.567126 -0.215818"/><geometry><box size="0.015390 0.015390 0.078028"/></geometry></collision>
    <inertial><origin xyz="0.014181 0.034943 0.010000"/><mass value="0.01000"/><inertia ixx="6.0884e-06" ixy="0" ixz="0" iyy="6.0884e-06" iyz="0" izz="6.0884e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007695"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007695"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1843e-07" ixy="0" ixz="0" iyy="1.1843e-07" iyz="0" izz="1.1843e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019531" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007695" length="0.039062"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019531" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007695" length="0.039062"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019531"/><mass value="0.01000"/><inertia ixx="6.1033e-06" ixy="0" ixz="0" iyy="6.1033e-06" iyz="0" izz="6.1033e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014837" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014159 0.014159 0.029675"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014837" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014159 0.014159 0.029675"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014837"/><mass value="0.01000"/><inertia ixx="8.8059e-07" ixy="0" ixz="0" iyy="8.8059e-07" iyz="0" izz="8.8059e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.011145 -0.004110 -0.006769" rpy="-2.128816 -0.362552 2.141962"/><geometry><cylinder radius="0.006464" length="0.027345"/></geometry></visual>
    <collision><origin xyz="-0.011145 -0.004110 -0.006769" rpy="-2.128816 -0.362552 2.141962"/><geometry><cylinder radius="0.006464" length="0.027345"/></geometry></collision>
    <inertial><origin xyz="-0.011145 -0.004110 -0.006769"/><mass value="0.01000"/><inertia ixx="2.9909e-06" ixy="0" ixz="0" iyy="2.9909e-06" iyz="0" izz="2.9909e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003270" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006541"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003270" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006541"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003270"/><mass value="0.00400"/><inertia ixx="6.8450e-08" ixy="0" ixz="0" iyy="6.8450e-08" iyz="0" izz="6.8450e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007695"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007695"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1843e-07" ixy="0" ixz="0" iyy="1.1843e-07" iyz="0" izz="1.1843e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.032634" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015390 0.015390 0.065268"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.032634" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015390 0.015390 0.065268"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.032634"/><mass value="0.01000"/><inertia ixx="4.2599e-06" ixy="0" ixz="0" iyy="4.2599e-06" iyz="0" izz="4.2599e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.011093" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014159 0.014159 0.022187"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011093" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014159 0.014159 0.022187"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011093"/><mass value="0.01000"/><inertia ixx="4.9225e-07" ixy="0" ixz="0" iyy="4.9225e-07" iyz="0" izz="4.9225e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000102 -0.003205 -0.000643" rpy="-1.857077 -0.801156 -2.964964"/><geometry><sphere radius="0.006541"/></geometry></visual>
    <collision><origin xyz="-0.000102 -0.003205 -0.000643" rpy="-1.857077 -0.801156 -2.964964"/><geometry><sphere radius="0.006541"/></geometry></collision>
    <inertial><origin xyz="-0.000102 -0.003205 -0.000643"/><mass value="0.00400"/><inertia ixx="6.8450e-08" ixy="0" ixz="0" iyy="6.8450e-08" iyz="0" izz="6.8450e-08"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007695"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007695"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1843e-07" ixy="0" ixz="0" iyy="1.1843e-07" iyz="0" izz="1.1843e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.011537 -0.013583 -0.005446" rpy="-1.899486 0.438444 2.293705"/><geometry><cylinder radius="0.007695" length="0.037270"/></geometry></visual>
    <collision><origin xyz="-0.011537 -0.013583 -0.005446" rpy="-1.899486 0.438444 2.293705"/><geometry><cylinder radius="0.007695" length="0.037270"/></geometry></collision>
    <inertial><origin xyz="-0.011537 -0.013583 -0.005446"/><mass value="0.01000"/><inertia ixx="5.5563e-06" ixy="0" ixz="0" iyy="5.5563e-06" iyz="0" izz="5.5563e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.002069 -0.010306 0.007795" rpy="0.926125 0.132755 -0.297291"/><geometry><cylinder radius="0.007079" length="0.026172"/></geometry></visual>
    <collision><origin xyz="-0.002069 -0.010306 0.007795" rpy="0.926125 0.132755 -0.297291"/><geometry><cylinder radius="0.007079" length="0.026172"/></geometry></collision>
    <inertial><origin xyz="-0.002069 -0.010306 0.007795"/><mass value="0.01000"/><inertia ixx="2.7399e-06" ixy="0" ixz="0" iyy="2.7399e-06" iyz="0" izz="2.7399e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.011583" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006464" length="0.023166"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011583" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006464" length="0.023166"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011583"/><mass value="0.01000"/><inertia ixx="2.1466e-06" ixy="0" ixz="0" iyy="2.1466e-06" iyz="0" izz="2.1466e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.316649 -0.706588 -2.713163"/>
    <axis xyz="0.071698 0.986703 0.145862"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.340042 -0.022104 -0.603866"/>
    <axis xyz="-0.718231 -0.495469 -0.488523"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.015971 -0.013267 -0.024975" rpy="1.055099 0.136976 2.097426"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.028951 -0.024738 0.039168" rpy="-1.570796 -0.000000 2.030728"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08098" upper="0.96771" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.039411" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00459" upper="1.01614" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.027288" rpy="-2.582932 0.260660 -2.568610"/>
    <axis xyz="0.811903 0.344930 -0.470995"/>
    <limit lower="-0.73284" upper="-0.08620" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="-0.002712 -0.005389 -0.008621" rpy="2.930337 1.250705 0.318733"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.018266 0.000048 0.110512" rpy="0.535501 0.655160 -2.070705"/>
    <axis xyz="-0.695914 -0.685098 -0.215275"/>
    <limit lower="-0.34143" upper="0.34143" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.672770 0.327664 1.771676"/>
    <axis xyz="-0.823882 0.180621 0.537211"/>
    <limit lower="-1.10573" upper="0.00624" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.006089 -0.004645 0.110512" rpy="0.000000 0.113404 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.42165" upper="0.42165" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15432" upper="0.87155" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.039062" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78122" upper="0.01187" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.029675" rpy="-2.595894 0.953040 2.631487"/>
    <axis xyz="0.505470 -0.786584 -0.354662"/>
    <limit lower="-1.13343" upper="-0.20635" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.04285" offset="-0.26873"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="-0.022291 -0.008220 -0.013538" rpy="-2.128816 -0.362552 2.141962"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.006089 -0.003880 0.110512" rpy="0.000000 0.009036 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.41216" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.61913" upper="0.15809" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.065268" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.28534" upper="1.63829" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.02611" offset="-0.07312"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.022187" rpy="-1.768687 0.031088 -2.325924"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.018266 -0.001529 0.110512" rpy="0.000000 0.090720 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.34050" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.952135 0.667570 2.438318"/>
    <axis xyz="-0.598993 0.678956 -0.424531"/>
    <limit lower="-0.03847" upper="1.00376" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.023073 -0.027167 -0.010893" rpy="-3.001479 0.635612 1.992022"/>
    <axis xyz="-0.947720 0.290354 0.132365"/>
    <limit lower="-0.93673" upper="-0.20122" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.60976" offset="-0.27468"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.004137 -0.020612 0.015589" rpy="0.926125 0.132755 -0.297291"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01066" upper="1.36511" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.20362" offset="0.10697"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.023166" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
