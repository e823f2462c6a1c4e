<?xml version="1.0"?>
<robot name="proc_circle_9000480">
  <link name="palm">
    <visual><origin xyz="-0.005595 -0.015892 0.011819" rpy="0.716522 -0.705092 0.301225"/><geometry><box size="0.092237 0.092237 0.041161"/></geometry></visual>
    <collision><origin xyz="-0.005595 -0.015892 0.011819" rpy="0.716522 -0.705092 0.301225"/><geometry><box size="0.092237 0.092237 0.041161"/></geometry></collision>
    <inertial><origin xyz="-0.005595 -0.015892 0.011819"/><mass value="0.30000"/><inertia ixx="2.5523e-04" ixy="0" ixz="0" iyy="2.5523e-04" iyz="0" izz="2.5523e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.628463 0.626918 -1.946731"/><geometry><sphere radius="0.007993"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.628463 0.626918 -1.946731"/><geometry><sphere radius="0.007993"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2777e-07" ixy="0" ixz="0" iyy="1.2777e-07" iyz="0" izz="1.2777e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.050757" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015986 0.015986 0.101514"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.050757" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015986 0.015986 0.101514"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.050757"/><mass value="0.01000"/><inertia ixx="1.0305e-05" ixy="0" ixz="0" iyy="1.0305e-05" iyz="0" izz="1.0305e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007993"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007993"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2777e-07" ixy="0" ixz="0" iyy="1.2777e-07" iyz="0" izz="1.2777e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.031154" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007993" length="0.062308"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031154" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007993" length="0.062308"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031154"/><mass value="0.01000"/><inertia ixx="1.5529e-05" ixy="0" ixz="0" iyy="1.5529e-05" iyz="0" izz="1.5529e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.015997" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007353" length="0.031993"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015997" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007353" length="0.031993"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015997"/><mass value="0.01000"/><inertia ixx="4.0943e-06" ixy="0" ixz="0" iyy="4.0943e-06" iyz="0" izz="4.0943e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007993"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007993"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2777e-07" ixy="0" ixz="0" iyy="1.2777e-07" iyz="0" izz="1.2777e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.028303 0.001320 0.009760" rpy="-0.812380 -1.077489 -2.219609"/><geometry><cylinder radius="0.007993" length="0.059934"/></geometry></visual>
    <collision><origin xyz="0.028303 0.001320 0.009760" rpy="-0.812380 -1.077489 -2.219609"/><geometry><cylinder radius="0.007993" length="0.059934"/></geometry></collision>
    <inertial><origin xyz="0.028303 0.001320 0.009760"/><mass value="0.01000"/><inertia ixx="1.4368e-05" ixy="0" ixz="0" iyy="1.4368e-05" iyz="0" izz="1.4368e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.004280 0.006255 -0.012671" rpy="-3.076077 -0.535427 0.842794"/><geometry><cylinder radius="0.007353" length="0.029530"/></geometry></visual>
    <collision><origin xyz="0.004280 0.006255 -0.012671" rpy="-3.076077 -0.535427 0.842794"/><geometry><cylinder radius="0.007353" length="0.029530"/></geometry></collision>
    <inertial><origin xyz="0.004280 0.006255 -0.012671"/><mass value="0.01000"/><inertia ixx="3.4880e-06" ixy="0" ixz="0" iyy="3.4880e-06" iyz="0" izz="3.4880e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007993"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007993"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2777e-07" ixy="0" ixz="0" iyy="1.2777e-07" iyz="0" izz="1.2777e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.051133" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007993" length="0.102265"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.051133" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007993" length="0.102265"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.051133"/><mass value="0.01000"/><inertia ixx="4.1833e-05" ixy="0" ixz="0" iyy="4.1833e-05" iyz="0" izz="4.1833e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.001471 -0.001031 0.002883" rpy="-0.547504 -0.109645 -2.359885"/><geometry><sphere radius="0.006794"/></geometry></visual>
    <collision><origin xyz="0.001471 -0.001031 0.002883" rpy="-0.547504 -0.109645 -2.359885"/><geometry><sphere radius="0.006794"/></geometry></collision>
    <inertial><origin xyz="0.001471 -0.001031 0.002883"/><mass value="0.00400"/><inertia ixx="7.3852e-08" ixy="0" ixz="0" iyy="7.3852e-08" iyz="0" izz="7.3852e-08"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.002318 -0.059498 0.010169" rpy="0.064079 0.206583 -0.883754"/>
    <axis xyz="-0.372614 0.657264 -0.655105"/>
    <limit lower="-0.39939" upper="0.39939" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.628463 0.626918 -1.946731"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.30235" upper="1.01410" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.101514" rpy="1.990085 -0.220967 -1.615175"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.012690 -0.035758 0.047002" rpy="0.667912 0.653072 -0.905025"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.22272" upper="0.22272" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.12616" upper="0.43280" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.062308" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.51023" upper="-0.01192" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.031993" rpy="0.448148 0.103795 2.806486"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.021957 -0.019166 0.052909" rpy="0.636944 -0.374262 -0.059381"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.30474" upper="0.30474" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.134420 -1.235919 2.627262"/>
    <axis xyz="0.286133 0.377319 -0.880772"/>
    <limit lower="-1.24206" upper="0.26221" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.056605 0.002640 0.019520" rpy="1.368612 -0.341326 -1.319772"/>
    <axis xyz="0.572260 0.642032 0.510209"/>
    <limit lower="-0.07529" upper="1.01163" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.65608" offset="0.14674"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.008560 0.012509 -0.025343" rpy="-3.076077 -0.535427 0.842794"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.042138 -0.040916 0.014110" rpy="-0.870337 -0.729649 2.124946"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.46098" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.45087" upper="0.31670" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="0.000000 -0.000000 0.102265" rpy="-0.343565 -0.447860 2.469686"/>
  </joint>
</robot>
