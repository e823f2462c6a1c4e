<?xml version="1.0"?>
<robot name="proc_opposed_9000243">
  <link name="palm">
    <visual><origin xyz="0.011926 -0.004889 -0.014562" rpy="2.433438 -0.168399 0.988467"/><geometry><box size="0.050454 0.093686 0.038894"/></geometry></visual>
    <collision><origin xyz="0.011926 -0.004889 -0.014562" rpy="2.433438 -0.168399 0.988467"/><geometry><box size="0.050454 0.093686 0.038894"/></geometry></collision>
    <inertial><origin xyz="0.011926 -0.004889 -0.014562"/><mass value="0.30000"/><inertia ixx="2.6331e-04" ixy="0" ixz="0" iyy="2.6331e-04" iyz="0" izz="2.6331e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.008588 0.010188 -0.018730" rpy="-2.583598 -0.281821 -0.281208"/><geometry><cylinder radius="0.009537" length="0.045972"/></geometry></visual>
    <collision><origin xyz="0.008588 0.010188 -0.018730" rpy="-2.583598 -0.281821 -0.281208"/><geometry><cylinder radius="0.009537" length="0.045972"/></geometry></collision>
    <inertial><origin xyz="0.008588 0.010188 -0.018730"/><mass value="0.01000"/><inertia ixx="8.4538e-06" ixy="0" ixz="0" iyy="8.4538e-06" iyz="0" izz="8.4538e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.013687 -0.011073 -0.002673" rpy="-1.773722 0.730382 -2.387449"/><geometry><cylinder radius="0.008774" length="0.035614"/></geometry></visual>
    <collision><origin xyz="0.013687 -0.011073 -0.002673" rpy="-1.773722 0.730382 -2.387449"/><geometry><cylinder radius="0.008774" length="0.035614"/></geometry></collision>
    <inertial><origin xyz="0.013687 -0.011073 -0.002673"/><mass value="0.01000"/><inertia ixx="5.0734e-06" ixy="0" ixz="0" iyy="5.0734e-06" iyz="0" izz="5.0734e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.009690 -0.018967 -0.021934" rpy="2.949581 0.751228 1.765618"/><geometry><box size="0.019074 0.019074 0.061146"/></geometry></visual>
    <collision><origin xyz="0.009690 -0.018967 -0.021934" rpy="2.949581 0.751228 1.765618"/><geometry><box size="0.019074 0.019074 0.061146"/></geometry></collision>
    <inertial><origin xyz="0.009690 -0.018967 -0.021934"/><mass value="0.01000"/><inertia ixx="3.7389e-06" ixy="0" ixz="0" iyy="3.7389e-06" iyz="0" izz="3.7389e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.016463" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017548 0.017548 0.032925"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016463" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017548 0.017548 0.032925"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016463"/><mass value="0.01000"/><inertia ixx="1.0841e-06" ixy="0" ixz="0" iyy="1.0841e-06" iyz="0" izz="1.0841e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.054324" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019074 0.019074 0.108648"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.054324" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019074 0.019074 0.108648"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.054324"/><mass value="0.01000"/><inertia ixx="1.1804e-05" ixy="0" ixz="0" iyy="1.1804e-05" iyz="0" izz="1.1804e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.027897" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019074 0.019074 0.055795"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027897" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019074 0.019074 0.055795"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027897"/><mass value="0.01000"/><inertia ixx="3.1131e-06" ixy="0" ixz="0" iyy="3.1131e-06" iyz="0" izz="3.1131e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.013460 0.009200 0.002574" rpy="-1.403057 0.365173 -0.910826"/><geometry><box size="0.017548 0.017548 0.033011"/></geometry></visual>
    <collision><origin xyz="0.013460 0.009200 0.002574" rpy="-1.403057 0.365173 -0.910826"/><geometry><box size="0.017548 0.017548 0.033011"/></geometry></collision>
    <inertial><origin xyz="0.013460 0.009200 0.002574"/><mass value="0.01000"/><inertia ixx="1.0898e-06" ixy="0" ixz="0" iyy="1.0898e-06" iyz="0" izz="1.0898e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.220195 0.696104 2.416714"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.033306 0.011690 -0.050431" rpy="-0.629825 0.392245 -1.519156"/>
    <axis xyz="0.922821 -0.266568 0.278105"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.017175 0.020376 -0.037461" rpy="0.200641 1.251196 2.468543"/>
    <axis xyz="-0.542941 -0.510020 -0.667154"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.033306 -0.011690 -0.050431" rpy="0.721745 0.266422 2.994401"/>
    <axis xyz="-0.141487 0.717025 -0.682537"/>
    <limit lower="-0.34577" upper="1.15611" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.019379 -0.037934 -0.043868" rpy="2.949581 0.751228 1.765618"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01944" upper="1.27230" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.79350" offset="0.30493"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.032925" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.033306 0.011690 -0.050431" rpy="3.113568 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.16996" upper="0.44075" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.108648" rpy="2.578194 -0.460029 -2.270033"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.033306 -0.011690 -0.050431" rpy="3.101914 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.44963" upper="0.28406" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.055795" rpy="1.297993 -0.953551 -0.145600"/>
    <axis xyz="0.572667 -0.737919 -0.357111"/>
    <limit lower="-0.32249" upper="0.83812" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.61177" offset="-0.09872"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.026920 0.018400 0.005148" rpy="-1.288028 0.637547 0.436412"/>
  </joint>
</robot>
