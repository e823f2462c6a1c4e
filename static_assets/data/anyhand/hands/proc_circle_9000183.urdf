<?xml version="1.0"?>
<robot name="proc_circle_9000183">
  <link name="post">
    <visual><origin xyz="-0.022292 0.068930 -0.049032" rpy="2.430089 -0.737641 2.791896"/><geometry><cylinder radius="0.013069" length="0.174955"/></geometry></visual>
    <collision><origin xyz="-0.022292 0.068930 -0.049032" rpy="2.430089 -0.737641 2.791896"/><geometry><cylinder radius="0.013069" length="0.174955"/></geometry></collision>
    <inertial><origin xyz="-0.022292 0.068930 -0.049032"/><mass value="0.50000"/><inertia ixx="6.1219e-03" ixy="0" ixz="0" iyy="6.1219e-03" iyz="0" izz="6.1219e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020411" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.042945" length="0.040821"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020411" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.042945" length="0.040821"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020411"/><mass value="0.30000"/><inertia ixx="2.2132e-04" ixy="0" ixz="0" iyy="2.2132e-04" iyz="0" izz="2.2132e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.021239 0.010902 0.002283" rpy="1.471726 0.274465 2.018117"/><geometry><cylinder radius="0.010212" length="0.047965"/></geometry></visual>
    <collision><origin xyz="0.021239 0.010902 0.002283" rpy="1.471726 0.274465 2.018117"/><geometry><cylinder radius="0.010212" length="0.047965"/></geometry></collision>
    <inertial><origin xyz="0.021239 0.010902 0.002283"/><mass value="0.01000"/><inertia ixx="9.2025e-06" ixy="0" ixz="0" iyy="9.2025e-06" iyz="0" izz="9.2025e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.004342 0.004860 -0.005818" rpy="2.986753 0.831138 -1.049882"/><geometry><cylinder radius="0.009395" length="0.017472"/></geometry></visual>
    <collision><origin xyz="-0.004342 0.004860 -0.005818" rpy="2.986753 0.831138 -1.049882"/><geometry><cylinder radius="0.009395" length="0.017472"/></geometry></collision>
    <inertial><origin xyz="-0.004342 0.004860 -0.005818"/><mass value="0.01000"/><inertia ixx="1.2211e-06" ixy="0" ixz="0" iyy="1.2211e-06" iyz="0" izz="1.2211e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.043569" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.020424 0.020424 0.087138"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.043569" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.020424 0.020424 0.087138"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.043569"/><mass value="0.01000"/><inertia ixx="7.5930e-06" ixy="0" ixz="0" iyy="7.5930e-06" iyz="0" izz="7.5930e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.004340" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008680"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004340" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008680"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004340"/><mass value="0.00400"/><inertia ixx="1.2055e-07" ixy="0" ixz="0" iyy="1.2055e-07" iyz="0" izz="1.2055e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000623 0.032781 0.009868" rpy="1.276490 0.114033 3.126124"/><geometry><box size="0.020424 0.020424 0.068479"/></geometry></visual>
    <collision><origin xyz="-0.000623 0.032781 0.009868" rpy="1.276490 0.114033 3.126124"/><geometry><box size="0.020424 0.020424 0.068479"/></geometry></collision>
    <inertial><origin xyz="-0.000623 0.032781 0.009868"/><mass value="0.01000"/><inertia ixx="4.6894e-06" ixy="0" ixz="0" iyy="4.6894e-06" iyz="0" izz="4.6894e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009136" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009395" length="0.018273"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009136" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009395" length="0.018273"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009136"/><mass value="0.01000"/><inertia ixx="1.3355e-06" ixy="0" ixz="0" iyy="1.3355e-06" iyz="0" izz="1.3355e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.006009" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008578" length="0.012017"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006009" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008578" length="0.012017"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006009"/><mass value="0.01000"/><inertia ixx="5.7768e-07" ixy="0" ixz="0" iyy="5.7768e-07" iyz="0" izz="5.7768e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.037811" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.020424 0.020424 0.075623"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.037811" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.020424 0.020424 0.075623"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.037811"/><mass value="0.01000"/><inertia ixx="5.7188e-06" ixy="0" ixz="0" iyy="5.7188e-06" iyz="0" izz="5.7188e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.003271 0.038664 0.000280" rpy="1.563582 0.010890 3.057126"/><geometry><box size="0.020424 0.020424 0.077605"/></geometry></visual>
    <collision><origin xyz="0.003271 0.038664 0.000280" rpy="1.563582 0.010890 3.057126"/><geometry><box size="0.020424 0.020424 0.077605"/></geometry></collision>
    <inertial><origin xyz="0.003271 0.038664 0.000280"/><mass value="0.01000"/><inertia ixx="6.0226e-06" ixy="0" ixz="0" iyy="6.0226e-06" iyz="0" izz="6.0226e-06"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="-0.003873 -0.001831 0.000695" rpy="0.300519 -1.402323 0.137027"/><geometry><sphere radius="0.008680"/></geometry></visual>
    <collision><origin xyz="-0.003873 -0.001831 0.000695" rpy="0.300519 -1.402323 0.137027"/><geometry><sphere radius="0.008680"/></geometry></collision>
    <inertial><origin xyz="-0.003873 -0.001831 0.000695"/><mass value="0.00400"/><inertia ixx="1.2055e-07" ixy="0" ixz="0" iyy="1.2055e-07" iyz="0" izz="1.2055e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.430089 -0.737641 2.791896"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.025904 0.006609 -0.053033" rpy="-1.101653 1.136066 1.472180"/>
    <axis xyz="0.416361 -0.867862 0.271032"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.042477 0.021805 0.004567" rpy="-0.982350 1.130896 -2.916190"/>
    <axis xyz="0.335450 -0.584635 -0.738699"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.008684 0.009720 -0.011636" rpy="1.396458 -1.352564 2.204230"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.004576 0.026339 -0.053033" rpy="3.000559 -0.000000 -2.969589"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.35232" upper="1.68960" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.087138" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.024179 0.011405 -0.053033" rpy="-1.840430 -0.015600 -1.244083"/>
    <axis xyz="0.993386 -0.015367 0.113786"/>
    <limit lower="-0.95574" upper="0.22253" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.001246 0.065562 0.019735" rpy="1.276490 0.114033 3.126124"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.86926" upper="0.16212" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.018273" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="0.04195" upper="1.20245" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.012017" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.017428 -0.020272 -0.053033" rpy="2.851170 -0.000000 0.710105"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.37940" upper="0.34789" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.075623" rpy="0.353257 -0.706671 2.390128"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="finger_mount"/><child link="f4_l1"/>
    <origin xyz="-0.007094 -0.025775 -0.053033" rpy="-1.445886 0.085164 2.872737"/>
    <axis xyz="-0.996376 0.084361 -0.010890"/>
    <limit lower="-0.39728" upper="1.13923" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_pad"/>
    <origin xyz="0.006541 0.077327 0.000560" rpy="1.526472 0.442031 -1.834853"/>
  </joint>
</robot>
