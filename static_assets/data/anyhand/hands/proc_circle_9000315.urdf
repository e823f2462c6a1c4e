<?xml version="1.0"?>
<robot name="proc_circle_9000315">
  <link name="post">
    <visual><origin xyz="-0.055570 0.032730 -0.017017" rpy="-1.884607 -0.597936 1.219206"/><geometry><cylinder radius="0.022488" length="0.133399"/></geometry></visual>
    <collision><origin xyz="-0.055570 0.032730 -0.017017" rpy="-1.884607 -0.597936 1.219206"/><geometry><cylinder radius="0.022488" length="0.133399"/></geometry></collision>
    <inertial><origin xyz="-0.055570 0.032730 -0.017017"/><mass value="0.50000"/><inertia ixx="3.5591e-03" ixy="0" ixz="0" iyy="3.5591e-03" iyz="0" izz="3.5591e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.002249 0.006261 0.012018" rpy="0.356308 -0.366702 -2.719702"/><geometry><box size="0.117155 0.117155 0.027473"/></geometry></visual>
    <collision><origin xyz="0.002249 0.006261 0.012018" rpy="0.356308 -0.366702 -2.719702"/><geometry><box size="0.117155 0.117155 0.027473"/></geometry></collision>
    <inertial><origin xyz="0.002249 0.006261 0.012018"/><mass value="0.30000"/><inertia ixx="4.1176e-04" ixy="0" ixz="0" iyy="4.1176e-04" iyz="0" izz="4.1176e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.003106 -0.002030 -0.001494" rpy="-2.303595 -0.978507 2.791038"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.003106 -0.002030 -0.001494" rpy="-2.303595 -0.978507 2.791038"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.003106 -0.002030 -0.001494"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009175"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009175"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6838e-07" ixy="0" ixz="0" iyy="1.6838e-07" iyz="0" izz="1.6838e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.018585" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018351 0.018351 0.037169"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018585" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018351 0.018351 0.037169"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018585"/><mass value="0.01000"/><inertia ixx="1.3816e-06" ixy="0" ixz="0" iyy="1.3816e-06" iyz="0" izz="1.3816e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005944 0.009840 0.014116" rpy="-0.615687 0.318120 -0.127109"/><geometry><box size="0.016883 0.016883 0.036410"/></geometry></visual>
    <collision><origin xyz="0.005944 0.009840 0.014116" rpy="-0.615687 0.318120 -0.127109"/><geometry><box size="0.016883 0.016883 0.036410"/></geometry></collision>
    <inertial><origin xyz="0.005944 0.009840 0.014116"/><mass value="0.01000"/><inertia ixx="1.3257e-06" ixy="0" ixz="0" iyy="1.3257e-06" iyz="0" izz="1.3257e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.013802" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015415 0.015415 0.027605"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013802" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015415 0.015415 0.027605"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013802"/><mass value="0.01000"/><inertia ixx="7.6203e-07" ixy="0" ixz="0" iyy="7.6203e-07" iyz="0" izz="7.6203e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003900" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007799"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003900" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007799"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003900"/><mass value="0.00400"/><inertia ixx="9.7321e-08" ixy="0" ixz="0" iyy="9.7321e-08" iyz="0" izz="9.7321e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009175"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009175"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6838e-07" ixy="0" ixz="0" iyy="1.6838e-07" iyz="0" izz="1.6838e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.021296 -0.006082 -0.018176" rpy="-2.518114 -0.673869 -1.134311"/><geometry><box size="0.018351 0.018351 0.057303"/></geometry></visual>
    <collision><origin xyz="0.021296 -0.006082 -0.018176" rpy="-2.518114 -0.673869 -1.134311"/><geometry><box size="0.018351 0.018351 0.057303"/></geometry></collision>
    <inertial><origin xyz="0.021296 -0.006082 -0.018176"/><mass value="0.01000"/><inertia ixx="3.2836e-06" ixy="0" ixz="0" iyy="3.2836e-06" iyz="0" izz="3.2836e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.021870" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016883 0.016883 0.043739"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.021870" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016883 0.016883 0.043739"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.021870"/><mass value="0.01000"/><inertia ixx="1.9131e-06" ixy="0" ixz="0" iyy="1.9131e-06" iyz="0" izz="1.9131e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.784917 -0.036826 2.414890"/><geometry><sphere radius="0.009175"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.784917 -0.036826 2.414890"/><geometry><sphere radius="0.009175"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6838e-07" ixy="0" ixz="0" iyy="1.6838e-07" iyz="0" izz="1.6838e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.024814 -0.016707 0.014735" rpy="-0.921601 -0.751116 1.685479"/><geometry><box size="0.018351 0.018351 0.066692"/></geometry></visual>
    <collision><origin xyz="-0.024814 -0.016707 0.014735" rpy="-0.921601 -0.751116 1.685479"/><geometry><box size="0.018351 0.018351 0.066692"/></geometry></collision>
    <inertial><origin xyz="-0.024814 -0.016707 0.014735"/><mass value="0.01000"/><inertia ixx="4.4478e-06" ixy="0" ixz="0" iyy="4.4478e-06" iyz="0" izz="4.4478e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014703" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016883 0.016883 0.029406"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014703" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016883 0.016883 0.029406"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014703"/><mass value="0.01000"/><inertia ixx="8.6471e-07" ixy="0" ixz="0" iyy="8.6471e-07" iyz="0" izz="8.6471e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009175"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009175"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6838e-07" ixy="0" ixz="0" iyy="1.6838e-07" iyz="0" izz="1.6838e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.009127 0.003537 0.012395" rpy="0.657535 -0.130134 -1.774000"/><geometry><box size="0.018351 0.018351 0.031588"/></geometry></visual>
    <collision><origin xyz="-0.009127 0.003537 0.012395" rpy="0.657535 -0.130134 -1.774000"/><geometry><box size="0.018351 0.018351 0.031588"/></geometry></collision>
    <inertial><origin xyz="-0.009127 0.003537 0.012395"/><mass value="0.01000"/><inertia ixx="9.9779e-07" ixy="0" ixz="0" iyy="9.9779e-07" iyz="0" izz="9.9779e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.007971 -0.005574 0.010406" rpy="0.749643 0.061611 0.894505"/><geometry><box size="0.016883 0.016883 0.028489"/></geometry></visual>
    <collision><origin xyz="0.007971 -0.005574 0.010406" rpy="0.749643 0.061611 0.894505"/><geometry><box size="0.016883 0.016883 0.028489"/></geometry></collision>
    <inertial><origin xyz="0.007971 -0.005574 0.010406"/><mass value="0.01000"/><inertia ixx="8.1160e-07" ixy="0" ixz="0" iyy="8.1160e-07" iyz="0" izz="8.1160e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 -0.000000 0.012736" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007707" length="0.025472"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012736" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007707" length="0.025472"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012736"/><mass value="0.01000"/><inertia ixx="2.5953e-06" ixy="0" ixz="0" iyy="2.5953e-06" iyz="0" izz="2.5953e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 -0.000000 0.009075" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009075"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009075" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009075"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009075"/><mass value="0.01000"/><inertia ixx="3.2944e-07" ixy="0" ixz="0" iyy="3.2944e-07" iyz="0" izz="3.2944e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="1.030047 0.524883 -0.224238"/><geometry><sphere radius="0.009175"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="1.030047 0.524883 -0.224238"/><geometry><sphere radius="0.009175"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6838e-07" ixy="0" ixz="0" iyy="1.6838e-07" iyz="0" izz="1.6838e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.036009" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018351 0.018351 0.072019"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036009" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018351 0.018351 0.072019"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036009"/><mass value="0.01000"/><inertia ixx="5.1867e-06" ixy="0" ixz="0" iyy="5.1867e-06" iyz="0" izz="5.1867e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.016781 -0.000105 0.002748" rpy="1.080668 -1.220432 -1.099952"/><geometry><box size="0.016883 0.016883 0.034010"/></geometry></visual>
    <collision><origin xyz="-0.016781 -0.000105 0.002748" rpy="1.080668 -1.220432 -1.099952"/><geometry><box size="0.016883 0.016883 0.034010"/></geometry></collision>
    <inertial><origin xyz="-0.016781 -0.000105 0.002748"/><mass value="0.01000"/><inertia ixx="1.1567e-06" ixy="0" ixz="0" iyy="1.1567e-06" iyz="0" izz="1.1567e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.001666 -0.000981 0.000510" rpy="0.694998 1.138530 -0.313188"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.373118 -1.348451 -1.147668"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.036053 0.026345 0.037196" rpy="0.057270 0.498402 1.410252"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.27950" upper="0.27950" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99736" upper="0.47671" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.037169" rpy="0.608732 -0.332596 -0.080165"/>
    <axis xyz="-0.942163 0.120406 0.312781"/>
    <limit lower="-1.35378" upper="0.00153" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.011888 0.019679 0.028233" rpy="-0.615687 0.318120 -0.127109"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94406" upper="-0.07533" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.027605" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.015004 -0.014121 0.054341" rpy="0.204422 0.104498 2.606166"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.38593" upper="0.38593" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.818689 -0.837980 -1.054320"/>
    <axis xyz="0.330348 -0.708150 0.624014"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.042593 -0.012164 -0.036352" rpy="-2.518114 -0.673869 -1.134311"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.043739" rpy="-0.927959 0.316256 0.915406"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.039773 -0.008981 0.041412" rpy="1.659553 -0.251424 0.701556"/>
    <axis xyz="0.643389 0.735500 -0.212344"/>
    <limit lower="-0.31323" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.392211 0.514703 -2.222108"/>
    <axis xyz="-0.083641 0.726126 0.682455"/>
    <limit lower="-0.20698" upper="1.32030" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.049627 -0.033414 0.029470" rpy="-0.921601 -0.751116 1.685479"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09189" upper="1.17869" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.041448 0.036941 0.017173" rpy="-0.500344 -0.300456 -0.938815"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.28352" upper="0.28352" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.277952 0.616111 1.818504"/>
    <axis xyz="0.200101 0.971144 -0.129767"/>
    <limit lower="-0.97827" upper="0.24038" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.018254 0.007074 0.024790" rpy="0.093177 -0.191411 -2.680628"/>
    <axis xyz="0.624717 0.778420 -0.061572"/>
    <limit lower="-0.09538" upper="0.82599" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.015943 -0.011148 0.020812" rpy="0.749643 0.061611 0.894505"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.11720" upper="0.64845" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.000000 -0.000000 0.025472" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.16360" upper="0.89883" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="1.25703" offset="0.03372"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.018150" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="-0.004693 0.055656 0.016056" rpy="-1.367273 0.413552 0.741826"/>
    <axis xyz="0.060866 -0.893220 0.445480"/>
    <limit lower="0.00000" upper="0.47250" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="1.030047 0.524883 -0.224238"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.20414" upper="1.19005" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.072019" rpy="-0.038373 1.408388 0.273011"/>
    <axis xyz="0.155707 -0.305891 0.939248"/>
    <limit lower="-0.24800" upper="1.17175" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="0.94661" offset="-0.00476"/>
  </joint>
</robot>
