<?xml version="1.0"?>
<robot name="proc_row_9000137">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.093983" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024213" length="0.187966"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.093983" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024213" length="0.187966"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.093983"/><mass value="0.50000"/><inertia ixx="7.0663e-03" ixy="0" ixz="0" iyy="7.0663e-03" iyz="0" izz="7.0663e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.034295" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.092045 0.034485 0.068590"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034295" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.092045 0.034485 0.068590"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034295"/><mass value="0.30000"/><inertia ixx="2.5417e-04" ixy="0" ixz="0" iyy="2.5417e-04" iyz="0" izz="2.5417e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.381640 0.859300 -2.883312"/><geometry><sphere radius="0.008069"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.381640 0.859300 -2.883312"/><geometry><sphere radius="0.008069"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3023e-07" ixy="0" ixz="0" iyy="1.3023e-07" iyz="0" izz="1.3023e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.015086" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016139 0.016139 0.030172"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015086" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016139 0.016139 0.030172"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015086"/><mass value="0.01000"/><inertia ixx="9.1033e-07" ixy="0" ixz="0" iyy="9.1033e-07" iyz="0" izz="9.1033e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.010037 0.000157 -0.000135" rpy="-1.590378 -0.816831 -1.540913"/><geometry><box size="0.014848 0.014848 0.020078"/></geometry></visual>
    <collision><origin xyz="0.010037 0.000157 -0.000135" rpy="-1.590378 -0.816831 -1.540913"/><geometry><box size="0.014848 0.014848 0.020078"/></geometry></collision>
    <inertial><origin xyz="0.010037 0.000157 -0.000135"/><mass value="0.01000"/><inertia ixx="4.0313e-07" ixy="0" ixz="0" iyy="4.0313e-07" iyz="0" izz="4.0313e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.008992" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008992"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008992" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008992"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008992"/><mass value="0.01000"/><inertia ixx="3.2345e-07" ixy="0" ixz="0" iyy="3.2345e-07" iyz="0" izz="3.2345e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007336"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007336"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0763e-07" ixy="0" ixz="0" iyy="1.0763e-07" iyz="0" izz="1.0763e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.028463 0.005948 0.018638" rpy="-0.700631 -0.787077 -2.063363"/><geometry><cylinder radius="0.007336" length="0.069077"/></geometry></visual>
    <collision><origin xyz="0.028463 0.005948 0.018638" rpy="-0.700631 -0.787077 -2.063363"/><geometry><cylinder radius="0.007336" length="0.069077"/></geometry></collision>
    <inertial><origin xyz="0.028463 0.005948 0.018638"/><mass value="0.01000"/><inertia ixx="1.9087e-05" ixy="0" ixz="0" iyy="1.9087e-05" iyz="0" izz="1.9087e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.020577 -0.019242" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.041211 -0.034264 0.024971" rpy="1.284208 0.534917 -0.055240"/>
    <axis xyz="0.509769 -0.825222 -0.243194"/>
    <limit lower="-0.94349" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.381640 0.859300 -2.883312"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.58219" upper="0.17855" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.030172" rpy="2.280414 -1.550223 0.107413"/>
    <axis xyz="0.020453 -0.684229 0.728980"/>
    <limit lower="-0.24863" upper="0.56957" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.94409" offset="-0.03007"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.020074 0.000313 -0.000269" rpy="-1.590378 -0.816831 -1.540913"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29391" upper="0.57823" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.01499" offset="-0.06268"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.017985" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.005333 0.077926" rpy="0.000000 -0.032871 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.43721" upper="0.43721" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.308904 -0.968616 2.201028"/>
    <axis xyz="-0.333821 -0.622000 0.708293"/>
    <limit lower="-0.03847" upper="1.04095" effort="2" velocity="4"/>
  </joint>
</robot>
