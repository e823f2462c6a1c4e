<?xml version="1.0"?>
<robot name="proc_row_9000231">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.041067" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081024 0.026614 0.082135"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041067" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081024 0.026614 0.082135"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041067"/><mass value="0.30000"/><inertia ixx="2.0238e-04" ixy="0" ixz="0" iyy="2.0238e-04" iyz="0" izz="2.0238e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006952"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006952"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.6652e-08" ixy="0" ixz="0" iyy="9.6652e-08" iyz="0" izz="9.6652e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.020066" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006952" length="0.040132"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020066" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006952" length="0.040132"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020066"/><mass value="0.01000"/><inertia ixx="6.4424e-06" ixy="0" ixz="0" iyy="6.4424e-06" iyz="0" izz="6.4424e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011201" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011201"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011201" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011201"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011201"/><mass value="0.01000"/><inertia ixx="5.0182e-07" ixy="0" ixz="0" iyy="5.0182e-07" iyz="0" izz="5.0182e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.013580 -0.007215 -0.016586" rpy="2.456897 0.328050 1.458317"/><geometry><box size="0.012639 0.012639 0.045235"/></geometry></visual>
    <collision><origin xyz="0.013580 -0.007215 -0.016586" rpy="2.456897 0.328050 1.458317"/><geometry><box size="0.012639 0.012639 0.045235"/></geometry></collision>
    <inertial><origin xyz="0.013580 -0.007215 -0.016586"/><mass value="0.01000"/><inertia ixx="2.0462e-06" ixy="0" ixz="0" iyy="2.0462e-06" iyz="0" izz="2.0462e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.010700" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011628 0.011628 0.021401"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010700" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011628 0.011628 0.021401"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010700"/><mass value="0.01000"/><inertia ixx="4.5800e-07" ixy="0" ixz="0" iyy="4.5800e-07" iyz="0" izz="4.5800e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009579" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010617 0.010617 0.019158"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009579" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010617 0.010617 0.019158"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009579"/><mass value="0.01000"/><inertia ixx="3.6704e-07" ixy="0" ixz="0" iyy="3.6704e-07" iyz="0" izz="3.6704e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.027132 -0.025618 0.007722" rpy="1.365208 0.121435 -0.839338"/><geometry><box size="0.012639 0.012639 0.076212"/></geometry></visual>
    <collision><origin xyz="-0.027132 -0.025618 0.007722" rpy="1.365208 0.121435 -0.839338"/><geometry><box size="0.012639 0.012639 0.076212"/></geometry></collision>
    <inertial><origin xyz="-0.027132 -0.025618 0.007722"/><mass value="0.01000"/><inertia ixx="5.8082e-06" ixy="0" ixz="0" iyy="5.8082e-06" iyz="0" izz="5.8082e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.001548 -0.018300 -0.016899" rpy="-2.534467 0.601576 2.373527"/><geometry><cylinder radius="0.006320" length="0.049914"/></geometry></visual>
    <collision><origin xyz="-0.001548 -0.018300 -0.016899" rpy="-2.534467 0.601576 2.373527"/><geometry><cylinder radius="0.006320" length="0.049914"/></geometry></collision>
    <inertial><origin xyz="-0.001548 -0.018300 -0.016899"/><mass value="0.01000"/><inertia ixx="9.9657e-06" ixy="0" ixz="0" iyy="9.9657e-06" iyz="0" izz="9.9657e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.024303" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005814" length="0.048606"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024303" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005814" length="0.048606"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024303"/><mass value="0.01000"/><inertia ixx="9.4503e-06" ixy="0" ixz="0" iyy="9.4503e-06" iyz="0" izz="9.4503e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.020637" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006320" length="0.041273"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020637" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006320" length="0.041273"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020637"/><mass value="0.01000"/><inertia ixx="6.8139e-06" ixy="0" ixz="0" iyy="6.8139e-06" iyz="0" izz="6.8139e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.007096" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005814" length="0.014192"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007096" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005814" length="0.014192"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007096"/><mass value="0.01000"/><inertia ixx="8.0560e-07" ixy="0" ixz="0" iyy="8.0560e-07" iyz="0" izz="8.0560e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.005392" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010617 0.010617 0.010783"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005392" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010617 0.010617 0.010783"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005392"/><mass value="0.01000"/><inertia ixx="1.1627e-07" ixy="0" ixz="0" iyy="1.1627e-07" iyz="0" izz="1.1627e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 0.000000 0.005044" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.004803" length="0.010088"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005044" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.004803" length="0.010088"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005044"/><mass value="0.01000"/><inertia ixx="4.0705e-07" ixy="0" ixz="0" iyy="4.0705e-07" iyz="0" izz="4.0705e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.013307 0.024640" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.036090 -0.006551 -0.042091" rpy="3.141593 -0.859907 3.141593"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.96220" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.16838" upper="-0.09383" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.040132" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.69297" upper="0.13423" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.027173 -0.065814 -0.011041" rpy="0.190634 -0.915042 -1.349807"/>
    <axis xyz="0.106257 0.940690 -0.322198"/>
    <limit lower="-0.00762" upper="1.01995" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.027161 -0.014429 -0.033171" rpy="2.456897 0.328050 1.458317"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01812" upper="-0.00451" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.021401" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92613" upper="0.13998" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.009058 -0.065814 -0.018697" rpy="0.049467 -0.233243 0.757697"/>
    <axis xyz="-0.663037 0.738720 0.121136"/>
    <limit lower="-1.01093" upper="-0.05965" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.054264 -0.051237 0.015444" rpy="1.112557 -0.545613 -0.068359"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.009058 -0.065814 -0.017865" rpy="2.479791 -0.932007 3.141151"/>
    <axis xyz="0.592987 -0.572779 0.565943"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.003097 -0.036600 -0.033797" rpy="-2.534467 0.601576 2.373527"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.027173 -0.065814 -0.014735" rpy="1.570796 -0.000000 0.051224"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02384" upper="0.66964" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.041273" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01893" upper="0.58107" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.014192" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15462" upper="0.67917" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.010783" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14670" upper="0.65372" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.010088" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
