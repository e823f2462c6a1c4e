<?xml version="1.0"?>
<robot name="proc_opposed_9000352">
  <link name="post">
    <visual><origin xyz="-0.040074 -0.051991 0.000661" rpy="-1.558383 0.624453 2.492185"/><geometry><cylinder radius="0.020420" length="0.131293"/></geometry></visual>
    <collision><origin xyz="-0.040074 -0.051991 0.000661" rpy="-1.558383 0.624453 2.492185"/><geometry><cylinder radius="0.020420" length="0.131293"/></geometry></collision>
    <inertial><origin xyz="-0.040074 -0.051991 0.000661"/><mass value="0.50000"/><inertia ixx="3.4476e-03" ixy="0" ixz="0" iyy="3.4476e-03" iyz="0" izz="3.4476e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.014058 0.004800 -0.003771" rpy="-1.866329 -0.564721 -1.080248"/><geometry><box size="0.080123 0.105130 0.030652"/></geometry></visual>
    <collision><origin xyz="0.014058 0.004800 -0.003771" rpy="-1.866329 -0.564721 -1.080248"/><geometry><box size="0.080123 0.105130 0.030652"/></geometry></collision>
    <inertial><origin xyz="0.014058 0.004800 -0.003771"/><mass value="0.30000"/><inertia ixx="3.3157e-04" ixy="0" ixz="0" iyy="3.3157e-04" iyz="0" izz="3.3157e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025374" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016311 0.016311 0.050748"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025374" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016311 0.016311 0.050748"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025374"/><mass value="0.01000"/><inertia ixx="2.5754e-06" ixy="0" ixz="0" iyy="2.5754e-06" iyz="0" izz="2.5754e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.019558" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015006 0.015006 0.039116"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019558" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015006 0.015006 0.039116"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019558"/><mass value="0.01000"/><inertia ixx="1.5301e-06" ixy="0" ixz="0" iyy="1.5301e-06" iyz="0" izz="1.5301e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.005005" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006851"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005005" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006851"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005005"/><mass value="0.01000"/><inertia ixx="1.8773e-07" ixy="0" ixz="0" iyy="1.8773e-07" iyz="0" izz="1.8773e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.012406 -0.027464 -0.010153" rpy="-2.447108 -1.142287 -2.736487"/><geometry><cylinder radius="0.008156" length="0.063601"/></geometry></visual>
    <collision><origin xyz="-0.012406 -0.027464 -0.010153" rpy="-2.447108 -1.142287 -2.736487"/><geometry><cylinder radius="0.008156" length="0.063601"/></geometry></collision>
    <inertial><origin xyz="-0.012406 -0.027464 -0.010153"/><mass value="0.01000"/><inertia ixx="1.6180e-05" ixy="0" ixz="0" iyy="1.6180e-05" iyz="0" izz="1.6180e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.009101 -0.010991 0.005265" rpy="1.002518 0.872165 -1.146390"/><geometry><cylinder radius="0.007503" length="0.030420"/></geometry></visual>
    <collision><origin xyz="-0.009101 -0.010991 0.005265" rpy="1.002518 0.872165 -1.146390"/><geometry><cylinder radius="0.007503" length="0.030420"/></geometry></collision>
    <inertial><origin xyz="-0.009101 -0.010991 0.005265"/><mass value="0.01000"/><inertia ixx="3.7016e-06" ixy="0" ixz="0" iyy="3.7016e-06" iyz="0" izz="3.7016e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000131 0.000474 0.003431" rpy="-0.049455 -0.133694 -1.484598"/><geometry><sphere radius="0.006932"/></geometry></visual>
    <collision><origin xyz="0.000131 0.000474 0.003431" rpy="-0.049455 -0.133694 -1.484598"/><geometry><sphere radius="0.006932"/></geometry></collision>
    <inertial><origin xyz="0.000131 0.000474 0.003431"/><mass value="0.00400"/><inertia ixx="7.6890e-08" ixy="0" ixz="0" iyy="7.6890e-08" iyz="0" izz="7.6890e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.014052 0.003372 0.002281" rpy="1.408670 -0.262012 -1.763962"/><geometry><cylinder radius="0.008156" length="0.029260"/></geometry></visual>
    <collision><origin xyz="-0.014052 0.003372 0.002281" rpy="1.408670 -0.262012 -1.763962"/><geometry><cylinder radius="0.008156" length="0.029260"/></geometry></collision>
    <inertial><origin xyz="-0.014052 0.003372 0.002281"/><mass value="0.01000"/><inertia ixx="3.4247e-06" ixy="0" ixz="0" iyy="3.4247e-06" iyz="0" izz="3.4247e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012749" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007503" length="0.025498"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012749" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007503" length="0.025498"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012749"/><mass value="0.01000"/><inertia ixx="2.6007e-06" ixy="0" ixz="0" iyy="2.6007e-06" iyz="0" izz="2.6007e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.012281" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013701 0.013701 0.024561"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012281" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013701 0.013701 0.024561"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012281"/><mass value="0.01000"/><inertia ixx="6.0325e-07" ixy="0" ixz="0" iyy="6.0325e-07" iyz="0" izz="6.0325e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.005646" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012397 0.012397 0.011292"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005646" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012397 0.012397 0.011292"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005646"/><mass value="0.01000"/><inertia ixx="1.5367e-07" ixy="0" ixz="0" iyy="1.5367e-07" iyz="0" izz="1.5367e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.558383 0.624453 2.492185"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.904931 1.161162 -1.531351"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.025691 0.009780 -0.057630" rpy="-2.057770 -0.564721 -1.080248"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24209" upper="0.75407" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.050748" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86521" upper="0.05248" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.039116" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.18173" upper="1.18368" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-0.98285" offset="0.28331"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.010011" rpy="-2.460776 0.511738 -1.518048"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.047902 -0.031806 -0.027761" rpy="-0.066680 -0.608662 1.939359"/>
    <axis xyz="-0.381884 -0.163761 0.909586"/>
    <limit lower="-0.20941" upper="1.59572" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.024811 -0.054928 -0.020306" rpy="-2.929367 -0.232953 2.112028"/>
    <axis xyz="-0.264845 0.586111 0.765723"/>
    <limit lower="-1.03830" upper="0.06830" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="-0.018202 -0.021982 0.010530" rpy="1.323173 -0.509183 -0.531088"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.038066 0.036574 0.022616" rpy="0.805729 -0.442485 -2.708376"/>
    <axis xyz="-0.185415 -0.947907 0.259024"/>
    <limit lower="-0.45196" upper="0.88401" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.028105 0.006744 0.004562" rpy="1.408670 -0.262012 -1.763962"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.58570" upper="0.16564" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.025498" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01913" upper="0.89888" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.024561" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05858" upper="0.65858" effort="2" velocity="4"/>
  </joint>
</robot>
