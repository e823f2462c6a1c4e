<?xml version="1.0"?>
<robot name="proc_circle_9000409">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.024424" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.105405 0.105405 0.048848"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024424" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.105405 0.105405 0.048848"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024424"/><mass value="0.30000"/><inertia ixx="3.3331e-04" ixy="0" ixz="0" iyy="3.3331e-04" iyz="0" izz="3.3331e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010846"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010846"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3528e-07" ixy="0" ixz="0" iyy="2.3528e-07" iyz="0" izz="2.3528e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023479" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010846" length="0.046957"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023479" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010846" length="0.046957"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023479"/><mass value="0.01000"/><inertia ixx="8.8199e-06" ixy="0" ixz="0" iyy="8.8199e-06" iyz="0" izz="8.8199e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016921" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009979" length="0.033843"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016921" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009979" length="0.033843"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016921"/><mass value="0.01000"/><inertia ixx="4.5813e-06" ixy="0" ixz="0" iyy="4.5813e-06" iyz="0" izz="4.5813e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010846"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010846"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3528e-07" ixy="0" ixz="0" iyy="2.3528e-07" iyz="0" izz="2.3528e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019695" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.021692 0.021692 0.039390"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019695" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.021692 0.021692 0.039390"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019695"/><mass value="0.01000"/><inertia ixx="1.5516e-06" ixy="0" ixz="0" iyy="1.5516e-06" iyz="0" izz="1.5516e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014258" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.019957 0.019957 0.028517"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014258" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.019957 0.019957 0.028517"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014258"/><mass value="0.01000"/><inertia ixx="8.1321e-07" ixy="0" ixz="0" iyy="8.1321e-07" iyz="0" izz="8.1321e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007849" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018222 0.018222 0.015698"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007849" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018222 0.018222 0.015698"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007849"/><mass value="0.01000"/><inertia ixx="3.3203e-07" ixy="0" ixz="0" iyy="3.3203e-07" iyz="0" izz="3.3203e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.004642" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008243"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004642" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008243"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004642"/><mass value="0.01000"/><inertia ixx="2.7180e-07" ixy="0" ixz="0" iyy="2.7180e-07" iyz="0" izz="2.7180e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010846"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010846"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3528e-07" ixy="0" ixz="0" iyy="2.3528e-07" iyz="0" izz="2.3528e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.012312" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021692 0.021692 0.024625"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012312" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021692 0.021692 0.024625"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012312"/><mass value="0.01000"/><inertia ixx="6.0638e-07" ixy="0" ixz="0" iyy="6.0638e-07" iyz="0" izz="6.0638e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.008238 -0.000379 -0.008689" rpy="-2.574386 0.535546 0.941354"/><geometry><box size="0.019957 0.019957 0.023960"/></geometry></visual>
    <collision><origin xyz="-0.008238 -0.000379 -0.008689" rpy="-2.574386 0.535546 0.941354"/><geometry><box size="0.019957 0.019957 0.023960"/></geometry></collision>
    <inertial><origin xyz="-0.008238 -0.000379 -0.008689"/><mass value="0.01000"/><inertia ixx="5.7406e-07" ixy="0" ixz="0" iyy="5.7406e-07" iyz="0" izz="5.7406e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 -0.000000 0.009328" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.018222 0.018222 0.018655"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009328" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.018222 0.018222 0.018655"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009328"/><mass value="0.01000"/><inertia ixx="3.4802e-07" ixy="0" ixz="0" iyy="3.4802e-07" iyz="0" izz="3.4802e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000525 -0.003868 -0.003786" rpy="2.758201 -0.721539 -1.157561"/><geometry><cylinder radius="0.008243" length="0.010876"/></geometry></visual>
    <collision><origin xyz="-0.000525 -0.003868 -0.003786" rpy="2.758201 -0.721539 -1.157561"/><geometry><cylinder radius="0.008243" length="0.010876"/></geometry></collision>
    <inertial><origin xyz="-0.000525 -0.003868 -0.003786"/><mass value="0.01000"/><inertia ixx="4.7314e-07" ixy="0" ixz="0" iyy="4.7314e-07" iyz="0" izz="4.7314e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.015685 -0.032243 -0.061694" rpy="3.124344 -0.000000 0.452763"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.43695" upper="0.43695" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.046957" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.033843" rpy="2.081101 0.518394 -0.184115"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.034067 -0.011184 -0.061694" rpy="3.006710 -0.000000 -1.253593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.45758" upper="0.45758" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.46036" upper="0.78934" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.039390" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06044" upper="0.72981" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.028517" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89974" upper="-0.06597" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.015698" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14504" upper="0.75297" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.009283" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.011689 0.033897 -0.061694" rpy="3.045102 -0.000000 2.809515"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.35298" upper="0.35298" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.46623" upper="0.56288" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.024625" rpy="-3.098021 0.758296 0.799125"/>
    <axis xyz="-0.506271 -0.695178 0.510311"/>
    <limit lower="-0.91841" upper="-0.04316" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.016477 -0.000758 -0.017378" rpy="-2.574386 0.535546 0.941354"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16152" upper="0.66106" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 0.000000 0.018655" rpy="-2.345569 0.096732 -1.263047"/>
    <axis xyz="-0.301498 0.687593 -0.660541"/>
    <limit lower="-0.63311" upper="-0.00599" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.001050 -0.007735 -0.007573" rpy="2.758201 -0.721539 -1.157561"/>
  </joint>
</robot>
