<?xml version="1.0"?>
<robot name="proc_circle_9000101">
  <link name="post">
    <visual><origin xyz="0.025434 0.023640 -0.008949" rpy="2.937463 -1.313083 0.959759"/><geometry><cylinder radius="0.019158" length="0.071717"/></geometry></visual>
    <collision><origin xyz="0.025434 0.023640 -0.008949" rpy="2.937463 -1.313083 0.959759"/><geometry><cylinder radius="0.019158" length="0.071717"/></geometry></collision>
    <inertial><origin xyz="0.025434 0.023640 -0.008949"/><mass value="0.50000"/><inertia ixx="1.0287e-03" ixy="0" ixz="0" iyy="1.0287e-03" iyz="0" izz="1.0287e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.016488 -0.023314 0.005305" rpy="-1.281844 0.874930 -2.301710"/><geometry><box size="0.094126 0.094126 0.058087"/></geometry></visual>
    <collision><origin xyz="0.016488 -0.023314 0.005305" rpy="-1.281844 0.874930 -2.301710"/><geometry><box size="0.094126 0.094126 0.058087"/></geometry></collision>
    <inertial><origin xyz="0.016488 -0.023314 0.005305"/><mass value="0.30000"/><inertia ixx="2.6579e-04" ixy="0" ixz="0" iyy="2.6579e-04" iyz="0" izz="2.6579e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019199" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017297 0.017297 0.038398"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019199" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017297 0.017297 0.038398"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019199"/><mass value="0.01000"/><inertia ixx="1.4744e-06" ixy="0" ixz="0" iyy="1.4744e-06" iyz="0" izz="1.4744e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.011581 0.012167 0.001868" rpy="1.418326 -0.756031 2.485886"/><geometry><cylinder radius="0.007956" length="0.033801"/></geometry></visual>
    <collision><origin xyz="0.011581 0.012167 0.001868" rpy="1.418326 -0.756031 2.485886"/><geometry><cylinder radius="0.007956" length="0.033801"/></geometry></collision>
    <inertial><origin xyz="0.011581 0.012167 0.001868"/><mass value="0.01000"/><inertia ixx="4.5700e-06" ixy="0" ixz="0" iyy="4.5700e-06" iyz="0" izz="4.5700e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.002117 -0.002381 -0.001730" rpy="-2.301523 -0.774224 2.974526"/><geometry><box size="0.014529 0.014529 0.007250"/></geometry></visual>
    <collision><origin xyz="-0.002117 -0.002381 -0.001730" rpy="-2.301523 -0.774224 2.974526"/><geometry><box size="0.014529 0.014529 0.007250"/></geometry></collision>
    <inertial><origin xyz="-0.002117 -0.002381 -0.001730"/><mass value="0.01000"/><inertia ixx="2.1110e-07" ixy="0" ixz="0" iyy="2.1110e-07" iyz="0" izz="2.1110e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023528" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008648" length="0.047056"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023528" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008648" length="0.047056"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023528"/><mass value="0.01000"/><inertia ixx="8.8569e-06" ixy="0" ixz="0" iyy="8.8569e-06" iyz="0" izz="8.8569e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.015365" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007956" length="0.030731"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.015365" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007956" length="0.030731"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.015365"/><mass value="0.01000"/><inertia ixx="3.7776e-06" ixy="0" ixz="0" iyy="3.7776e-06" iyz="0" izz="3.7776e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.006707 0.000528 -0.022397" rpy="2.865119 -0.094525 1.328282"/><geometry><cylinder radius="0.008648" length="0.046772"/></geometry></visual>
    <collision><origin xyz="0.006707 0.000528 -0.022397" rpy="2.865119 -0.094525 1.328282"/><geometry><cylinder radius="0.008648" length="0.046772"/></geometry></collision>
    <inertial><origin xyz="0.006707 0.000528 -0.022397"/><mass value="0.01000"/><inertia ixx="8.7504e-06" ixy="0" ixz="0" iyy="8.7504e-06" iyz="0" izz="8.7504e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.006767 -0.006660 0.013444" rpy="0.614624 -0.019165 -0.766213"/><geometry><box size="0.015913 0.015913 0.032917"/></geometry></visual>
    <collision><origin xyz="-0.006767 -0.006660 0.013444" rpy="0.614624 -0.019165 -0.766213"/><geometry><box size="0.015913 0.015913 0.032917"/></geometry></collision>
    <inertial><origin xyz="-0.006767 -0.006660 0.013444"/><mass value="0.01000"/><inertia ixx="1.0835e-06" ixy="0" ixz="0" iyy="1.0835e-06" iyz="0" izz="1.0835e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.006834 0.009926 -0.008473" rpy="-2.226027 -0.336614 -0.354374"/><geometry><box size="0.014529 0.014529 0.029463"/></geometry></visual>
    <collision><origin xyz="0.006834 0.009926 -0.008473" rpy="-2.226027 -0.336614 -0.354374"/><geometry><box size="0.014529 0.014529 0.029463"/></geometry></collision>
    <inertial><origin xyz="0.006834 0.009926 -0.008473"/><mass value="0.01000"/><inertia ixx="8.6806e-07" ixy="0" ixz="0" iyy="8.6806e-07" iyz="0" izz="8.6806e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000155 -0.001240 -0.003457" rpy="-3.112606 -0.345789 -1.531464"/><geometry><sphere radius="0.007351"/></geometry></visual>
    <collision><origin xyz="0.000155 -0.001240 -0.003457" rpy="-3.112606 -0.345789 -1.531464"/><geometry><sphere radius="0.007351"/></geometry></collision>
    <inertial><origin xyz="0.000155 -0.001240 -0.003457"/><mass value="0.00400"/><inertia ixx="8.6462e-08" ixy="0" ixz="0" iyy="8.6462e-08" iyz="0" izz="8.6462e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.052281" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017297 0.017297 0.104562"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.052281" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017297 0.017297 0.104562"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.052281"/><mass value="0.01000"/><inertia ixx="1.0933e-05" ixy="0" ixz="0" iyy="1.0933e-05" iyz="0" izz="1.0933e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.002399 -0.002694 0.000705" rpy="1.361811 0.389541 -0.807818"/><geometry><sphere radius="0.007351"/></geometry></visual>
    <collision><origin xyz="-0.002399 -0.002694 0.000705" rpy="1.361811 0.389541 -0.807818"/><geometry><sphere radius="0.007351"/></geometry></collision>
    <inertial><origin xyz="-0.002399 -0.002694 0.000705"/><mass value="0.00400"/><inertia ixx="8.6462e-08" ixy="0" ixz="0" iyy="8.6462e-08" iyz="0" izz="8.6462e-08"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.021324 -0.012762 -0.011542" rpy="-2.057171 0.448354 1.884805"/><geometry><box size="0.017297 0.017297 0.054801"/></geometry></visual>
    <collision><origin xyz="-0.021324 -0.012762 -0.011542" rpy="-2.057171 0.448354 1.884805"/><geometry><box size="0.017297 0.017297 0.054801"/></geometry></collision>
    <inertial><origin xyz="-0.021324 -0.012762 -0.011542"/><mass value="0.01000"/><inertia ixx="3.0031e-06" ixy="0" ixz="0" iyy="3.0031e-06" iyz="0" izz="3.0031e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 -0.000000 0.003823" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007956" length="0.007647"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003823" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007956" length="0.007647"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003823"/><mass value="0.01000"/><inertia ixx="2.5322e-07" ixy="0" ixz="0" iyy="2.5322e-07" iyz="0" izz="2.5322e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001419 -0.001319 0.000499" rpy="-0.654568 0.542459 -1.819008"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.038981 -0.048010 0.044168" rpy="1.145593 0.124805 0.592256"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.31756" upper="0.95438" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.038398" rpy="1.418486 -0.754924 2.484533"/>
    <axis xyz="0.576681 -0.443610 -0.686039"/>
    <limit lower="-0.91390" upper="0.10374" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.023162 0.024333 0.003735" rpy="1.490090 0.992852 -1.892261"/>
    <axis xyz="0.705009 -0.118892 -0.699162"/>
    <limit lower="-0.87292" upper="-0.01233" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.74740" offset="-0.13987"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.014667 -0.068612 0.029199" rpy="0.963764 -0.994432 0.905451"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.61424" upper="0.27934" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.047056" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.43019" upper="2.07141" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.26829" offset="-0.02591"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.022829 -0.071780 -0.010089" rpy="1.833462 0.486094 -2.211451"/>
    <axis xyz="0.239072 0.966404 0.094384"/>
    <limit lower="-0.23983" upper="1.06922" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.013413 0.001057 -0.044795" rpy="2.481592 -0.660533 0.759813"/>
    <axis xyz="-0.720409 0.693284 -0.019164"/>
    <limit lower="-0.99689" upper="0.00621" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.013534 -0.013320 0.026888" rpy="2.962268 -0.428601 -1.032771"/>
    <axis xyz="0.885229 -0.327529 0.330293"/>
    <limit lower="-0.19052" upper="1.15172" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="0.013668 0.019852 -0.016945" rpy="-0.117818 -0.825853 1.543884"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.056356 -0.048987 -0.014127" rpy="-1.464206 0.567607 -2.407286"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08725" upper="0.41334" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.104562" rpy="-1.314707 0.711018 0.566572"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.065128 -0.036131 0.015108" rpy="-1.243547 -0.136753 1.854868"/>
    <axis xyz="-0.278345 0.857098 -0.433483"/>
    <limit lower="-0.34304" upper="1.18776" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.042647 -0.025524 -0.023083" rpy="-2.057171 0.448354 1.884805"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.33452" upper="1.01526" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="0.81642" offset="-0.00445"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="0.000000 -0.000000 0.007647" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
</robot>
