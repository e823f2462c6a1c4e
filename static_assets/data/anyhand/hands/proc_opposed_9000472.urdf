<?xml version="1.0"?>
<robot name="proc_opposed_9000472">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015413" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.084754 0.107645 0.030827"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015413" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.084754 0.107645 0.030827"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015413"/><mass value="0.30000"/><inertia ixx="3.4763e-04" ixy="0" ixz="0" iyy="3.4763e-04" iyz="0" izz="3.4763e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007937"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007937"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2598e-07" ixy="0" ixz="0" iyy="1.2598e-07" iyz="0" izz="1.2598e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.008474 -0.005866 -0.030793" rpy="-2.830387 -0.087785 -1.910204"/><geometry><box size="0.015873 0.015873 0.064944"/></geometry></visual>
    <collision><origin xyz="0.008474 -0.005866 -0.030793" rpy="-2.830387 -0.087785 -1.910204"/><geometry><box size="0.015873 0.015873 0.064944"/></geometry></collision>
    <inertial><origin xyz="0.008474 -0.005866 -0.030793"/><mass value="0.01000"/><inertia ixx="4.2177e-06" ixy="0" ixz="0" iyy="4.2177e-06" iyz="0" izz="4.2177e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.018795" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007302" length="0.037589"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018795" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007302" length="0.037589"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018795"/><mass value="0.01000"/><inertia ixx="5.6518e-06" ixy="0" ixz="0" iyy="5.6518e-06" iyz="0" izz="5.6518e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.639876 -1.441479 0.009069"/><geometry><sphere radius="0.007937"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.639876 -1.441479 0.009069"/><geometry><sphere radius="0.007937"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2598e-07" ixy="0" ixz="0" iyy="1.2598e-07" iyz="0" izz="1.2598e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.012242 0.005780 0.007399" rpy="-1.039390 -0.328920 -1.317363"/><geometry><cylinder radius="0.007937" length="0.030856"/></geometry></visual>
    <collision><origin xyz="0.012242 0.005780 0.007399" rpy="-1.039390 -0.328920 -1.317363"/><geometry><cylinder radius="0.007937" length="0.030856"/></geometry></collision>
    <inertial><origin xyz="0.012242 0.005780 0.007399"/><mass value="0.01000"/><inertia ixx="3.8084e-06" ixy="0" ixz="0" iyy="3.8084e-06" iyz="0" izz="3.8084e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.001507 0.006291 0.009317" rpy="0.424635 -0.447632 -2.613178"/><geometry><cylinder radius="0.007302" length="0.022686"/></geometry></visual>
    <collision><origin xyz="0.001507 0.006291 0.009317" rpy="0.424635 -0.447632 -2.613178"/><geometry><cylinder radius="0.007302" length="0.022686"/></geometry></collision>
    <inertial><origin xyz="0.001507 0.006291 0.009317"/><mass value="0.01000"/><inertia ixx="2.0587e-06" ixy="0" ixz="0" iyy="2.0587e-06" iyz="0" izz="2.0587e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.007528 0.004686 -0.000716" rpy="-1.670956 -0.635286 1.073541"/><geometry><cylinder radius="0.006667" length="0.017793"/></geometry></visual>
    <collision><origin xyz="-0.007528 0.004686 -0.000716" rpy="-1.670956 -0.635286 1.073541"/><geometry><cylinder radius="0.006667" length="0.017793"/></geometry></collision>
    <inertial><origin xyz="-0.007528 0.004686 -0.000716"/><mass value="0.01000"/><inertia ixx="1.2664e-06" ixy="0" ixz="0" iyy="1.2664e-06" iyz="0" izz="1.2664e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007937"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007937"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2598e-07" ixy="0" ixz="0" iyy="1.2598e-07" iyz="0" izz="1.2598e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.003486 -0.008195 0.008984" rpy="0.000545 0.780989 -1.972248"/><geometry><box size="0.015873 0.015873 0.025300"/></geometry></visual>
    <collision><origin xyz="-0.003486 -0.008195 0.008984" rpy="0.000545 0.780989 -1.972248"/><geometry><box size="0.015873 0.015873 0.025300"/></geometry></collision>
    <inertial><origin xyz="-0.003486 -0.008195 0.008984"/><mass value="0.01000"/><inertia ixx="6.4007e-07" ixy="0" ixz="0" iyy="6.4007e-07" iyz="0" izz="6.4007e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.011128" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007302" length="0.022255"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011128" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007302" length="0.022255"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011128"/><mass value="0.01000"/><inertia ixx="1.9812e-06" ixy="0" ixz="0" iyy="1.9812e-06" iyz="0" izz="1.9812e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 -0.000000 0.009655" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013334 0.013334 0.019311"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009655" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013334 0.013334 0.019311"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009655"/><mass value="0.01000"/><inertia ixx="3.7290e-07" ixy="0" ixz="0" iyy="3.7290e-07" iyz="0" izz="3.7290e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 -0.000000 0.007450" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012064 0.012064 0.014900"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007450" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012064 0.012064 0.014900"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007450"/><mass value="0.01000"/><inertia ixx="2.2200e-07" ixy="0" ixz="0" iyy="2.2200e-07" iyz="0" izz="2.2200e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.121430 -0.120089 2.421541"/><geometry><sphere radius="0.007937"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.121430 -0.120089 2.421541"/><geometry><sphere radius="0.007937"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2598e-07" ixy="0" ixz="0" iyy="1.2598e-07" iyz="0" izz="1.2598e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.010885 0.032917 -0.010753" rpy="1.872369 -0.072308 -2.844704"/><geometry><cylinder radius="0.007937" length="0.072598"/></geometry></visual>
    <collision><origin xyz="-0.010885 0.032917 -0.010753" rpy="1.872369 -0.072308 -2.844704"/><geometry><cylinder radius="0.007937" length="0.072598"/></geometry></collision>
    <inertial><origin xyz="-0.010885 0.032917 -0.010753"/><mass value="0.01000"/><inertia ixx="2.1082e-05" ixy="0" ixz="0" iyy="2.1082e-05" iyz="0" izz="2.1082e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.063094 -0.024370 0.070085" rpy="-1.224656 0.459093 -2.868722"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.030440 0.041886 0.040764" rpy="-0.034271 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.35520" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.953355 -0.264008 -1.921490"/>
    <axis xyz="0.331646 0.939321 -0.087672"/>
    <limit lower="-1.13189" upper="0.38896" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.016947 -0.011732 -0.061586" rpy="-2.830387 -0.087785 -1.910204"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07359" upper="1.49180" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.030440 0.041886 0.040764" rpy="1.567337 0.035659 1.441402"/>
    <axis xyz="-0.059398 -0.998195 0.008901"/>
    <limit lower="-0.39735" upper="0.39735" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.130457 -0.156793 0.875919"/>
    <axis xyz="0.237288 -0.916161 0.323021"/>
    <limit lower="-0.17040" upper="0.77171" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.024485 0.011559 0.014798" rpy="1.247153 0.759004 1.197707"/>
    <axis xyz="0.778520 0.454492 -0.432832"/>
    <limit lower="-1.07870" upper="-0.18428" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.84325" offset="-0.37796"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.003015 0.012583 0.018635" rpy="1.687027 0.402415 -1.772902"/>
    <axis xyz="-0.383950 -0.707425 -0.593407"/>
    <limit lower="-0.69498" upper="0.17391" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.81614" offset="-0.01516"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.015056 0.009373 -0.001432" rpy="-1.670956 -0.635286 1.073541"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.030440 -0.041886 0.040764" rpy="-0.113882 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.38550" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.739468 0.279199 1.863666"/>
    <axis xyz="0.277521 0.653751 0.703982"/>
    <limit lower="-0.78001" upper="0.19403" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.006972 -0.016389 0.017968" rpy="0.000545 0.780989 -1.972248"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01344" upper="0.81440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.022255" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78642" upper="-0.02928" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 -0.000000 0.019311" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13786" upper="0.58984" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.030440 -0.041886 0.040764" rpy="2.286574 -0.507866 -0.546850"/>
    <axis xyz="0.514833 0.681989 -0.519459"/>
    <limit lower="-0.46599" upper="0.46599" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.251341 -0.023804 -0.989881"/>
    <axis xyz="0.953753 0.291782 -0.072245"/>
    <limit lower="-1.54138" upper="0.15675" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="-0.021770 0.065833 -0.021507" rpy="-0.111478 0.025312 2.792306"/>
  </joint>
</robot>
