<?xml version="1.0"?>
<robot name="proc_opposed_9000341">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020355" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.071329 0.071904 0.040709"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020355" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.071329 0.071904 0.040709"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020355"/><mass value="0.30000"/><inertia ixx="1.5511e-04" ixy="0" ixz="0" iyy="1.5511e-04" iyz="0" izz="1.5511e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.015410 -0.012066 -0.018569" rpy="2.329923 -0.000440 0.906109"/><geometry><box size="0.015579 0.015579 0.053958"/></geometry></visual>
    <collision><origin xyz="0.015410 -0.012066 -0.018569" rpy="2.329923 -0.000440 0.906109"/><geometry><box size="0.015579 0.015579 0.053958"/></geometry></collision>
    <inertial><origin xyz="0.015410 -0.012066 -0.018569"/><mass value="0.01000"/><inertia ixx="2.9115e-06" ixy="0" ixz="0" iyy="2.9115e-06" iyz="0" izz="2.9115e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.010497" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014332 0.014332 0.020994"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010497" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014332 0.014332 0.020994"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010497"/><mass value="0.01000"/><inertia ixx="4.4075e-07" ixy="0" ixz="0" iyy="4.4075e-07" iyz="0" izz="4.4075e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.018590 -0.003266 0.031247" rpy="-0.516376 0.177491 2.046225"/><geometry><box size="0.015579 0.015579 0.073010"/></geometry></visual>
    <collision><origin xyz="-0.018590 -0.003266 0.031247" rpy="-0.516376 0.177491 2.046225"/><geometry><box size="0.015579 0.015579 0.073010"/></geometry></collision>
    <inertial><origin xyz="-0.018590 -0.003266 0.031247"/><mass value="0.01000"/><inertia ixx="5.3305e-06" ixy="0" ixz="0" iyy="5.3305e-06" iyz="0" izz="5.3305e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.011839" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014332 0.014332 0.023677"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011839" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014332 0.014332 0.023677"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011839"/><mass value="0.01000"/><inertia ixx="5.6062e-07" ixy="0" ixz="0" iyy="5.6062e-07" iyz="0" izz="5.6062e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.007476 0.022627 -0.017851" rpy="2.993508 -0.919551 2.075306"/><geometry><box size="0.015579 0.015579 0.059549"/></geometry></visual>
    <collision><origin xyz="-0.007476 0.022627 -0.017851" rpy="2.993508 -0.919551 2.075306"/><geometry><box size="0.015579 0.015579 0.059549"/></geometry></collision>
    <inertial><origin xyz="-0.007476 0.022627 -0.017851"/><mass value="0.01000"/><inertia ixx="3.5461e-06" ixy="0" ixz="0" iyy="3.5461e-06" iyz="0" izz="3.5461e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.019054 -0.007172 0.011210" rpy="0.664493 -0.911341 2.000637"/><geometry><cylinder radius="0.007166" length="0.046483"/></geometry></visual>
    <collision><origin xyz="0.019054 -0.007172 0.011210" rpy="0.664493 -0.911341 2.000637"/><geometry><cylinder radius="0.007166" length="0.046483"/></geometry></collision>
    <inertial><origin xyz="0.019054 -0.007172 0.011210"/><mass value="0.01000"/><inertia ixx="8.6428e-06" ixy="0" ixz="0" iyy="8.6428e-06" iyz="0" izz="8.6428e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.034448" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015579 0.015579 0.068897"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034448" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015579 0.015579 0.068897"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034448"/><mass value="0.01000"/><inertia ixx="4.7468e-06" ixy="0" ixz="0" iyy="4.7468e-06" iyz="0" izz="4.7468e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.003123 -0.011701 -0.010015" rpy="2.647415 0.761389 1.168622"/><geometry><box size="0.014332 0.014332 0.031429"/></geometry></visual>
    <collision><origin xyz="0.003123 -0.011701 -0.010015" rpy="2.647415 0.761389 1.168622"/><geometry><box size="0.014332 0.014332 0.031429"/></geometry></collision>
    <inertial><origin xyz="0.003123 -0.011701 -0.010015"/><mass value="0.01000"/><inertia ixx="9.8781e-07" ixy="0" ixz="0" iyy="9.8781e-07" iyz="0" izz="9.8781e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.019456 -0.012565 -0.002320" rpy="1.972090 1.312783 1.386704"/><geometry><cylinder radius="0.007789" length="0.046552"/></geometry></visual>
    <collision><origin xyz="0.019456 -0.012565 -0.002320" rpy="1.972090 1.312783 1.386704"/><geometry><cylinder radius="0.007789" length="0.046552"/></geometry></collision>
    <inertial><origin xyz="0.019456 -0.012565 -0.002320"/><mass value="0.01000"/><inertia ixx="8.6683e-06" ixy="0" ixz="0" iyy="8.6683e-06" iyz="0" izz="8.6683e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.001878 0.010398 -0.015270" rpy="-2.828385 0.526902 -1.177255"/><geometry><box size="0.014332 0.014332 0.037138"/></geometry></visual>
    <collision><origin xyz="0.001878 0.010398 -0.015270" rpy="-2.828385 0.526902 -1.177255"/><geometry><box size="0.014332 0.014332 0.037138"/></geometry></collision>
    <inertial><origin xyz="0.001878 0.010398 -0.015270"/><mass value="0.01000"/><inertia ixx="1.3793e-06" ixy="0" ixz="0" iyy="1.3793e-06" iyz="0" izz="1.3793e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.007460 0.005849 -0.002008" rpy="1.926257 -0.933073 1.945803"/><geometry><box size="0.013086 0.013086 0.019380"/></geometry></visual>
    <collision><origin xyz="0.007460 0.005849 -0.002008" rpy="1.926257 -0.933073 1.945803"/><geometry><box size="0.013086 0.013086 0.019380"/></geometry></collision>
    <inertial><origin xyz="0.007460 0.005849 -0.002008"/><mass value="0.01000"/><inertia ixx="3.7558e-07" ixy="0" ixz="0" iyy="3.7558e-07" iyz="0" izz="3.7558e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.023875 0.024163 0.050498" rpy="-2.703066 -0.497052 0.792977"/>
    <axis xyz="0.616813 0.787110 0.000440"/>
    <limit lower="-0.34340" upper="1.00324" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.030820 -0.024131 -0.037139" rpy="2.329923 -0.000440 0.906109"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69033" upper="0.22492" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.60540" offset="-0.03297"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.020994" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.024163 0.050498" rpy="-0.003261 0.378978 -2.077090"/>
    <axis xyz="-0.450529 0.875129 -0.176561"/>
    <limit lower="-0.21582" upper="1.06880" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.037181 -0.006533 0.062493" rpy="-0.516376 0.177491 2.046225"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80844" upper="0.30996" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.79276" offset="0.08886"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.023677" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.023875 0.024163 0.050498" rpy="2.320390 0.482480 1.907917"/>
    <axis xyz="0.293013 -0.530654 -0.795330"/>
    <limit lower="-1.14823" upper="0.43862" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.014951 0.045254 -0.035702" rpy="0.982159 0.833712 2.686953"/>
    <axis xyz="0.255322 -0.556952 -0.790326"/>
    <limit lower="-1.42709" upper="0.12067" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.91234" offset="-0.32951"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.038109 -0.014344 0.022420" rpy="2.262171 0.346984 -0.379807"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.023875 -0.024163 0.050498" rpy="-0.012723 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17644" upper="0.99112" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.068897" rpy="-2.278698 -0.200053 1.277503"/>
    <axis xyz="-0.283340 -0.666122 0.689928"/>
    <limit lower="-1.22690" upper="-0.06349" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.006246 -0.023402 -0.020029" rpy="2.647415 0.761389 1.168622"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.023875 -0.024163 0.050498" rpy="-1.768560 -0.875500 -1.643773"/>
    <axis xyz="0.046708 0.250849 -0.966899"/>
    <limit lower="-0.39702" upper="1.14878" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.038911 -0.025129 -0.004640" rpy="0.919981 0.583435 -2.088547"/>
    <axis xyz="-0.331452 0.798294 0.502858"/>
    <limit lower="-1.04754" upper="0.09628" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.67526" offset="-0.22181"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.003755 0.020797 -0.030540" rpy="-2.121748 0.752106 2.438349"/>
    <axis xyz="0.218071 -0.553993 -0.803453"/>
    <limit lower="-0.70652" upper="0.35740" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.62358" offset="0.05983"/>
  </joint>
</robot>
