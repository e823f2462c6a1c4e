<?xml version="1.0"?>
<robot name="proc_opposed_9000420">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.076861" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020962" length="0.153723"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.076861" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020962" length="0.153723"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.076861"/><mass value="0.50000"/><inertia ixx="4.7262e-03" ixy="0" ixz="0" iyy="4.7262e-03" iyz="0" izz="4.7262e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020969" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.056116 0.079395 0.041938"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020969" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.056116 0.079395 0.041938"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020969"/><mass value="0.30000"/><inertia ixx="1.8910e-04" ixy="0" ixz="0" iyy="1.8910e-04" iyz="0" izz="1.8910e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.006805 -0.001104 0.001215" rpy="1.199430 -1.072227 -1.080404"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.006805 -0.001104 0.001215" rpy="1.199430 -1.072227 -1.080404"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.006805 -0.001104 0.001215"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008278"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008278"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3705e-07" ixy="0" ixz="0" iyy="1.3705e-07" iyz="0" izz="1.3705e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.006317 0.006441 0.008669" rpy="-0.100170 0.800445 2.207326"/><geometry><box size="0.016556 0.016556 0.025024"/></geometry></visual>
    <collision><origin xyz="-0.006317 0.006441 0.008669" rpy="-0.100170 0.800445 2.207326"/><geometry><box size="0.016556 0.016556 0.025024"/></geometry></collision>
    <inertial><origin xyz="-0.006317 0.006441 0.008669"/><mass value="0.01000"/><inertia ixx="6.2619e-07" ixy="0" ixz="0" iyy="6.2619e-07" iyz="0" izz="6.2619e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.002076 -0.010459 -0.001789" rpy="1.737684 -0.087090 0.181313"/><geometry><cylinder radius="0.007616" length="0.021624"/></geometry></visual>
    <collision><origin xyz="0.002076 -0.010459 -0.001789" rpy="1.737684 -0.087090 0.181313"/><geometry><cylinder radius="0.007616" length="0.021624"/></geometry></collision>
    <inertial><origin xyz="0.002076 -0.010459 -0.001789"/><mass value="0.01000"/><inertia ixx="1.8704e-06" ixy="0" ixz="0" iyy="1.8704e-06" iyz="0" izz="1.8704e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.005554 -0.007116 0.003658" rpy="-1.173581 0.241867 -2.378761"/><geometry><box size="0.013907 0.013907 0.019481"/></geometry></visual>
    <collision><origin xyz="0.005554 -0.007116 0.003658" rpy="-1.173581 0.241867 -2.378761"/><geometry><box size="0.013907 0.013907 0.019481"/></geometry></collision>
    <inertial><origin xyz="0.005554 -0.007116 0.003658"/><mass value="0.01000"/><inertia ixx="3.7949e-07" ixy="0" ixz="0" iyy="3.7949e-07" iyz="0" izz="3.7949e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.001201 0.000064 0.005469" rpy="0.032834 -0.213996 -0.206355"/><geometry><box size="0.012582 0.012582 0.011199"/></geometry></visual>
    <collision><origin xyz="-0.001201 0.000064 0.005469" rpy="0.032834 -0.213996 -0.206355"/><geometry><box size="0.012582 0.012582 0.011199"/></geometry></collision>
    <inertial><origin xyz="-0.001201 0.000064 0.005469"/><mass value="0.01000"/><inertia ixx="1.5832e-07" ixy="0" ixz="0" iyy="1.5832e-07" iyz="0" izz="1.5832e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008278"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008278"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3705e-07" ixy="0" ixz="0" iyy="1.3705e-07" iyz="0" izz="1.3705e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016570" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016556 0.016556 0.033139"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016570" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016556 0.016556 0.033139"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016570"/><mass value="0.01000"/><inertia ixx="1.0982e-06" ixy="0" ixz="0" iyy="1.0982e-06" iyz="0" izz="1.0982e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012688" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015231 0.015231 0.025375"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012688" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015231 0.015231 0.025375"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012688"/><mass value="0.01000"/><inertia ixx="6.4391e-07" ixy="0" ixz="0" iyy="6.4391e-07" iyz="0" izz="6.4391e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.007661 -0.000235 -0.005849" rpy="2.235683 -0.183219 -1.681952"/><geometry><box size="0.013907 0.013907 0.019282"/></geometry></visual>
    <collision><origin xyz="-0.007661 -0.000235 -0.005849" rpy="2.235683 -0.183219 -1.681952"/><geometry><box size="0.013907 0.013907 0.019282"/></geometry></collision>
    <inertial><origin xyz="-0.007661 -0.000235 -0.005849"/><mass value="0.01000"/><inertia ixx="3.7181e-07" ixy="0" ixz="0" iyy="3.7181e-07" iyz="0" izz="3.7181e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.003905 -0.001908 -0.003566" rpy="2.318391 0.367835 -0.794552"/><geometry><box size="0.012582 0.012582 0.011243"/></geometry></visual>
    <collision><origin xyz="-0.003905 -0.001908 -0.003566" rpy="2.318391 0.367835 -0.794552"/><geometry><box size="0.012582 0.012582 0.011243"/></geometry></collision>
    <inertial><origin xyz="-0.003905 -0.001908 -0.003566"/><mass value="0.01000"/><inertia ixx="1.5832e-07" ixy="0" ixz="0" iyy="1.5832e-07" iyz="0" izz="1.5832e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008278"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008278"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3705e-07" ixy="0" ixz="0" iyy="1.3705e-07" iyz="0" izz="1.3705e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.032593" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008278" length="0.065186"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032593" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008278" length="0.065186"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032593"/><mass value="0.01000"/><inertia ixx="1.6997e-05" ixy="0" ixz="0" iyy="1.6997e-05" iyz="0" izz="1.6997e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.009417" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009417"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009417" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009417"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009417"/><mass value="0.01000"/><inertia ixx="3.5475e-07" ixy="0" ixz="0" iyy="3.5475e-07" iyz="0" izz="3.5475e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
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
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.403882 -1.334106 -1.288491"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.043555 0.033890 -0.026111" rpy="-1.893555 0.461815 -1.497767"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.25821" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.638972 0.529228 -2.070928"/>
    <axis xyz="-0.413938 0.560009 -0.717666"/>
    <limit lower="-0.20278" upper="0.64044" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.012634 0.012882 0.017339" rpy="-1.873272 0.602109 2.164923"/>
    <axis xyz="0.979880 0.179638 0.086980"/>
    <limit lower="-0.09944" upper="0.71672" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.004152 -0.020918 -0.003578" rpy="-3.077018 -0.267201 -2.244120"/>
    <axis xyz="0.701841 0.670858 0.239516"/>
    <limit lower="-0.76164" upper="0.03032" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.011108 -0.014233 0.007317" rpy="-1.235711 0.508509 -2.517962"/>
    <axis xyz="0.956458 -0.200220 0.212366"/>
    <limit lower="-0.15373" upper="0.72503" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.002402 0.000127 0.010937" rpy="0.032834 -0.213996 -0.206355"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.045616 0.005712 -0.040173" rpy="-1.772942 0.461815 -1.497767"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.33063" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.33228" upper="0.78922" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.033139" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68337" upper="-0.02878" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.025375" rpy="-3.101364 0.918347 -1.751425"/>
    <axis xyz="0.109071 0.977194 -0.182196"/>
    <limit lower="-0.87863" upper="-0.06481" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.015322 -0.000471 -0.011697" rpy="-0.468568 -0.313108 -0.804163"/>
    <axis xyz="-0.653739 0.665819 0.359596"/>
    <limit lower="-0.64924" upper="0.13036" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.007809 -0.003815 -0.007133" rpy="2.318391 0.367835 -0.794552"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.056935 -0.003331 0.015021" rpy="1.674502 -0.461815 1.643826"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.46670" upper="0.46670" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.19466" upper="0.22785" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.065186" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13699" upper="1.03370" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.018835" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
