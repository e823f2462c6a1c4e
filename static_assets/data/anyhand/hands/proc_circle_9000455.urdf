<?xml version="1.0"?>
<robot name="proc_circle_9000455">
  <link name="palm">
    <visual><origin xyz="0.007409 -0.012733 -0.002630" rpy="1.900438 -0.996770 0.247254"/><geometry><cylinder radius="0.045952" length="0.029929"/></geometry></visual>
    <collision><origin xyz="0.007409 -0.012733 -0.002630" rpy="1.900438 -0.996770 0.247254"/><geometry><cylinder radius="0.045952" length="0.029929"/></geometry></collision>
    <inertial><origin xyz="0.007409 -0.012733 -0.002630"/><mass value="0.30000"/><inertia ixx="2.5339e-04" ixy="0" ixz="0" iyy="2.5339e-04" iyz="0" izz="2.5339e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.017818" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009068" length="0.035636"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.017818" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009068" length="0.035636"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.017818"/><mass value="0.01000"/><inertia ixx="5.0798e-06" ixy="0" ixz="0" iyy="5.0798e-06" iyz="0" izz="5.0798e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014674" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008343" length="0.029348"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014674" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008343" length="0.029348"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014674"/><mass value="0.01000"/><inertia ixx="3.4453e-06" ixy="0" ixz="0" iyy="3.4453e-06" iyz="0" izz="3.4453e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011088" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.015234 0.015234 0.022176"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011088" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.015234 0.015234 0.022176"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011088"/><mass value="0.01000"/><inertia ixx="4.9176e-07" ixy="0" ixz="0" iyy="4.9176e-07" iyz="0" izz="4.9176e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.003134 -0.006137 -0.006596" rpy="2.647721 -0.667522 -0.382742"/><geometry><cylinder radius="0.006892" length="0.019078"/></geometry></visual>
    <collision><origin xyz="0.003134 -0.006137 -0.006596" rpy="2.647721 -0.667522 -0.382742"/><geometry><cylinder radius="0.006892" length="0.019078"/></geometry></collision>
    <inertial><origin xyz="0.003134 -0.006137 -0.006596"/><mass value="0.01000"/><inertia ixx="1.4559e-06" ixy="0" ixz="0" iyy="1.4559e-06" iyz="0" izz="1.4559e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.022892" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018136 0.018136 0.045784"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022892" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018136 0.018136 0.045784"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022892"/><mass value="0.01000"/><inertia ixx="2.0962e-06" ixy="0" ixz="0" iyy="2.0962e-06" iyz="0" izz="2.0962e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.004354 -0.000335 0.014305" rpy="-0.267712 0.128550 -1.210325"/><geometry><cylinder radius="0.008343" length="0.029913"/></geometry></visual>
    <collision><origin xyz="0.004354 -0.000335 0.014305" rpy="-0.267712 0.128550 -1.210325"/><geometry><cylinder radius="0.008343" length="0.029913"/></geometry></collision>
    <inertial><origin xyz="0.004354 -0.000335 0.014305"/><mass value="0.01000"/><inertia ixx="3.5790e-06" ixy="0" ixz="0" iyy="3.5790e-06" iyz="0" izz="3.5790e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.008823 0.007146 -0.020308" rpy="-2.668611 0.197816 -1.256743"/><geometry><box size="0.018136 0.018136 0.046533"/></geometry></visual>
    <collision><origin xyz="0.008823 0.007146 -0.020308" rpy="-2.668611 0.197816 -1.256743"/><geometry><box size="0.018136 0.018136 0.046533"/></geometry></collision>
    <inertial><origin xyz="0.008823 0.007146 -0.020308"/><mass value="0.01000"/><inertia ixx="2.1653e-06" ixy="0" ixz="0" iyy="2.1653e-06" iyz="0" izz="2.1653e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014600" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008343" length="0.029201"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014600" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008343" length="0.029201"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014600"/><mass value="0.01000"/><inertia ixx="3.4107e-06" ixy="0" ixz="0" iyy="3.4107e-06" iyz="0" izz="3.4107e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003854" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007708"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003854" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007708"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003854"/><mass value="0.00400"/><inertia ixx="9.5055e-08" ixy="0" ixz="0" iyy="9.5055e-08" iyz="0" izz="9.5055e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.008076 0.015430 0.034999" rpy="0.296198 -0.359582 -2.767448"/><geometry><cylinder radius="0.009068" length="0.078185"/></geometry></visual>
    <collision><origin xyz="0.008076 0.015430 0.034999" rpy="0.296198 -0.359582 -2.767448"/><geometry><cylinder radius="0.009068" length="0.078185"/></geometry></collision>
    <inertial><origin xyz="0.008076 0.015430 0.034999"/><mass value="0.01000"/><inertia ixx="2.4452e-05" ixy="0" ixz="0" iyy="2.4452e-05" iyz="0" izz="2.4452e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="-0.014213 -0.015329 -0.009491" rpy="2.606755 -1.069553 -1.724341"/><geometry><cylinder radius="0.009068" length="0.045916"/></geometry></visual>
    <collision><origin xyz="-0.014213 -0.015329 -0.009491" rpy="2.606755 -1.069553 -1.724341"/><geometry><cylinder radius="0.009068" length="0.045916"/></geometry></collision>
    <inertial><origin xyz="-0.014213 -0.015329 -0.009491"/><mass value="0.01000"/><inertia ixx="8.4331e-06" ixy="0" ixz="0" iyy="8.4331e-06" iyz="0" izz="8.4331e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.005533 0.007849 -0.010241" rpy="-2.530991 -0.472684 -0.037301"/><geometry><box size="0.016685 0.016685 0.028079"/></geometry></visual>
    <collision><origin xyz="0.005533 0.007849 -0.010241" rpy="-2.530991 -0.472684 -0.037301"/><geometry><box size="0.016685 0.016685 0.028079"/></geometry></collision>
    <inertial><origin xyz="0.005533 0.007849 -0.010241"/><mass value="0.01000"/><inertia ixx="7.8841e-07" ixy="0" ixz="0" iyy="7.8841e-07" iyz="0" izz="7.8841e-07"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.002921 0.000577 -0.002446" rpy="2.617231 0.747645 2.631760"/><geometry><sphere radius="0.007708"/></geometry></visual>
    <collision><origin xyz="0.002921 0.000577 -0.002446" rpy="2.617231 0.747645 2.631760"/><geometry><sphere radius="0.007708"/></geometry></collision>
    <inertial><origin xyz="0.002921 0.000577 -0.002446"/><mass value="0.00400"/><inertia ixx="9.5055e-08" ixy="0" ixz="0" iyy="9.5055e-08" iyz="0" izz="9.5055e-08"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.364448 0.539585 0.634145"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.026187 -0.016373 -0.040997" rpy="2.888919 -0.000000 1.012021"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18862" upper="0.59783" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.035636" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04592" upper="0.57359" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.029348" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.78704" upper="0.06644" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.022176" rpy="-2.392295 -0.334813 -0.689813"/>
    <axis xyz="0.728533 -0.293305 0.619042"/>
    <limit lower="0.08798" upper="0.68798" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.006269 -0.012273 -0.013193" rpy="2.647721 -0.667522 -0.382742"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.010993 -0.028861 -0.040997" rpy="3.135432 0.000000 -0.363908"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.59783" upper="0.18862" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.045784" rpy="-0.023398 -0.295409 1.196473"/>
    <axis xyz="-0.349805 0.928010 0.128197"/>
    <limit lower="-1.41612" upper="0.06610" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="-0.030843 -0.001595 -0.040997" rpy="-0.425084 0.596213 -0.323094"/>
    <axis xyz="0.302892 -0.932541 -0.196528"/>
    <limit lower="-0.18862" upper="0.59783" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.017646 0.014291 -0.040617" rpy="-2.668611 0.197816 -1.256743"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.05522" upper="1.16261" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="-0.000000 0.000000 0.029201" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="-0.011351 0.028722 -0.040997" rpy="-2.499938 0.088306 0.882352"/>
    <axis xyz="-0.871289 -0.342102 0.351883"/>
    <limit lower="-0.18862" upper="0.59783" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.016153 0.030860 0.069998" rpy="2.186674 -0.110977 -1.982731"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="finger_mount"/><child link="f4_l1"/>
    <origin xyz="0.022440 0.021220 -0.040997" rpy="1.043568 -0.397639 -2.304333"/>
    <axis xyz="0.073491 0.474863 -0.876986"/>
    <limit lower="-1.09479" upper="0.17430" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.028427 -0.030657 -0.018982" rpy="-0.677378 -0.739268 -2.294765"/>
    <axis xyz="-0.889730 0.033203 -0.455277"/>
    <limit lower="-1.41365" upper="0.22514" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="1.21252" offset="-0.03620"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_pad"/>
    <origin xyz="0.011067 0.015697 -0.020482" rpy="-1.652003 1.139333 2.187365"/>
  </joint>
</robot>
