<?xml version="1.0"?>
<robot name="proc_row_9000118">
  <link name="post">
    <visual><origin xyz="-0.081671 0.017690 -0.020783" rpy="-2.221309 1.160879 0.748133"/><geometry><cylinder radius="0.012815" length="0.172220"/></geometry></visual>
    <collision><origin xyz="-0.081671 0.017690 -0.020783" rpy="-2.221309 1.160879 0.748133"/><geometry><cylinder radius="0.012815" length="0.172220"/></geometry></collision>
    <inertial><origin xyz="-0.081671 0.017690 -0.020783"/><mass value="0.50000"/><inertia ixx="5.9320e-03" ixy="0" ixz="0" iyy="5.9320e-03" iyz="0" izz="5.9320e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.033389" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074059 0.021110 0.066777"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033389" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074059 0.021110 0.066777"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033389"/><mass value="0.30000"/><inertia ixx="1.6454e-04" ixy="0" ixz="0" iyy="1.6454e-04" iyz="0" izz="1.6454e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.006779 -0.001139 -0.001321" rpy="1.900277 0.948010 1.675229"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.006779 -0.001139 -0.001321" rpy="1.900277 0.948010 1.675229"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.006779 -0.001139 -0.001321"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006809"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006809"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.2722e-08" ixy="0" ixz="0" iyy="9.2722e-08" iyz="0" izz="9.2722e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.017264 -0.006498 0.003971" rpy="1.298347 0.672908 -1.383199"/><geometry><box size="0.013618 0.013618 0.037739"/></geometry></visual>
    <collision><origin xyz="-0.017264 -0.006498 0.003971" rpy="1.298347 0.672908 -1.383199"/><geometry><box size="0.013618 0.013618 0.037739"/></geometry></collision>
    <inertial><origin xyz="-0.017264 -0.006498 0.003971"/><mass value="0.01000"/><inertia ixx="1.4242e-06" ixy="0" ixz="0" iyy="1.4242e-06" iyz="0" izz="1.4242e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.001359 0.001328 -0.014746" rpy="3.016001 -0.025521 2.145369"/><geometry><box size="0.012528 0.012528 0.029736"/></geometry></visual>
    <collision><origin xyz="0.001359 0.001328 -0.014746" rpy="3.016001 -0.025521 2.145369"/><geometry><box size="0.012528 0.012528 0.029736"/></geometry></collision>
    <inertial><origin xyz="0.001359 0.001328 -0.014746"/><mass value="0.01000"/><inertia ixx="8.8422e-07" ixy="0" ixz="0" iyy="8.8422e-07" iyz="0" izz="8.8422e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.789180 -1.188462 -2.520715"/><geometry><sphere radius="0.006190"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.789180 -1.188462 -2.520715"/><geometry><sphere radius="0.006190"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.6630e-08" ixy="0" ixz="0" iyy="7.6630e-08" iyz="0" izz="7.6630e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.036035 0.028716 -0.011622" rpy="-2.072116 1.036910 0.457159"/><geometry><box size="0.012380 0.012380 0.095041"/></geometry></visual>
    <collision><origin xyz="-0.036035 0.028716 -0.011622" rpy="-2.072116 1.036910 0.457159"/><geometry><box size="0.012380 0.012380 0.095041"/></geometry></collision>
    <inertial><origin xyz="-0.036035 0.028716 -0.011622"/><mass value="0.01000"/><inertia ixx="9.0328e-06" ixy="0" ixz="0" iyy="9.0328e-06" iyz="0" izz="9.0328e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006190"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006190"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.6630e-08" ixy="0" ixz="0" iyy="7.6630e-08" iyz="0" izz="7.6630e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.021418" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012380 0.012380 0.042837"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021418" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012380 0.012380 0.042837"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021418"/><mass value="0.01000"/><inertia ixx="1.8350e-06" ixy="0" ixz="0" iyy="1.8350e-06" iyz="0" izz="1.8350e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.006436 -0.007148 0.012005" rpy="-0.674488 0.039615 -2.359063"/><geometry><box size="0.011389 0.011389 0.030766"/></geometry></visual>
    <collision><origin xyz="0.006436 -0.007148 0.012005" rpy="-0.674488 0.039615 -2.359063"/><geometry><box size="0.011389 0.011389 0.030766"/></geometry></collision>
    <inertial><origin xyz="0.006436 -0.007148 0.012005"/><mass value="0.01000"/><inertia ixx="9.4657e-07" ixy="0" ixz="0" iyy="9.4657e-07" iyz="0" izz="9.4657e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.005756" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005200" length="0.011513"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005756" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005200" length="0.011513"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005756"/><mass value="0.01000"/><inertia ixx="5.3016e-07" ixy="0" ixz="0" iyy="5.3016e-07" iyz="0" izz="5.3016e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000963 0.005223 -0.001919" rpy="-2.130639 -0.876669 0.266631"/><geometry><box size="0.009409 0.009409 0.011295"/></geometry></visual>
    <collision><origin xyz="0.000963 0.005223 -0.001919" rpy="-2.130639 -0.876669 0.266631"/><geometry><box size="0.009409 0.009409 0.011295"/></geometry></collision>
    <inertial><origin xyz="0.000963 0.005223 -0.001919"/><mass value="0.01000"/><inertia ixx="1.2757e-07" ixy="0" ixz="0" iyy="1.2757e-07" iyz="0" izz="1.2757e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.002631" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005261"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002631" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005261"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002631"/><mass value="0.00400"/><inertia ixx="4.4292e-08" ixy="0" ixz="0" iyy="4.4292e-08" iyz="0" izz="4.4292e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.303554 -0.125003 2.071578"/><geometry><sphere radius="0.006190"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.303554 -0.125003 2.071578"/><geometry><sphere radius="0.006190"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.6630e-08" ixy="0" ixz="0" iyy="7.6630e-08" iyz="0" izz="7.6630e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.017159 0.001127 0.007658" rpy="-0.856355 -0.900893 0.908125"/><geometry><box size="0.012380 0.012380 0.037648"/></geometry></visual>
    <collision><origin xyz="-0.017159 0.001127 0.007658" rpy="-0.856355 -0.900893 0.908125"/><geometry><box size="0.012380 0.012380 0.037648"/></geometry></collision>
    <inertial><origin xyz="-0.017159 0.001127 0.007658"/><mass value="0.01000"/><inertia ixx="1.4173e-06" ixy="0" ixz="0" iyy="1.4173e-06" iyz="0" izz="1.4173e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005591 -0.014985 -0.001330" rpy="1.661190 0.407263 -0.321224"/><geometry><box size="0.011389 0.011389 0.032099"/></geometry></visual>
    <collision><origin xyz="-0.005591 -0.014985 -0.001330" rpy="1.661190 0.407263 -0.321224"/><geometry><box size="0.011389 0.011389 0.032099"/></geometry></collision>
    <inertial><origin xyz="-0.005591 -0.014985 -0.001330"/><mass value="0.01000"/><inertia ixx="1.0303e-06" ixy="0" ixz="0" iyy="1.0303e-06" iyz="0" izz="1.0303e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012963" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010399 0.010399 0.025926"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012963" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010399 0.010399 0.025926"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012963"/><mass value="0.01000"/><inertia ixx="6.7218e-07" ixy="0" ixz="0" iyy="6.7218e-07" iyz="0" izz="6.7218e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006190"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006190"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="7.6630e-08" ixy="0" ixz="0" iyy="7.6630e-08" iyz="0" izz="7.6630e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.049103" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006190" length="0.098207"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.049103" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006190" length="0.098207"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.049103"/><mass value="0.01000"/><inertia ixx="3.8578e-05" ixy="0" ixz="0" iyy="3.8578e-05" iyz="0" izz="3.8578e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-2.030255 0.272431 -0.854257"/>
    <axis xyz="-0.234657 -0.618110 -0.750250"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.083305 -0.848441 1.207967"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.020033 -0.012555" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.010555 0.020033" rpy="-2.175824 0.244088 1.633500"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.032115 -0.011790 0.034799" rpy="0.621977 -0.326166 -0.519817"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.20428" upper="1.20428" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.022309 1.155355 1.201064"/>
    <axis xyz="0.145845 -0.768292 -0.623262"/>
    <limit lower="0.08995" upper="0.91491" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.034529 -0.012997 0.007942" rpy="-2.486380 -1.405719 -0.402348"/>
    <axis xyz="-0.543299 0.839151 0.025518"/>
    <limit lower="0.06608" upper="1.08315" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.11166" offset="0.01608"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.027147 -0.055279 -0.007709" rpy="-2.735716 -0.566668 0.370331"/>
    <axis xyz="0.610679 0.703143 0.364226"/>
    <limit lower="-0.27628" upper="0.27628" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.015990 -0.320973 -1.431286"/>
    <axis xyz="-0.456625 -0.224621 0.860836"/>
    <limit lower="-1.34753" upper="0.14492" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.072070 0.057432 -0.023243" rpy="1.417789 -0.075056 2.594222"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.026799 -0.046159 -0.021048" rpy="-2.797767 0.976565 1.692710"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.37492" upper="0.37492" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72049" upper="0.09639" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.042837" rpy="-0.537033 -0.431665 2.465682"/>
    <axis xyz="-0.708576 -0.704522 -0.039604"/>
    <limit lower="-0.10865" upper="0.66994" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.012872 -0.014296 0.024010" rpy="-0.674488 0.039615 -2.359063"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11642" upper="0.59173" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.011513" rpy="1.922790 -0.171328 0.894026"/>
    <axis xyz="0.617110 0.168554 0.768613"/>
    <limit lower="-0.04833" upper="0.55167" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.001926 0.010447 -0.003837" rpy="-2.130639 -0.876669 0.266631"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.022544 -0.037697 -0.035149" rpy="-2.464116 -0.324668 -2.690874"/>
    <axis xyz="0.819209 0.490852 -0.296582"/>
    <limit lower="-0.41225" upper="0.41225" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.829753 1.036432 2.324084"/>
    <axis xyz="0.381999 0.489496 0.783882"/>
    <limit lower="-0.08705" upper="1.03197" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.034317 0.002254 0.015316" rpy="-2.559840 -0.388741 0.868554"/>
    <axis xyz="0.871242 -0.289904 -0.396097"/>
    <limit lower="-0.00295" upper="1.05390" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.011182 -0.029970 -0.002661" rpy="1.661190 0.407263 -0.321224"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03773" upper="0.91614" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.025926" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="-0.028142 -0.027578 -0.047329" rpy="-2.764527 1.032612 1.732080"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.48824" upper="0.48824" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.32504" upper="0.15858" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.098207" rpy="-3.023347 -0.298862 2.764391"/>
  </joint>
</robot>
