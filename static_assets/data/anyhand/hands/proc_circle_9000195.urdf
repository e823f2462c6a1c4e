<?xml version="1.0"?>
<robot name="proc_circle_9000195">
  <link name="post">
    <visual><origin xyz="-0.037265 -0.031551 0.018098" rpy="-1.215703 -0.028047 2.262942"/><geometry><cylinder radius="0.024991" length="0.104147"/></geometry></visual>
    <collision><origin xyz="-0.037265 -0.031551 0.018098" rpy="-1.215703 -0.028047 2.262942"/><geometry><cylinder radius="0.024991" length="0.104147"/></geometry></collision>
    <inertial><origin xyz="-0.037265 -0.031551 0.018098"/><mass value="0.50000"/><inertia ixx="2.1693e-03" ixy="0" ixz="0" iyy="2.1693e-03" iyz="0" izz="2.1693e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.022717" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.121548 0.121548 0.045434"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022717" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.121548 0.121548 0.045434"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022717"/><mass value="0.30000"/><inertia ixx="4.4321e-04" ixy="0" ixz="0" iyy="4.4321e-04" iyz="0" izz="4.4321e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.002238 0.000954 0.003175" rpy="-0.652018 0.052272 -1.099415"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.002238 0.000954 0.003175" rpy="-0.652018 0.052272 -1.099415"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.002238 0.000954 0.003175"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005221 0.023805 0.004633" rpy="0.768027 -1.308141 -2.572185"/><geometry><cylinder radius="0.010908" length="0.049615"/></geometry></visual>
    <collision><origin xyz="0.005221 0.023805 0.004633" rpy="0.768027 -1.308141 -2.572185"/><geometry><cylinder radius="0.010908" length="0.049615"/></geometry></collision>
    <inertial><origin xyz="0.005221 0.023805 0.004633"/><mass value="0.01000"/><inertia ixx="9.8466e-06" ixy="0" ixz="0" iyy="9.8466e-06" iyz="0" izz="9.8466e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014952" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010036" length="0.029904"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014952" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010036" length="0.029904"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014952"/><mass value="0.01000"/><inertia ixx="3.5771e-06" ixy="0" ixz="0" iyy="3.5771e-06" iyz="0" izz="3.5771e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.028250" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021817 0.021817 0.056501"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028250" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021817 0.021817 0.056501"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028250"/><mass value="0.01000"/><inertia ixx="3.1923e-06" ixy="0" ixz="0" iyy="3.1923e-06" iyz="0" izz="3.1923e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.006689 0.023125 -0.006520" rpy="-2.228189 1.128709 -0.327609"/><geometry><box size="0.020072 0.020072 0.049881"/></geometry></visual>
    <collision><origin xyz="-0.006689 0.023125 -0.006520" rpy="-2.228189 1.128709 -0.327609"/><geometry><box size="0.020072 0.020072 0.049881"/></geometry></collision>
    <inertial><origin xyz="-0.006689 0.023125 -0.006520"/><mass value="0.01000"/><inertia ixx="2.4881e-06" ixy="0" ixz="0" iyy="2.4881e-06" iyz="0" izz="2.4881e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.004636" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009272"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004636" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009272"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004636"/><mass value="0.00400"/><inertia ixx="1.3756e-07" ixy="0" ixz="0" iyy="1.3756e-07" iyz="0" izz="1.3756e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024280" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010908" length="0.048560"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024280" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010908" length="0.048560"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024280"/><mass value="0.01000"/><inertia ixx="9.4324e-06" ixy="0" ixz="0" iyy="9.4324e-06" iyz="0" izz="9.4324e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.010167 -0.000275 -0.014280" rpy="2.624330 -0.356548 -2.094056"/><geometry><box size="0.020072 0.020072 0.035064"/></geometry></visual>
    <collision><origin xyz="-0.010167 -0.000275 -0.014280" rpy="2.624330 -0.356548 -2.094056"/><geometry><box size="0.020072 0.020072 0.035064"/></geometry></collision>
    <inertial><origin xyz="-0.010167 -0.000275 -0.014280"/><mass value="0.01000"/><inertia ixx="1.2295e-06" ixy="0" ixz="0" iyy="1.2295e-06" iyz="0" izz="1.2295e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012398" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.012398"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012398" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.012398"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012398"/><mass value="0.01000"/><inertia ixx="6.1485e-07" ixy="0" ixz="0" iyy="6.1485e-07" iyz="0" izz="6.1485e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.016934" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010908" length="0.033868"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016934" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010908" length="0.033868"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016934"/><mass value="0.01000"/><inertia ixx="4.5882e-06" ixy="0" ixz="0" iyy="4.5882e-06" iyz="0" izz="4.5882e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014949" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010036" length="0.029898"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014949" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010036" length="0.029898"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014949"/><mass value="0.01000"/><inertia ixx="3.5756e-06" ixy="0" ixz="0" iyy="3.5756e-06" iyz="0" izz="3.5756e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.002911 -0.010285 -0.004421" rpy="2.190665 -0.852719 -0.768997"/><geometry><box size="0.018326 0.018326 0.023134"/></geometry></visual>
    <collision><origin xyz="-0.002911 -0.010285 -0.004421" rpy="2.190665 -0.852719 -0.768997"/><geometry><box size="0.018326 0.018326 0.023134"/></geometry></collision>
    <inertial><origin xyz="-0.002911 -0.010285 -0.004421"/><mass value="0.01000"/><inertia ixx="5.3519e-07" ixy="0" ixz="0" iyy="5.3519e-07" iyz="0" izz="5.3519e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 0.000000 0.003898" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008290"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003898" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008290"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003898"/><mass value="0.01000"/><inertia ixx="2.7493e-07" ixy="0" ixz="0" iyy="2.7493e-07" iyz="0" izz="2.7493e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 0.000000 0.026603" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010908" length="0.053206"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026603" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010908" length="0.053206"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026603"/><mass value="0.01000"/><inertia ixx="1.1323e-05" ixy="0" ixz="0" iyy="1.1323e-05" iyz="0" izz="1.1323e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.005539 0.003540 -0.005828" rpy="2.319235 0.224398 -1.935772"/><geometry><box size="0.020072 0.020072 0.017570"/></geometry></visual>
    <collision><origin xyz="-0.005539 0.003540 -0.005828" rpy="2.319235 0.224398 -1.935772"/><geometry><box size="0.020072 0.020072 0.017570"/></geometry></collision>
    <inertial><origin xyz="-0.005539 0.003540 -0.005828"/><mass value="0.01000"/><inertia ixx="4.0287e-07" ixy="0" ixz="0" iyy="4.0287e-07" iyz="0" izz="4.0287e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.000000 0.000000 0.006373" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018326 0.018326 0.012747"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006373" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018326 0.018326 0.012747"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006373"/><mass value="0.01000"/><inertia ixx="3.3585e-07" ixy="0" ixz="0" iyy="3.3585e-07" iyz="0" izz="3.3585e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="-0.002533 -0.001013 0.001464" rpy="-0.071628 -1.076805 0.461621"/><geometry><cylinder radius="0.008290" length="0.006193"/></geometry></visual>
    <collision><origin xyz="-0.002533 -0.001013 0.001464" rpy="-0.071628 -1.076805 0.461621"/><geometry><cylinder radius="0.008290" length="0.006193"/></geometry></collision>
    <inertial><origin xyz="-0.002533 -0.001013 0.001464"/><mass value="0.01000"/><inertia ixx="2.7493e-07" ixy="0" ixz="0" iyy="2.7493e-07" iyz="0" izz="2.7493e-07"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.000000 0.000000 0.004636" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009272"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004636" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009272"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004636"/><mass value="0.00400"/><inertia ixx="1.3756e-07" ixy="0" ixz="0" iyy="1.3756e-07" iyz="0" izz="1.3756e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.663147 0.556251 -0.249617"/>
    <axis xyz="-0.701230 -0.455481 -0.548465"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.001291 -0.000157 -0.001520" rpy="2.516406 0.356425 1.900139"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.849649 0.593753 -2.562646"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.041815 -0.013255 0.058342" rpy="1.396335 -0.135286 -0.084447"/>
    <axis xyz="-0.218679 -0.139984 0.965704"/>
    <limit lower="-0.29139" upper="1.57919" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.010443 0.047610 0.009266" rpy="0.768027 -1.308141 -2.572185"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.02968" upper="1.24895" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.63009" offset="0.20392"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 -0.000000 0.029904" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.020852 0.038592 0.058342" rpy="-0.174807 -0.000000 -0.495374"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.056501" rpy="1.845612 0.271541 -1.136822"/>
    <axis xyz="-0.405073 0.137666 0.903860"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="-0.013379 0.046250 -0.013040" rpy="-2.228189 1.128709 -0.327609"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.035017 0.026419 0.058342" rpy="-0.048544 -0.000000 0.924449"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.26757" upper="0.67686" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.048560" rpy="-3.122346 0.618650 -2.183172"/>
    <axis xyz="0.468279 0.811717 -0.349042"/>
    <limit lower="-0.93117" upper="-0.01198" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.020335 -0.000550 -0.028560" rpy="2.624330 -0.356548 -2.094056"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.01049" upper="0.69835" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-0.63954" offset="0.05283"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.024796" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.039638 -0.018789 0.058342" rpy="-0.147378 -0.000000 2.013434"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.39103" upper="0.55048" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.033868" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.28953" upper="0.91527" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.17343" offset="0.21932"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.029898" rpy="-1.976783 0.254393 -1.060400"/>
    <axis xyz="-0.472800 0.457540 -0.753072"/>
    <limit lower="-0.45969" upper="0.36509" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.76980" offset="0.01407"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.005822 -0.020570 -0.008842" rpy="2.190665 -0.852719 -0.768997"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17045" upper="1.11521" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.25931" offset="0.37198"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.007675 -0.043189 0.058342" rpy="-0.092365 -0.000000 -2.965717"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76421" upper="0.48916" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.000000 0.000000 0.053206" rpy="2.595729 0.682121 -2.035646"/>
    <axis xyz="-0.347978 -0.910712 -0.222520"/>
    <limit lower="-0.44598" upper="0.93355" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.02087" offset="0.10339"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.011077 0.007081 -0.011657" rpy="2.319235 0.224398 -1.935772"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.57196" upper="0.38967" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="0.68745" offset="0.00340"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="-0.000000 0.000000 0.012747" rpy="-0.605055 0.958181 -0.740284"/>
    <axis xyz="0.424516 0.211184 0.880447"/>
    <limit lower="-0.31974" upper="1.27090" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.18931" offset="0.31202"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_pad"/>
    <origin xyz="-0.005067 -0.002026 0.002929" rpy="-0.071628 -1.076805 0.461621"/>
  </joint>
</robot>
