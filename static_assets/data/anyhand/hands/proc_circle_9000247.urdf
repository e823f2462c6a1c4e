<?xml version="1.0"?>
<robot name="proc_circle_9000247">
  <link name="palm">
    <visual><origin xyz="0.012765 -0.021530 -0.004669" rpy="-1.760908 0.243877 -2.652849"/><geometry><box size="0.080947 0.080947 0.050923"/></geometry></visual>
    <collision><origin xyz="0.012765 -0.021530 -0.004669" rpy="-1.760908 0.243877 -2.652849"/><geometry><box size="0.080947 0.080947 0.050923"/></geometry></collision>
    <inertial><origin xyz="0.012765 -0.021530 -0.004669"/><mass value="0.30000"/><inertia ixx="1.9657e-04" ixy="0" ixz="0" iyy="1.9657e-04" iyz="0" izz="1.9657e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.002970 0.002898 0.005637" rpy="-0.539326 -0.352492 -1.320896"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.002970 0.002898 0.005637" rpy="-0.539326 -0.352492 -1.320896"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.002970 0.002898 0.005637"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009591"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009591"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8398e-07" ixy="0" ixz="0" iyy="1.8398e-07" iyz="0" izz="1.8398e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.023236 0.015365 -0.003840" rpy="-1.713130 -0.274331 -0.947746"/><geometry><cylinder radius="0.009591" length="0.056241"/></geometry></visual>
    <collision><origin xyz="0.023236 0.015365 -0.003840" rpy="-1.713130 -0.274331 -0.947746"/><geometry><cylinder radius="0.009591" length="0.056241"/></geometry></collision>
    <inertial><origin xyz="0.023236 0.015365 -0.003840"/><mass value="0.01000"/><inertia ixx="1.2652e-05" ixy="0" ixz="0" iyy="1.2652e-05" iyz="0" izz="1.2652e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.020988" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008824" length="0.041977"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.020988" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008824" length="0.041977"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.020988"/><mass value="0.01000"/><inertia ixx="7.0481e-06" ixy="0" ixz="0" iyy="7.0481e-06" iyz="0" izz="7.0481e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.004130" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008056" length="0.008259"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004130" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008056" length="0.008259"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004130"/><mass value="0.01000"/><inertia ixx="2.7288e-07" ixy="0" ixz="0" iyy="2.7288e-07" iyz="0" izz="2.7288e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.009370 0.795637 -2.567661"/><geometry><sphere radius="0.009591"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.009370 0.795637 -2.567661"/><geometry><sphere radius="0.009591"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8398e-07" ixy="0" ixz="0" iyy="1.8398e-07" iyz="0" izz="1.8398e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.031386" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009591" length="0.062773"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031386" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009591" length="0.062773"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031386"/><mass value="0.01000"/><inertia ixx="1.5762e-05" ixy="0" ixz="0" iyy="1.5762e-05" iyz="0" izz="1.5762e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.007621" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008824"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007621" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008824"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007621"/><mass value="0.01000"/><inertia ixx="3.1143e-07" ixy="0" ixz="0" iyy="3.1143e-07" iyz="0" izz="3.1143e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009591"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009591"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8398e-07" ixy="0" ixz="0" iyy="1.8398e-07" iyz="0" izz="1.8398e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.014303" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009591" length="0.028607"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014303" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009591" length="0.028607"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014303"/><mass value="0.01000"/><inertia ixx="3.2733e-06" ixy="0" ixz="0" iyy="3.2733e-06" iyz="0" izz="3.2733e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.007144 0.002463 0.002239" rpy="-0.989305 -1.027242 -1.751215"/><geometry><cylinder radius="0.008824" length="0.015762"/></geometry></visual>
    <collision><origin xyz="0.007144 0.002463 0.002239" rpy="-0.989305 -1.027242 -1.751215"/><geometry><cylinder radius="0.008824" length="0.015762"/></geometry></collision>
    <inertial><origin xyz="0.007144 0.002463 0.002239"/><mass value="0.01000"/><inertia ixx="9.9373e-07" ixy="0" ixz="0" iyy="9.9373e-07" iyz="0" izz="9.9373e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 -0.000000 0.004285" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016113 0.016113 0.008571"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004285" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016113 0.016113 0.008571"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004285"/><mass value="0.01000"/><inertia ixx="2.5963e-07" ixy="0" ixz="0" iyy="2.5963e-07" iyz="0" izz="2.5963e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 -0.000000 0.004098" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007289"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004098" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007289"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004098"/><mass value="0.01000"/><inertia ixx="2.1253e-07" ixy="0" ixz="0" iyy="2.1253e-07" iyz="0" izz="2.1253e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009591"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009591"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8398e-07" ixy="0" ixz="0" iyy="1.8398e-07" iyz="0" izz="1.8398e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.019462 -0.002561 0.021710" rpy="0.380013 0.645606 -2.424721"/><geometry><box size="0.019182 0.019182 0.058538"/></geometry></visual>
    <collision><origin xyz="-0.019462 -0.002561 0.021710" rpy="0.380013 0.645606 -2.424721"/><geometry><box size="0.019182 0.019182 0.058538"/></geometry></collision>
    <inertial><origin xyz="-0.019462 -0.002561 0.021710"/><mass value="0.01000"/><inertia ixx="3.4267e-06" ixy="0" ixz="0" iyy="3.4267e-06" iyz="0" izz="3.4267e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.016229" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017648 0.017648 0.032458"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016229" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017648 0.017648 0.032458"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016229"/><mass value="0.01000"/><inertia ixx="1.0535e-06" ixy="0" ixz="0" iyy="1.0535e-06" iyz="0" izz="1.0535e-06"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.138523 -0.535573 0.937167"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.009706 -0.014765 -0.064922" rpy="-2.558518 0.090406 2.220453"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.49019" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.815684 -0.972531 0.073356"/>
    <axis xyz="0.561695 -0.781735 0.270903"/>
    <limit lower="-0.34410" upper="0.75368" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.046473 0.030730 -0.007680" rpy="-1.713130 -0.274331 -0.947746"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.02702" upper="0.66049" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.041977" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.19103" upper="0.82153" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.008259" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.006696 -0.040637 -0.053206" rpy="1.809697 -0.885054 -0.827045"/>
    <axis xyz="0.594744 0.395678 -0.699799"/>
    <limit lower="-0.47734" upper="0.47734" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.009370 0.795637 -2.567661"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.38876" upper="0.18545" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.062773" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.13561" upper="0.94582" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.015243" rpy="-0.199736 0.384760 2.920788"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.039551 -0.041150 -0.035630" rpy="2.225974 0.043656 -0.738320"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.39004" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.44357" upper="0.45127" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.028607" rpy="0.833057 -1.134771 1.792342"/>
    <axis xyz="-0.092804 -0.508787 0.855876"/>
    <limit lower="-0.17799" upper="0.68366" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.014287 0.004926 0.004477" rpy="-0.989305 -1.027242 -1.751215"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00763" upper="0.70628" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 -0.000000 0.008571" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.59393" upper="0.00607" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="-0.044808 -0.009030 -0.049374" rpy="2.810612 -0.633033 -2.287013"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.41943" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.117405 0.727416 2.508479"/>
    <axis xyz="0.602139 0.524793 0.601682"/>
    <limit lower="-1.21115" upper="0.21871" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.038924 -0.005121 0.043421" rpy="0.380013 0.645606 -2.424721"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="0.00068" upper="1.29294" effort="2" velocity="4"/>
  </joint>
</robot>
