<?xml version="1.0"?>
<robot name="proc_circle_9000072">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.057515" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018395" length="0.115030"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.057515" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018395" length="0.115030"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.057515"/><mass value="0.50000"/><inertia ixx="2.6464e-03" ixy="0" ixz="0" iyy="2.6464e-03" iyz="0" izz="2.6464e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.013199" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045057" length="0.026399"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013199" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045057" length="0.026399"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013199"/><mass value="0.30000"/><inertia ixx="2.4361e-04" ixy="0" ixz="0" iyy="2.4361e-04" iyz="0" izz="2.4361e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010501"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010501"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2053e-07" ixy="0" ixz="0" iyy="2.2053e-07" iyz="0" izz="2.2053e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014644" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.021002 0.021002 0.029288"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014644" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.021002 0.021002 0.029288"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014644"/><mass value="0.01000"/><inertia ixx="8.5780e-07" ixy="0" ixz="0" iyy="8.5780e-07" iyz="0" izz="8.5780e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.011263" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009661" length="0.022526"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011263" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009661" length="0.022526"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011263"/><mass value="0.01000"/><inertia ixx="2.0296e-06" ixy="0" ixz="0" iyy="2.0296e-06" iyz="0" izz="2.0296e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.001237 -0.006214 0.001014" rpy="-1.399522 0.384858 3.009936"/><geometry><cylinder radius="0.008821" length="0.012833"/></geometry></visual>
    <collision><origin xyz="-0.001237 -0.006214 0.001014" rpy="-1.399522 0.384858 3.009936"/><geometry><cylinder radius="0.008821" length="0.012833"/></geometry></collision>
    <inertial><origin xyz="-0.001237 -0.006214 0.001014"/><mass value="0.01000"/><inertia ixx="6.5872e-07" ixy="0" ixz="0" iyy="6.5872e-07" iyz="0" izz="6.5872e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.001712 -0.001064 0.002647" rpy="0.629706 -0.177118 -0.777398"/><geometry><cylinder radius="0.007981" length="0.006655"/></geometry></visual>
    <collision><origin xyz="-0.001712 -0.001064 0.002647" rpy="0.629706 -0.177118 -0.777398"/><geometry><cylinder radius="0.007981" length="0.006655"/></geometry></collision>
    <inertial><origin xyz="-0.001712 -0.001064 0.002647"/><mass value="0.01000"/><inertia ixx="2.5476e-07" ixy="0" ixz="0" iyy="2.5476e-07" iyz="0" izz="2.5476e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004463" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008926"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004463" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008926"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004463"/><mass value="0.00400"/><inertia ixx="1.2747e-07" ixy="0" ixz="0" iyy="1.2747e-07" iyz="0" izz="1.2747e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.522994 -0.973444 -2.119075"/><geometry><sphere radius="0.010501"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.522994 -0.973444 -2.119075"/><geometry><sphere radius="0.010501"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2053e-07" ixy="0" ixz="0" iyy="2.2053e-07" iyz="0" izz="2.2053e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.020340" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010501" length="0.040680"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.020340" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010501" length="0.040680"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.020340"/><mass value="0.01000"/><inertia ixx="6.6194e-06" ixy="0" ixz="0" iyy="6.6194e-06" iyz="0" izz="6.6194e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.019775" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009661" length="0.039551"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019775" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009661" length="0.039551"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019775"/><mass value="0.01000"/><inertia ixx="6.2570e-06" ixy="0" ixz="0" iyy="6.2570e-06" iyz="0" izz="6.2570e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007486" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017641 0.017641 0.014971"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007486" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017641 0.017641 0.014971"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007486"/><mass value="0.01000"/><inertia ixx="3.1121e-07" ixy="0" ixz="0" iyy="3.1121e-07" iyz="0" izz="3.1121e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="2.802664 0.848314 -0.920470"/><geometry><sphere radius="0.010501"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="2.802664 0.848314 -0.920470"/><geometry><sphere radius="0.010501"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2053e-07" ixy="0" ixz="0" iyy="2.2053e-07" iyz="0" izz="2.2053e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.026267 -0.004788 -0.000606" rpy="-1.602559 0.774112 -1.773292"/><geometry><cylinder radius="0.010501" length="0.053414"/></geometry></visual>
    <collision><origin xyz="0.026267 -0.004788 -0.000606" rpy="-1.602559 0.774112 -1.773292"/><geometry><cylinder radius="0.010501" length="0.053414"/></geometry></collision>
    <inertial><origin xyz="0.026267 -0.004788 -0.000606"/><mass value="0.01000"/><inertia ixx="1.1412e-05" ixy="0" ixz="0" iyy="1.1412e-05" iyz="0" izz="1.1412e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018115" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.018115"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018115" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.018115"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018115"/><mass value="0.01000"/><inertia ixx="1.3126e-06" ixy="0" ixz="0" iyy="1.3126e-06" iyz="0" izz="1.3126e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010501"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010501"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.2053e-07" ixy="0" ixz="0" iyy="2.2053e-07" iyz="0" izz="2.2053e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.001000 -0.012181 -0.003820" rpy="-1.931067 -0.561988 -3.025394"/><geometry><cylinder radius="0.010501" length="0.025609"/></geometry></visual>
    <collision><origin xyz="-0.001000 -0.012181 -0.003820" rpy="-1.931067 -0.561988 -3.025394"/><geometry><cylinder radius="0.010501" length="0.025609"/></geometry></collision>
    <inertial><origin xyz="-0.001000 -0.012181 -0.003820"/><mass value="0.01000"/><inertia ixx="2.6234e-06" ixy="0" ixz="0" iyy="2.6234e-06" iyz="0" izz="2.6234e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011963" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009661" length="0.023926"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011963" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009661" length="0.023926"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011963"/><mass value="0.01000"/><inertia ixx="2.2897e-06" ixy="0" ixz="0" iyy="2.2897e-06" iyz="0" izz="2.2897e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009841" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008821" length="0.019682"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009841" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008821" length="0.019682"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009841"/><mass value="0.01000"/><inertia ixx="1.5495e-06" ixy="0" ixz="0" iyy="1.5495e-06" iyz="0" izz="1.5495e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.003671 -0.006220 0.004496" rpy="0.967323 -0.372961 0.779303"/><geometry><cylinder radius="0.007981" length="0.017015"/></geometry></visual>
    <collision><origin xyz="0.003671 -0.006220 0.004496" rpy="0.967323 -0.372961 0.779303"/><geometry><cylinder radius="0.007981" length="0.017015"/></geometry></collision>
    <inertial><origin xyz="0.003671 -0.006220 0.004496"/><mass value="0.01000"/><inertia ixx="1.1581e-06" ixy="0" ixz="0" iyy="1.1581e-06" iyz="0" izz="1.1581e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.001059 -0.028536 0.038900" rpy="-0.136170 -0.000000 -3.104503"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.48207" upper="0.48207" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.21481" upper="0.72517" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.029288" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72497" upper="-0.05558" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.022526" rpy="-1.409102 0.194004 2.783015"/>
    <axis xyz="0.918830 -0.121674 0.375428"/>
    <limit lower="-0.79117" upper="0.11372" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.002474 -0.012428 0.002027" rpy="-2.456620 0.918810 2.238481"/>
    <axis xyz="0.701591 -0.690454 0.176193"/>
    <limit lower="0.17737" upper="1.18760" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-1.00591" offset="0.34176"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.003424 -0.002129 0.005294" rpy="0.629706 -0.177118 -0.777398"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.028114 -0.005005 0.038900" rpy="-2.005027 -0.290389 2.654457"/>
    <axis xyz="-0.143797 0.877126 0.458228"/>
    <limit lower="-0.42490" upper="0.42490" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.522994 -0.973444 -2.119075"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.37180" upper="1.16175" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.040680" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.12289" upper="0.45485" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.96361" offset="0.04658"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.039551" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.50202" upper="0.04802" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.94555" offset="-0.35353"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.014971" rpy="0.799505 -0.738258 -1.044718"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.000117 0.028556 0.038900" rpy="2.596406 0.743994 -0.991355"/>
    <axis xyz="-0.692961 0.361786 -0.623632"/>
    <limit lower="-0.21208" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="1.120510 0.502289 2.734153"/>
    <axis xyz="0.143805 0.700432 0.699081"/>
    <limit lower="-1.16891" upper="0.29347" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.052535 -0.009575 -0.001213" rpy="-1.602559 0.774112 -1.773292"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.15598" upper="1.10517" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.036230" rpy="-2.173130 -0.942540 -2.101397"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.028352 0.003408 0.038900" rpy="-0.117322 -0.000000 1.451173"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.49267" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.874673 0.078169 -2.573755"/>
    <axis xyz="-0.840491 -0.098106 0.532869"/>
    <limit lower="-0.41752" upper="0.79470" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.002000 -0.024362 -0.007640" rpy="-1.931067 -0.561988 -3.025394"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01935" upper="0.61935" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 -0.000000 0.023926" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76665" upper="0.11967" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.000000 0.000000 0.019682" rpy="-0.944868 -0.446203 -0.746014"/>
    <axis xyz="0.662496 0.654469 0.364375"/>
    <limit lower="0.02984" upper="0.67085" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.007343 -0.012440 0.008992" rpy="0.967323 -0.372961 0.779303"/>
  </joint>
</robot>
