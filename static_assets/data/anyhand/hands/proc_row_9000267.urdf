<?xml version="1.0"?>
<robot name="proc_row_9000267">
  <link name="palm">
    <visual><origin xyz="-0.031564 0.000923 -0.036198" rpy="-2.623886 0.521222 0.823116"/><geometry><box size="0.060040 0.027888 0.096072"/></geometry></visual>
    <collision><origin xyz="-0.031564 0.000923 -0.036198" rpy="-2.623886 0.521222 0.823116"/><geometry><box size="0.060040 0.027888 0.096072"/></geometry></collision>
    <inertial><origin xyz="-0.031564 0.000923 -0.036198"/><mass value="0.30000"/><inertia ixx="2.7689e-04" ixy="0" ixz="0" iyy="2.7689e-04" iyz="0" izz="2.7689e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.713759 1.236066 3.035065"/><geometry><sphere radius="0.007061"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.713759 1.236066 3.035065"/><geometry><sphere radius="0.007061"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.9724e-08" ixy="0" ixz="0" iyy="9.9724e-08" iyz="0" izz="9.9724e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.027661" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007061" length="0.055322"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027661" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007061" length="0.055322"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027661"/><mass value="0.01000"/><inertia ixx="1.2242e-05" ixy="0" ixz="0" iyy="1.2242e-05" iyz="0" izz="1.2242e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.007529" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006496" length="0.015059"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007529" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006496" length="0.015059"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007529"/><mass value="0.01000"/><inertia ixx="9.0707e-07" ixy="0" ixz="0" iyy="9.0707e-07" iyz="0" izz="9.0707e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.006712 0.001659 0.001118" rpy="1.365928 -0.668152 -1.685050"/><geometry><box size="0.011863 0.011863 0.014007"/></geometry></visual>
    <collision><origin xyz="-0.006712 0.001659 0.001118" rpy="1.365928 -0.668152 -1.685050"/><geometry><box size="0.011863 0.011863 0.014007"/></geometry></collision>
    <inertial><origin xyz="-0.006712 0.001659 0.001118"/><mass value="0.01000"/><inertia ixx="1.9619e-07" ixy="0" ixz="0" iyy="1.9619e-07" iyz="0" izz="1.9619e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006419"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006419"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.2416e-08" ixy="0" ixz="0" iyy="8.2416e-08" iyz="0" izz="8.2416e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.051586" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006419" length="0.103171"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051586" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006419" length="0.103171"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051586"/><mass value="0.01000"/><inertia ixx="4.2577e-05" ixy="0" ixz="0" iyy="4.2577e-05" iyz="0" izz="4.2577e-05"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006419"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006419"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.2416e-08" ixy="0" ixz="0" iyy="8.2416e-08" iyz="0" izz="8.2416e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.038681 -0.015270 0.020657" rpy="1.076640 0.354009 1.010172"/><geometry><cylinder radius="0.006419" length="0.092868"/></geometry></visual>
    <collision><origin xyz="0.038681 -0.015270 0.020657" rpy="1.076640 0.354009 1.010172"/><geometry><cylinder radius="0.006419" length="0.092868"/></geometry></collision>
    <inertial><origin xyz="0.038681 -0.015270 0.020657"/><mass value="0.01000"/><inertia ixx="3.4498e-05" ixy="0" ixz="0" iyy="3.4498e-05" iyz="0" izz="3.4498e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.793822 -0.128189 2.762826"/><geometry><sphere radius="0.006419"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.793822 -0.128189 2.762826"/><geometry><sphere radius="0.006419"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.2416e-08" ixy="0" ixz="0" iyy="8.2416e-08" iyz="0" izz="8.2416e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.028579" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012839 0.012839 0.057157"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.028579" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012839 0.012839 0.057157"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.028579"/><mass value="0.01000"/><inertia ixx="3.2669e-06" ixy="0" ixz="0" iyy="3.2669e-06" iyz="0" izz="3.2669e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.021560" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005906" length="0.043121"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021560" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005906" length="0.043121"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021560"/><mass value="0.01000"/><inertia ixx="7.4375e-06" ixy="0" ixz="0" iyy="7.4375e-06" iyz="0" izz="7.4375e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006419"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006419"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.2416e-08" ixy="0" ixz="0" iyy="8.2416e-08" iyz="0" izz="8.2416e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.027827" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012839 0.012839 0.055654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027827" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012839 0.012839 0.055654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027827"/><mass value="0.01000"/><inertia ixx="3.0974e-06" ixy="0" ixz="0" iyy="3.0974e-06" iyz="0" izz="3.0974e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000916 0.025695 0.001323" rpy="-1.448721 -1.135192 -0.075124"/><geometry><box size="0.011812 0.011812 0.051491"/></geometry></visual>
    <collision><origin xyz="-0.000916 0.025695 0.001323" rpy="-1.448721 -1.135192 -0.075124"/><geometry><box size="0.011812 0.011812 0.051491"/></geometry></collision>
    <inertial><origin xyz="-0.000916 0.025695 0.001323"/><mass value="0.01000"/><inertia ixx="2.6513e-06" ixy="0" ixz="0" iyy="2.6513e-06" iyz="0" izz="2.6513e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.047902 0.010719 0.002525" rpy="-2.290639 -0.708839 0.397953"/>
    <axis xyz="0.944713 0.042268 -0.325163"/>
    <limit lower="-0.64150" upper="0.64150" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.713759 1.236066 3.035065"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06711" upper="0.11149" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.055322" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07565" upper="1.31936" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.015059" rpy="0.977547 1.281117 1.889454"/>
    <axis xyz="0.089490 0.779850 -0.619536"/>
    <limit lower="-1.42457" upper="-0.11993" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.86353" offset="-0.23526"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.013423 0.003317 0.002237" rpy="-2.314220 -0.889766 -2.267530"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.081262 -0.005595 -0.067946" rpy="-2.647844 0.438094 0.771254"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.41782" upper="0.41782" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.63276" upper="0.12301" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.071025 -0.003541 -0.076820" rpy="-2.638328 0.473739 0.792863"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.22799" upper="0.22799" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.636556 -0.984559 -0.447546"/>
    <axis xyz="0.498744 0.794406 -0.346661"/>
    <limit lower="-0.18756" upper="1.44637" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.077361 -0.030540 0.041315" rpy="2.124544 -0.227381 0.416354"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.066892 0.008540 -0.080115" rpy="-1.907074 -0.170948 -2.285855"/>
    <axis xyz="0.197623 0.159404 0.967231"/>
    <limit lower="0.00000" upper="0.43875" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.793822 -0.128189 2.762826"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.33715" upper="0.17399" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.057157" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.59943" upper="0.03136" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.01300" offset="-0.19489"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.043121" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.057725 0.012350 -0.088012" rpy="-2.623421 0.522640 0.824048"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.45690" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18825" upper="1.55645" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.055654" rpy="1.519358 0.035603 1.136210"/>
    <axis xyz="-0.420768 0.031669 -0.906615"/>
    <limit lower="-1.32074" upper="0.10419" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.001833 0.051390 0.002646" rpy="-0.898461 -1.303888 -2.835109"/>
  </joint>
</robot>
