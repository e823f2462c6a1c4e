<?xml version="1.0"?>
<robot name="proc_row_9000054">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.112220" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021481" length="0.224439"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.112220" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021481" length="0.224439"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.112220"/><mass value="0.50000"/><inertia ixx="1.0075e-02" ixy="0" ixz="0" iyy="1.0075e-02" iyz="0" izz="1.0075e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.011972 -0.042691 -0.002574" rpy="1.630247 -0.221287 0.260357"/><geometry><cylinder radius="0.039619" length="0.088825"/></geometry></visual>
    <collision><origin xyz="0.011972 -0.042691 -0.002574" rpy="1.630247 -0.221287 0.260357"/><geometry><cylinder radius="0.039619" length="0.088825"/></geometry></collision>
    <inertial><origin xyz="0.011972 -0.042691 -0.002574"/><mass value="0.30000"/><inertia ixx="9.4678e-04" ixy="0" ixz="0" iyy="9.4678e-04" iyz="0" izz="9.4678e-04"/></inertial>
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
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.266731 -0.192968 0.829344"/><geometry><sphere radius="0.008440"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.266731 -0.192968 0.829344"/><geometry><sphere radius="0.008440"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4246e-07" ixy="0" ixz="0" iyy="1.4246e-07" iyz="0" izz="1.4246e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022637" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008440" length="0.045274"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022637" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008440" length="0.045274"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022637"/><mass value="0.01000"/><inertia ixx="8.1990e-06" ixy="0" ixz="0" iyy="8.1990e-06" iyz="0" izz="8.1990e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017416" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007765" length="0.034832"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017416" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007765" length="0.034832"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017416"/><mass value="0.01000"/><inertia ixx="4.8531e-06" ixy="0" ixz="0" iyy="4.8531e-06" iyz="0" izz="4.8531e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007672"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007672"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1773e-07" ixy="0" ixz="0" iyy="1.1773e-07" iyz="0" izz="1.1773e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.016099" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007672" length="0.032197"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016099" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007672" length="0.032197"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016099"/><mass value="0.01000"/><inertia ixx="4.1466e-06" ixy="0" ixz="0" iyy="4.1466e-06" iyz="0" izz="4.1466e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.004276 0.003634 -0.007620" rpy="2.566711 -0.285816 -2.685594"/><geometry><cylinder radius="0.007059" length="0.018926"/></geometry></visual>
    <collision><origin xyz="-0.004276 0.003634 -0.007620" rpy="2.566711 -0.285816 -2.685594"/><geometry><cylinder radius="0.007059" length="0.018926"/></geometry></collision>
    <inertial><origin xyz="-0.004276 0.003634 -0.007620"/><mass value="0.01000"/><inertia ixx="1.4327e-06" ixy="0" ixz="0" iyy="1.4327e-06" iyz="0" izz="1.4327e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.002307 0.001139 0.003546" rpy="0.566308 -0.286938 -1.610436"/><geometry><cylinder radius="0.006445" length="0.008762"/></geometry></visual>
    <collision><origin xyz="-0.002307 0.001139 0.003546" rpy="0.566308 -0.286938 -1.610436"/><geometry><cylinder radius="0.006445" length="0.008762"/></geometry></collision>
    <inertial><origin xyz="-0.002307 0.001139 0.003546"/><mass value="0.01000"/><inertia ixx="3.0710e-07" ixy="0" ixz="0" iyy="3.0710e-07" iyz="0" izz="3.0710e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.002099" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005831"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002099" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005831"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002099"/><mass value="0.01000"/><inertia ixx="1.3601e-07" ixy="0" ixz="0" iyy="1.3601e-07" iyz="0" izz="1.3601e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.026647 -0.041619" rpy="-0.116337 0.197704 -0.278515"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.000598 -0.030124 0.037040" rpy="0.059450 -0.221287 0.260357"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.000598 -0.030124 0.037040" rpy="0.059450 -0.221287 0.260357"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.032405 0.010422 -0.098457" rpy="-2.310466 -1.321645 -2.736270"/>
    <axis xyz="0.097231 -0.337146 0.936418"/>
    <limit lower="0.00000" upper="0.84292" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.266731 -0.192968 0.829344"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03166" upper="1.08955" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.045274" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04311" upper="1.13277" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.01700" offset="-0.02531"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.071850 -0.044197" rpy="1.570796 -0.000000 0.107564"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.27540" upper="0.27540" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65253" upper="0.02734" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.032197" rpy="2.696621 0.468874 -2.878574"/>
    <axis xyz="0.861399 0.422495 -0.281941"/>
    <limit lower="-0.63959" upper="-0.03959" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.008552 0.007267 -0.015239" rpy="-2.199039 -1.028187 1.427491"/>
    <axis xyz="-0.038009 -0.958362 0.283017"/>
    <limit lower="-0.10852" upper="0.60219" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.004614 0.002277 0.007092" rpy="0.566308 -0.286938 -1.610436"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.22258" upper="0.49048" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.86260" offset="-0.07897"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.004199" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
