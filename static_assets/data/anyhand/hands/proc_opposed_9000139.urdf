<?xml version="1.0"?>
<robot name="proc_opposed_9000139">
  <link name="palm">
    <visual><origin xyz="0.000855 0.006586 -0.018905" rpy="-2.810592 -0.068758 0.068235"/><geometry><box size="0.052421 0.070023 0.040075"/></geometry></visual>
    <collision><origin xyz="0.000855 0.006586 -0.018905" rpy="-2.810592 -0.068758 0.068235"/><geometry><box size="0.052421 0.070023 0.040075"/></geometry></collision>
    <inertial><origin xyz="0.000855 0.006586 -0.018905"/><mass value="0.30000"/><inertia ixx="1.4710e-04" ixy="0" ixz="0" iyy="1.4710e-04" iyz="0" izz="1.4710e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.016439" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021321 0.021321 0.032878"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016439" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021321 0.021321 0.032878"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016439"/><mass value="0.01000"/><inertia ixx="1.0810e-06" ixy="0" ixz="0" iyy="1.0810e-06" iyz="0" izz="1.0810e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.014839" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009808" length="0.029678"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014839" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009808" length="0.029678"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014839"/><mass value="0.01000"/><inertia ixx="3.5232e-06" ixy="0" ixz="0" iyy="3.5232e-06" iyz="0" izz="3.5232e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.006095 -0.009723 0.001343" rpy="-1.393606 -0.850710 -2.715480"/><geometry><cylinder radius="0.008955" length="0.023108"/></geometry></visual>
    <collision><origin xyz="0.006095 -0.009723 0.001343" rpy="-1.393606 -0.850710 -2.715480"/><geometry><cylinder radius="0.008955" length="0.023108"/></geometry></collision>
    <inertial><origin xyz="0.006095 -0.009723 0.001343"/><mass value="0.01000"/><inertia ixx="2.1359e-06" ixy="0" ixz="0" iyy="2.1359e-06" iyz="0" izz="2.1359e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019752" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010660" length="0.039505"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019752" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010660" length="0.039505"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019752"/><mass value="0.01000"/><inertia ixx="6.2425e-06" ixy="0" ixz="0" iyy="6.2425e-06" iyz="0" izz="6.2425e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.009986 -0.010046 -0.005007" rpy="2.307284 1.051619 1.449321"/><geometry><cylinder radius="0.009808" length="0.030047"/></geometry></visual>
    <collision><origin xyz="0.009986 -0.010046 -0.005007" rpy="2.307284 1.051619 1.449321"/><geometry><cylinder radius="0.009808" length="0.030047"/></geometry></collision>
    <inertial><origin xyz="0.009986 -0.010046 -0.005007"/><mass value="0.01000"/><inertia ixx="3.6113e-06" ixy="0" ixz="0" iyy="3.6113e-06" iyz="0" izz="3.6113e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.012476" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008955" length="0.024952"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012476" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008955" length="0.024952"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012476"/><mass value="0.01000"/><inertia ixx="2.4904e-06" ixy="0" ixz="0" iyy="2.4904e-06" iyz="0" izz="2.4904e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.024457" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010660" length="0.048914"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024457" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010660" length="0.048914"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024457"/><mass value="0.01000"/><inertia ixx="9.5704e-06" ixy="0" ixz="0" iyy="9.5704e-06" iyz="0" izz="9.5704e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.015505" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.015505"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015505" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.015505"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015505"/><mass value="0.01000"/><inertia ixx="9.6162e-07" ixy="0" ixz="0" iyy="9.6162e-07" iyz="0" izz="9.6162e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.016593" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010660" length="0.033187"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016593" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010660" length="0.033187"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016593"/><mass value="0.01000"/><inertia ixx="4.4054e-06" ixy="0" ixz="0" iyy="4.4054e-06" iyz="0" izz="4.4054e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.010222 -0.001303 0.010247" rpy="-0.764267 -0.215953 1.477716"/><geometry><box size="0.019615 0.019615 0.029065"/></geometry></visual>
    <collision><origin xyz="-0.010222 -0.001303 0.010247" rpy="-0.764267 -0.215953 1.477716"/><geometry><box size="0.019615 0.019615 0.029065"/></geometry></collision>
    <inertial><origin xyz="-0.010222 -0.001303 0.010247"/><mass value="0.01000"/><inertia ixx="8.4476e-07" ixy="0" ixz="0" iyy="8.4476e-07" iyz="0" izz="8.4476e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.011720" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008955" length="0.023440"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011720" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008955" length="0.023440"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011720"/><mass value="0.01000"/><inertia ixx="2.1978e-06" ixy="0" ixz="0" iyy="2.1978e-06" iyz="0" izz="2.1978e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.001609 -0.002949 -0.003040" rpy="2.307653 0.053189 -0.451287"/><geometry><sphere radius="0.009061"/></geometry></visual>
    <collision><origin xyz="-0.001609 -0.002949 -0.003040" rpy="2.307653 0.053189 -0.451287"/><geometry><sphere radius="0.009061"/></geometry></collision>
    <inertial><origin xyz="-0.001609 -0.002949 -0.003040"/><mass value="0.00400"/><inertia ixx="1.3137e-07" ixy="0" ixz="0" iyy="1.3137e-07" iyz="0" izz="1.3137e-07"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.072692 -0.330189 1.662636"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.020351 0.011550 -0.052735" rpy="3.023407 -0.000000 -1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91389" upper="0.38853" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.032878" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.44698" upper="0.23048" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.21118" offset="-0.29010"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.029678" rpy="-1.433542 -0.555680 -2.355802"/>
    <axis xyz="-0.600481 -0.272573 0.751749"/>
    <limit lower="-0.06724" upper="0.95454" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.70775" offset="0.25774"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.012190 -0.019446 0.002686" rpy="2.197624 -0.888637 1.890723"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.020351 -0.011550 -0.052735" rpy="3.056123 -0.000000 -1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11425" upper="0.46365" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.039505" rpy="-2.033178 -0.727100 1.490234"/>
    <axis xyz="-0.060124 -0.492509 0.868228"/>
    <limit lower="-1.01212" upper="0.19788" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.019973 -0.020091 -0.010014" rpy="2.307284 1.051619 1.449321"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73298" upper="0.01943" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.020351 0.011550 -0.052735" rpy="3.068704 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.37646" upper="0.40210" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.048914" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18789" upper="1.10945" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.031010" rpy="0.736281 1.035105 2.253188"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.020351 -0.011550 -0.052735" rpy="3.139776 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05819" upper="0.45252" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.033187" rpy="-0.126527 0.780155 -1.442722"/>
    <axis xyz="-0.090787 -0.972544 -0.214278"/>
    <limit lower="-1.19062" upper="0.06237" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.020444 -0.002607 0.020494" rpy="-0.764267 -0.215953 1.477716"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94509" upper="0.16090" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.023440" rpy="-2.371438 0.363058 -0.279207"/>
  </joint>
</robot>
