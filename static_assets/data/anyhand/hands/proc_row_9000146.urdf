<?xml version="1.0"?>
<robot name="proc_row_9000146">
  <link name="palm">
    <visual><origin xyz="-0.006013 0.010667 -0.052485" rpy="-3.130476 0.228944 -1.008539"/><geometry><cylinder radius="0.039477" length="0.107790"/></geometry></visual>
    <collision><origin xyz="-0.006013 0.010667 -0.052485" rpy="-3.130476 0.228944 -1.008539"/><geometry><cylinder radius="0.039477" length="0.107790"/></geometry></collision>
    <inertial><origin xyz="-0.006013 0.010667 -0.052485"/><mass value="0.30000"/><inertia ixx="1.3942e-03" ixy="0" ixz="0" iyy="1.3942e-03" iyz="0" izz="1.3942e-03"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="1.867131 -0.763745 1.139203"/><geometry><sphere radius="0.009290"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="1.867131 -0.763745 1.139203"/><geometry><sphere radius="0.009290"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7263e-07" ixy="0" ixz="0" iyy="1.7263e-07" iyz="0" izz="1.7263e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024105" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009290" length="0.048209"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024105" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009290" length="0.048209"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024105"/><mass value="0.01000"/><inertia ixx="9.2966e-06" ixy="0" ixz="0" iyy="9.2966e-06" iyz="0" izz="9.2966e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018714" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017094 0.017094 0.037428"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018714" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017094 0.017094 0.037428"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018714"/><mass value="0.01000"/><inertia ixx="1.4008e-06" ixy="0" ixz="0" iyy="1.4008e-06" iyz="0" izz="1.4008e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008446"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008446"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4267e-07" ixy="0" ixz="0" iyy="1.4267e-07" iyz="0" izz="1.4267e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.010343 -0.034822 -0.000020" rpy="1.683998 -1.566005 0.175533"/><geometry><box size="0.016892 0.016892 0.072652"/></geometry></visual>
    <collision><origin xyz="0.010343 -0.034822 -0.000020" rpy="1.683998 -1.566005 0.175533"/><geometry><box size="0.016892 0.016892 0.072652"/></geometry></collision>
    <inertial><origin xyz="0.010343 -0.034822 -0.000020"/><mass value="0.01000"/><inertia ixx="5.2783e-06" ixy="0" ixz="0" iyy="5.2783e-06" iyz="0" izz="5.2783e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.028942 0.063768 -0.014858" rpy="-0.699841 -0.190850 1.588161"/>
    <axis xyz="0.011472 0.722983 -0.690770"/>
    <limit lower="-0.65545" upper="0.65545" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="1.867131 -0.763745 1.139203"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07790" upper="1.31490" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.048209" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11918" upper="0.11343" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.81319" offset="0.00009"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.037428" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.007190 0.027162 -0.115067" rpy="-3.130180 0.321901 -1.007451"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.46603" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.571361 -0.288734 -1.565875"/>
    <axis xyz="0.004717 0.000837 0.999989"/>
    <limit lower="0.03709" upper="1.50693" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.020687 -0.069644 -0.000039" rpy="-0.253417 -0.251250 -0.150173"/>
  </joint>
</robot>
