<?xml version="1.0"?>
<robot name="proc_row_9000342">
  <link name="palm">
    <visual><origin xyz="-0.018134 -0.029963 0.002530" rpy="-1.357179 -1.224007 2.396096"/><geometry><box size="0.071528 0.023038 0.070230"/></geometry></visual>
    <collision><origin xyz="-0.018134 -0.029963 0.002530" rpy="-1.357179 -1.224007 2.396096"/><geometry><box size="0.071528 0.023038 0.070230"/></geometry></collision>
    <inertial><origin xyz="-0.018134 -0.029963 0.002530"/><mass value="0.30000"/><inertia ixx="1.5349e-04" ixy="0" ixz="0" iyy="1.5349e-04" iyz="0" izz="1.5349e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.016563" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007395" length="0.033126"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016563" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007395" length="0.033126"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016563"/><mass value="0.01000"/><inertia ixx="4.3894e-06" ixy="0" ixz="0" iyy="4.3894e-06" iyz="0" izz="4.3894e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.005033 0.007882 -0.003300" rpy="-2.144934 0.911311 0.095732"/><geometry><box size="0.013607 0.013607 0.019835"/></geometry></visual>
    <collision><origin xyz="-0.005033 0.007882 -0.003300" rpy="-2.144934 0.911311 0.095732"/><geometry><box size="0.013607 0.013607 0.019835"/></geometry></collision>
    <inertial><origin xyz="-0.005033 0.007882 -0.003300"/><mass value="0.01000"/><inertia ixx="3.9341e-07" ixy="0" ixz="0" iyy="3.9341e-07" iyz="0" izz="3.9341e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007919" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012424 0.012424 0.015838"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007919" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012424 0.012424 0.015838"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007919"/><mass value="0.01000"/><inertia ixx="2.5084e-07" ixy="0" ixz="0" iyy="2.5084e-07" iyz="0" izz="2.5084e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.027234 -0.007041 0.008969" rpy="-1.121046 -0.797167 1.491255"/><geometry><box size="0.013446 0.013446 0.059049"/></geometry></visual>
    <collision><origin xyz="-0.027234 -0.007041 0.008969" rpy="-1.121046 -0.797167 1.491255"/><geometry><box size="0.013446 0.013446 0.059049"/></geometry></collision>
    <inertial><origin xyz="-0.027234 -0.007041 0.008969"/><mass value="0.01000"/><inertia ixx="3.4867e-06" ixy="0" ixz="0" iyy="3.4867e-06" iyz="0" izz="3.4867e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000417 0.010756 -0.007706" rpy="-2.222071 0.282875 -0.170868"/><geometry><box size="0.012370 0.012370 0.026475"/></geometry></visual>
    <collision><origin xyz="-0.000417 0.010756 -0.007706" rpy="-2.222071 0.282875 -0.170868"/><geometry><box size="0.012370 0.012370 0.026475"/></geometry></collision>
    <inertial><origin xyz="-0.000417 0.010756 -0.007706"/><mass value="0.01000"/><inertia ixx="7.0093e-07" ixy="0" ixz="0" iyy="7.0093e-07" iyz="0" izz="7.0093e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007718" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007718"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007718" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007718"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007718"/><mass value="0.01000"/><inertia ixx="2.3825e-07" ixy="0" ixz="0" iyy="2.3825e-07" iyz="0" izz="2.3825e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.029797" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006723" length="0.059595"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029797" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006723" length="0.059595"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029797"/><mass value="0.01000"/><inertia ixx="1.4206e-05" ixy="0" ixz="0" iyy="1.4206e-05" iyz="0" izz="1.4206e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.009573 -0.000605 -0.023141" rpy="2.766471 0.119956 1.802674"/><geometry><cylinder radius="0.006185" length="0.050100"/></geometry></visual>
    <collision><origin xyz="0.009573 -0.000605 -0.023141" rpy="2.766471 0.119956 1.802674"/><geometry><cylinder radius="0.006185" length="0.050100"/></geometry></collision>
    <inertial><origin xyz="0.009573 -0.000605 -0.023141"/><mass value="0.01000"/><inertia ixx="1.0040e-05" ixy="0" ixz="0" iyy="1.0040e-05" iyz="0" izz="1.0040e-05"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.043233" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013446 0.013446 0.086465"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.043233" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013446 0.013446 0.086465"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.043233"/><mass value="0.01000"/><inertia ixx="7.4762e-06" ixy="0" ixz="0" iyy="7.4762e-06" iyz="0" izz="7.4762e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.020316 -0.012591 -0.002308" rpy="-2.927976 -1.224007 2.396096"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.020316 -0.012591 -0.002308" rpy="-2.927976 -1.224007 2.396096"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.033099 -0.005138 -0.036019" rpy="3.141593 -1.203972 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04450" upper="0.94692" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.033126" rpy="1.967310 0.532303 -0.784359"/>
    <axis xyz="0.609904 0.058567 -0.790308"/>
    <limit lower="0.27932" upper="1.15747" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.86228" offset="0.29095"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.010066 0.015764 -0.006600" rpy="-2.144934 0.911311 0.095732"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04013" upper="-0.23127" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.78550" offset="-0.24632"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.015838" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.022537 -0.057884 -0.018273" rpy="2.319844 0.392151 1.424618"/>
    <axis xyz="0.055520 0.696527 0.715380"/>
    <limit lower="-0.07070" upper="0.97192" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.054468 -0.014081 0.017937" rpy="1.358232 -1.054971 1.143093"/>
    <axis xyz="0.946273 -0.163280 -0.279117"/>
    <limit lower="-0.16858" upper="1.02791" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000834 0.021511 -0.015411" rpy="-2.222071 0.282875 -0.170868"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05265" upper="0.85795" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.015436" rpy="-2.068841 0.126585 2.935672"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.057884 -0.013259" rpy="1.570796 -0.000000 0.050073"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.059595" rpy="-3.115435 -0.392141 1.820271"/>
    <axis xyz="0.228154 -0.966243 0.119668"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.022537 -0.057884 -0.013805" rpy="1.570796 -0.000000 -0.114915"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07838" upper="1.05735" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.086465" rpy="1.252596 1.235255 1.029724"/>
  </joint>
</robot>
