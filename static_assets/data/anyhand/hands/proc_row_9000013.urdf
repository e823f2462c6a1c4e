<?xml version="1.0"?>
<robot name="proc_row_9000013">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.009014 0.037052 -0.013053" rpy="-2.163061 0.951917 -0.262699"/><geometry><box size="0.078536 0.015743 0.080610"/></geometry></visual>
    <collision><origin xyz="-0.009014 0.037052 -0.013053" rpy="-2.163061 0.951917 -0.262699"/><geometry><box size="0.078536 0.015743 0.080610"/></geometry></collision>
    <inertial><origin xyz="-0.009014 0.037052 -0.013053"/><mass value="0.30000"/><inertia ixx="1.9494e-04" ixy="0" ixz="0" iyy="1.9494e-04" iyz="0" izz="1.9494e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007196"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007196"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.0357e-07" ixy="0" ixz="0" iyy="1.0357e-07" iyz="0" izz="1.0357e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.025326" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014393 0.014393 0.050651"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025326" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014393 0.014393 0.050651"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025326"/><mass value="0.01000"/><inertia ixx="2.5656e-06" ixy="0" ixz="0" iyy="2.5656e-06" iyz="0" izz="2.5656e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.010859" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013241 0.013241 0.021719"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010859" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013241 0.013241 0.021719"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010859"/><mass value="0.01000"/><inertia ixx="4.7169e-07" ixy="0" ixz="0" iyy="4.7169e-07" iyz="0" izz="4.7169e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.005447 -0.004213 0.004934" rpy="-0.941457 0.145275 2.334200"/><geometry><cylinder radius="0.006045" length="0.016943"/></geometry></visual>
    <collision><origin xyz="-0.005447 -0.004213 0.004934" rpy="-0.941457 0.145275 2.334200"/><geometry><cylinder radius="0.006045" length="0.016943"/></geometry></collision>
    <inertial><origin xyz="-0.005447 -0.004213 0.004934"/><mass value="0.01000"/><inertia ixx="1.1483e-06" ixy="0" ixz="0" iyy="1.1483e-06" iyz="0" izz="1.1483e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.527850 -0.361543 1.399953"/><geometry><sphere radius="0.006542"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.527850 -0.361543 1.399953"/><geometry><sphere radius="0.006542"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5597e-08" ixy="0" ixz="0" iyy="8.5597e-08" iyz="0" izz="8.5597e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019667" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013084 0.013084 0.039334"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019667" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013084 0.013084 0.039334"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019667"/><mass value="0.01000"/><inertia ixx="1.5471e-06" ixy="0" ixz="0" iyy="1.5471e-06" iyz="0" izz="1.5471e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015266" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006019" length="0.030532"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015266" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006019" length="0.030532"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015266"/><mass value="0.01000"/><inertia ixx="3.7289e-06" ixy="0" ixz="0" iyy="3.7289e-06" iyz="0" izz="3.7289e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.010608 -0.000966 0.010433" rpy="-0.265796 0.759468 -0.467358"/><geometry><cylinder radius="0.005495" length="0.029820"/></geometry></visual>
    <collision><origin xyz="0.010608 -0.000966 0.010433" rpy="-0.265796 0.759468 -0.467358"/><geometry><cylinder radius="0.005495" length="0.029820"/></geometry></collision>
    <inertial><origin xyz="0.010608 -0.000966 0.010433"/><mass value="0.01000"/><inertia ixx="3.5569e-06" ixy="0" ixz="0" iyy="3.5569e-06" iyz="0" izz="3.5569e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006542"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006542"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5597e-08" ixy="0" ixz="0" iyy="8.5597e-08" iyz="0" izz="8.5597e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.021332" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006542" length="0.042665"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021332" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006542" length="0.042665"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021332"/><mass value="0.01000"/><inertia ixx="7.2811e-06" ixy="0" ixz="0" iyy="7.2811e-06" iyz="0" izz="7.2811e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014869" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012037 0.012037 0.029739"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014869" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012037 0.012037 0.029739"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014869"/><mass value="0.01000"/><inertia ixx="8.8438e-07" ixy="0" ixz="0" iyy="8.8438e-07" iyz="0" izz="8.8438e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006542"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006542"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5597e-08" ixy="0" ixz="0" iyy="8.5597e-08" iyz="0" izz="8.5597e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.012572" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006542" length="0.025145"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012572" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006542" length="0.025145"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012572"/><mass value="0.01000"/><inertia ixx="2.5291e-06" ixy="0" ixz="0" iyy="2.5291e-06" iyz="0" izz="2.5291e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.002216 0.001377 -0.008741" rpy="-2.904054 -0.167983 1.619249"/><geometry><cylinder radius="0.006019" length="0.018244"/></geometry></visual>
    <collision><origin xyz="-0.002216 0.001377 -0.008741" rpy="-2.904054 -0.167983 1.619249"/><geometry><cylinder radius="0.006019" length="0.018244"/></geometry></collision>
    <inertial><origin xyz="-0.002216 0.001377 -0.008741"/><mass value="0.01000"/><inertia ixx="1.3313e-06" ixy="0" ixz="0" iyy="1.3313e-06" iyz="0" izz="1.3313e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005363" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010991 0.010991 0.010726"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005363" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010991 0.010991 0.010726"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005363"/><mass value="0.01000"/><inertia ixx="1.2079e-07" ixy="0" ixz="0" iyy="1.2079e-07" iyz="0" izz="1.2079e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.001398 -0.004088 0.002064" rpy="1.096667 0.335400 0.162276"/><geometry><sphere radius="0.004972"/></geometry></visual>
    <collision><origin xyz="0.001398 -0.004088 0.002064" rpy="1.096667 0.335400 0.162276"/><geometry><sphere radius="0.004972"/></geometry></collision>
    <inertial><origin xyz="0.001398 -0.004088 0.002064"/><mass value="0.01000"/><inertia ixx="9.8882e-08" ixy="0" ixz="0" iyy="9.8882e-08" iyz="0" izz="9.8882e-08"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.019676 -0.074680 0.097992" rpy="3.088851 -0.229057 -0.402389"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.011687 0.019369 -0.011620" rpy="2.549328 0.951917 -0.262699"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.003479 0.042092 0.028359" rpy="0.396154 -0.574874 -3.126569"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-1.17254" upper="1.17254" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05540" upper="0.88032" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.050651" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63122" upper="0.14768" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.021719" rpy="-0.706797 0.698387 -2.675259"/>
    <axis xyz="-0.684101 0.714876 -0.144765"/>
    <limit lower="0.07254" upper="1.06756" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-1.14909" offset="0.29223"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.032313 0.086813 -0.006540" rpy="-2.024726 -0.521730 -0.272437"/>
    <axis xyz="0.821026 -0.322439 0.471116"/>
    <limit lower="-0.30918" upper="0.30918" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.527850 -0.361543 1.399953"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83570" upper="0.01861" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.039334" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01015" upper="-0.31490" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.69676" offset="-0.37786"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.030532" rpy="-0.092349 -0.791569 0.399359"/>
    <axis xyz="-0.647433 0.326725 0.688536"/>
    <limit lower="-0.71873" upper="-0.09870" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.60872" offset="-0.16002"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.021215 -0.001932 0.020866" rpy="1.882888 -0.429135 -2.931297"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.019791 0.082024 -0.028783" rpy="-2.135988 0.964351 -0.229609"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.26604" upper="0.26604" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05304" upper="1.41914" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.042665" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00505" upper="1.37453" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.92927" offset="0.00576"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.029739" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.004135 0.078664 -0.049133" rpy="-2.258206 0.898549 -0.381722"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.31006" upper="0.31006" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06259" upper="0.66259" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.025145" rpy="2.985387 0.245360 1.620043"/>
    <axis xyz="0.047752 -0.984767 -0.167194"/>
    <limit lower="-0.59305" upper="0.06842" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.004431 0.002753 -0.017482" rpy="-2.904054 -0.167983 1.619249"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73932" upper="0.05570" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.010726" rpy="-1.103162 -0.296364 0.226982"/>
    <axis xyz="0.931873 0.152562 -0.329147"/>
    <limit lower="-0.02509" upper="0.58991" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.002797 -0.008175 0.004129" rpy="-1.477312 1.121834 -2.194222"/>
  </joint>
</robot>
