<?xml version="1.0"?>
<robot name="proc_circle_9000514">
  <link name="post">
    <visual><origin xyz="0.010457 0.097679 0.000128" rpy="-1.569466 0.207049 -0.106377"/><geometry><cylinder radius="0.012299" length="0.196474"/></geometry></visual>
    <collision><origin xyz="0.010457 0.097679 0.000128" rpy="-1.569466 0.207049 -0.106377"/><geometry><cylinder radius="0.012299" length="0.196474"/></geometry></collision>
    <inertial><origin xyz="0.010457 0.097679 0.000128"/><mass value="0.50000"/><inertia ixx="7.7204e-03" ixy="0" ixz="0" iyy="7.7204e-03" iyz="0" izz="7.7204e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.010396 0.015741 -0.002295" rpy="-1.819138 -1.057263 0.801044"/><geometry><box size="0.128310 0.128310 0.038007"/></geometry></visual>
    <collision><origin xyz="-0.010396 0.015741 -0.002295" rpy="-1.819138 -1.057263 0.801044"/><geometry><box size="0.128310 0.128310 0.038007"/></geometry></collision>
    <inertial><origin xyz="-0.010396 0.015741 -0.002295"/><mass value="0.30000"/><inertia ixx="4.9390e-04" ixy="0" ixz="0" iyy="4.9390e-04" iyz="0" izz="4.9390e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010591"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010591"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2433e-07" ixy="0" ixz="0" iyy="2.2433e-07" iyz="0" izz="2.2433e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.024818 -0.022606 0.001194" rpy="-1.498436 -1.056920 -2.372630"/><geometry><box size="0.021182 0.021182 0.067183"/></geometry></visual>
    <collision><origin xyz="0.024818 -0.022606 0.001194" rpy="-1.498436 -1.056920 -2.372630"/><geometry><box size="0.021182 0.021182 0.067183"/></geometry></collision>
    <inertial><origin xyz="0.024818 -0.022606 0.001194"/><mass value="0.01000"/><inertia ixx="4.5136e-06" ixy="0" ixz="0" iyy="4.5136e-06" iyz="0" izz="4.5136e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010591"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010591"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.2433e-07" ixy="0" ixz="0" iyy="2.2433e-07" iyz="0" izz="2.2433e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.016835 -0.014011 0.016706" rpy="0.734850 0.613905 -1.444215"/><geometry><cylinder radius="0.010591" length="0.055093"/></geometry></visual>
    <collision><origin xyz="-0.016835 -0.014011 0.016706" rpy="0.734850 0.613905 -1.444215"/><geometry><cylinder radius="0.010591" length="0.055093"/></geometry></collision>
    <inertial><origin xyz="-0.016835 -0.014011 0.016706"/><mass value="0.01000"/><inertia ixx="1.2141e-05" ixy="0" ixz="0" iyy="1.2141e-05" iyz="0" izz="1.2141e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.012347 0.007643 0.013688" rpy="0.373664 -0.742516 -1.079776"/><geometry><cylinder radius="0.009744" length="0.039911"/></geometry></visual>
    <collision><origin xyz="-0.012347 0.007643 0.013688" rpy="0.373664 -0.742516 -1.079776"/><geometry><cylinder radius="0.009744" length="0.039911"/></geometry></collision>
    <inertial><origin xyz="-0.012347 0.007643 0.013688"/><mass value="0.01000"/><inertia ixx="6.3716e-06" ixy="0" ixz="0" iyy="6.3716e-06" iyz="0" izz="6.3716e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010591"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010591"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2433e-07" ixy="0" ixz="0" iyy="2.2433e-07" iyz="0" izz="2.2433e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.036369 -0.000806 -0.007294" rpy="1.771829 0.176203 1.584345"/><geometry><box size="0.021182 0.021182 0.074203"/></geometry></visual>
    <collision><origin xyz="0.036369 -0.000806 -0.007294" rpy="1.771829 0.176203 1.584345"/><geometry><box size="0.021182 0.021182 0.074203"/></geometry></collision>
    <inertial><origin xyz="0.036369 -0.000806 -0.007294"/><mass value="0.01000"/><inertia ixx="5.5061e-06" ixy="0" ixz="0" iyy="5.5061e-06" iyz="0" izz="5.5061e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010591"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010591"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2433e-07" ixy="0" ixz="0" iyy="2.2433e-07" iyz="0" izz="2.2433e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.008915 -0.003424 -0.032075" rpy="3.087112 0.284346 2.582893"/><geometry><box size="0.021182 0.021182 0.066934"/></geometry></visual>
    <collision><origin xyz="0.008915 -0.003424 -0.032075" rpy="3.087112 0.284346 2.582893"/><geometry><box size="0.021182 0.021182 0.066934"/></geometry></collision>
    <inertial><origin xyz="0.008915 -0.003424 -0.032075"/><mass value="0.01000"/><inertia ixx="4.4801e-06" ixy="0" ixz="0" iyy="4.4801e-06" iyz="0" izz="4.4801e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010591"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010591"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2433e-07" ixy="0" ixz="0" iyy="2.2433e-07" iyz="0" izz="2.2433e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.005882 -0.002170 0.013202" rpy="-0.414190 -0.163010 1.570560"/><geometry><box size="0.021182 0.021182 0.029230"/></geometry></visual>
    <collision><origin xyz="-0.005882 -0.002170 0.013202" rpy="-0.414190 -0.163010 1.570560"/><geometry><box size="0.021182 0.021182 0.029230"/></geometry></collision>
    <inertial><origin xyz="-0.005882 -0.002170 0.013202"/><mass value="0.01000"/><inertia ixx="8.5439e-07" ixy="0" ixz="0" iyy="8.5439e-07" iyz="0" izz="8.5439e-07"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011439" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009744" length="0.022877"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011439" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009744" length="0.022877"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011439"/><mass value="0.01000"/><inertia ixx="2.0935e-06" ixy="0" ixz="0" iyy="2.0935e-06" iyz="0" izz="2.0935e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000133 -0.003969 -0.001426" rpy="1.981512 -0.561907 -0.194425"/><geometry><sphere radius="0.008896"/></geometry></visual>
    <collision><origin xyz="0.000133 -0.003969 -0.001426" rpy="1.981512 -0.561907 -0.194425"/><geometry><sphere radius="0.008896"/></geometry></collision>
    <inertial><origin xyz="0.000133 -0.003969 -0.001426"/><mass value="0.01000"/><inertia ixx="3.1657e-07" ixy="0" ixz="0" iyy="3.1657e-07" iyz="0" izz="3.1657e-07"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.003509 -0.000017 -0.002819" rpy="-2.802354 0.844570 -2.705377"/><geometry><sphere radius="0.009002"/></geometry></visual>
    <collision><origin xyz="0.003509 -0.000017 -0.002819" rpy="-2.802354 0.844570 -2.705377"/><geometry><sphere radius="0.009002"/></geometry></collision>
    <inertial><origin xyz="0.003509 -0.000017 -0.002819"/><mass value="0.00400"/><inertia ixx="1.2966e-07" ixy="0" ixz="0" iyy="1.2966e-07" iyz="0" izz="1.2966e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.569466 0.207049 -0.106377"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.426043 -0.578840 -2.720861"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.433043 -0.496313 -2.623846"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.008561 -0.046787 -0.050598" rpy="3.103598 0.000000 0.180974"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.44129" upper="0.44129" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.518037 -0.831311 -2.122548"/>
    <axis xyz="0.353249 0.341824 -0.870845"/>
    <limit lower="-1.52587" upper="0.46363" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.040713 -0.024593 -0.050598" rpy="2.945012 0.000000 -1.027395"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.23625" upper="0.23625" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.697884 0.657519 1.440051"/>
    <axis xyz="-0.103192 0.810865 0.576064"/>
    <limit lower="-1.51368" upper="0.36743" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.033670 -0.028021 0.033411" rpy="1.392780 0.190335 -0.175016"/>
    <axis xyz="-0.347406 0.649722 -0.676144"/>
    <limit lower="-1.26933" upper="0.41183" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.84055" offset="0.05298"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.027770 0.038616 -0.050598" rpy="2.957628 -0.000000 -2.518127"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.22310" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-3.031535 -1.371697 1.638286"/>
    <axis xyz="0.013338 -0.984426 0.175292"/>
    <limit lower="-1.56126" upper="0.34054" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.072737 -0.001612 -0.014588" rpy="-2.446444 0.739963 0.051165"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.019907 0.043198 -0.050598" rpy="2.936053 -0.000000 2.709774"/>
    <axis xyz="0.000000 -0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.25142" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-3.035247 -0.269641 2.576255"/>
    <axis xyz="-0.813896 0.508798 -0.280530"/>
    <limit lower="-0.25839" upper="1.56957" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.017830 -0.006848 -0.064151" rpy="3.087112 0.284346 2.582893"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f4_spread"/>
    <origin xyz="0.045610 -0.013493 -0.050598" rpy="3.044683 -0.000000 1.283162"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.42108" upper="0.42108" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.162907 0.414228 -1.570542"/>
    <axis xyz="0.000233 0.986743 0.162289"/>
    <limit lower="-0.36103" upper="1.09033" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.011765 -0.004340 0.026404" rpy="-0.414190 -0.163010 1.570560"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.77528" upper="0.01050" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.000000 0.000000 0.022877" rpy="-1.915634 -0.031592 -0.590412"/>
    <axis xyz="0.830297 -0.163495 0.532801"/>
    <limit lower="0.31494" upper="0.99342" effort="2" velocity="4"/>
    <mimic joint="f4_j2" multiplier="-0.73619" offset="0.37267"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_pad"/>
    <origin xyz="0.000267 -0.007939 -0.002851" rpy="2.111660 0.801307 -2.146653"/>
  </joint>
</robot>
