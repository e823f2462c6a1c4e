<?xml version="1.0"?>
<robot name="proc_row_9000411">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.048060" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.072358 0.028582 0.096120"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.048060" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.072358 0.028582 0.096120"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.048060"/><mass value="0.30000"/><inertia ixx="2.7717e-04" ixy="0" ixz="0" iyy="2.7717e-04" iyz="0" izz="2.7717e-04"/></inertial>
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
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009095"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009095"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6544e-07" ixy="0" ixz="0" iyy="1.6544e-07" iyz="0" izz="1.6544e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.001670 0.001115 0.010071" rpy="-0.050403 -0.190285 -0.328058"/><geometry><box size="0.018190 0.018190 0.020538"/></geometry></visual>
    <collision><origin xyz="-0.001670 0.001115 0.010071" rpy="-0.050403 -0.190285 -0.328058"/><geometry><box size="0.018190 0.018190 0.020538"/></geometry></collision>
    <inertial><origin xyz="-0.001670 0.001115 0.010071"/><mass value="0.01000"/><inertia ixx="4.2179e-07" ixy="0" ixz="0" iyy="4.2179e-07" iyz="0" izz="4.2179e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.010130" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008367" length="0.020261"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010130" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008367" length="0.020261"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010130"/><mass value="0.01000"/><inertia ixx="1.6420e-06" ixy="0" ixz="0" iyy="1.6420e-06" iyz="0" izz="1.6420e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.005293 0.001797 0.008097" rpy="0.165035 -0.583983 -3.107729"/><geometry><box size="0.015280 0.015280 0.019678"/></geometry></visual>
    <collision><origin xyz="0.005293 0.001797 0.008097" rpy="0.165035 -0.583983 -3.107729"/><geometry><box size="0.015280 0.015280 0.019678"/></geometry></collision>
    <inertial><origin xyz="0.005293 0.001797 0.008097"/><mass value="0.01000"/><inertia ixx="3.8723e-07" ixy="0" ixz="0" iyy="3.8723e-07" iyz="0" izz="3.8723e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.029251" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016537 0.016537 0.058502"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029251" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016537 0.016537 0.058502"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029251"/><mass value="0.01000"/><inertia ixx="3.4225e-06" ixy="0" ixz="0" iyy="3.4225e-06" iyz="0" izz="3.4225e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.024205" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007607" length="0.048410"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024205" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007607" length="0.048410"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024205"/><mass value="0.01000"/><inertia ixx="9.3742e-06" ixy="0" ixz="0" iyy="9.3742e-06" iyz="0" izz="9.3742e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.033536 0.006422 -0.018408" rpy="2.111550 -0.398035 1.531327"/><geometry><box size="0.016537 0.016537 0.077581"/></geometry></visual>
    <collision><origin xyz="0.033536 0.006422 -0.018408" rpy="2.111550 -0.398035 1.531327"/><geometry><box size="0.016537 0.016537 0.077581"/></geometry></collision>
    <inertial><origin xyz="0.033536 0.006422 -0.018408"/><mass value="0.01000"/><inertia ixx="6.0189e-06" ixy="0" ixz="0" iyy="6.0189e-06" iyz="0" izz="6.0189e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.018527 0.012013 -0.000308" rpy="-1.587436 -0.575036 -0.986477"/><geometry><box size="0.016537 0.016537 0.044166"/></geometry></visual>
    <collision><origin xyz="0.018527 0.012013 -0.000308" rpy="-1.587436 -0.575036 -0.986477"/><geometry><box size="0.016537 0.016537 0.044166"/></geometry></collision>
    <inertial><origin xyz="0.018527 0.012013 -0.000308"/><mass value="0.01000"/><inertia ixx="1.9506e-06" ixy="0" ixz="0" iyy="1.9506e-06" iyz="0" izz="1.9506e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005819 -0.005466 -0.003110" rpy="-1.955014 0.251742 2.224563"/><geometry><cylinder radius="0.007607" length="0.017135"/></geometry></visual>
    <collision><origin xyz="-0.005819 -0.005466 -0.003110" rpy="-1.955014 0.251742 2.224563"/><geometry><cylinder radius="0.007607" length="0.017135"/></geometry></collision>
    <inertial><origin xyz="-0.005819 -0.005466 -0.003110"/><mass value="0.01000"/><inertia ixx="1.1744e-06" ixy="0" ixz="0" iyy="1.1744e-06" iyz="0" izz="1.1744e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.042655" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016537 0.016537 0.085311"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042655" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016537 0.016537 0.085311"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042655"/><mass value="0.01000"/><inertia ixx="7.2779e-06" ixy="0" ixz="0" iyy="7.2779e-06" iyz="0" izz="7.2779e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000852 0.001833 0.011801" rpy="-0.064896 0.156820 1.611592"/><geometry><cylinder radius="0.007607" length="0.023945"/></geometry></visual>
    <collision><origin xyz="-0.000852 0.001833 0.011801" rpy="-0.064896 0.156820 1.611592"/><geometry><cylinder radius="0.007607" length="0.023945"/></geometry></collision>
    <inertial><origin xyz="-0.000852 0.001833 0.011801"/><mass value="0.01000"/><inertia ixx="2.2934e-06" ixy="0" ixz="0" iyy="2.2934e-06" iyz="0" izz="2.2934e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.014291 0.028836" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.014291 0.028836" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.029425 0.006152 -0.048191" rpy="3.141593 -0.552242 3.141593"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.64542" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.110246 0.163316 0.341901"/>
    <axis xyz="0.929583 -0.316390 0.189138"/>
    <limit lower="-0.18076" upper="0.80186" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.003339 0.002230 0.020141" rpy="-0.050403 -0.190285 -0.328058"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16013" upper="1.18170" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.020261" rpy="0.218358 -0.568046 2.994045"/>
    <axis xyz="0.833795 0.028246 -0.551352"/>
    <limit lower="-0.72234" upper="-0.05906" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.010587 0.003593 0.016194" rpy="0.165035 -0.583983 -3.107729"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.021520 -0.077552 -0.012404" rpy="1.570796 -0.000000 -0.085564"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04755" upper="1.19778" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.058502" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04792" upper="1.16426" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.048410" rpy="-2.265783 0.020259 -1.007018"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.007173 -0.077552 -0.018231" rpy="-0.419401 -0.525065 -1.422419"/>
    <axis xyz="0.036374 0.921106 0.387608"/>
    <limit lower="0.07417" upper="1.26581" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.067071 0.012844 -0.036815" rpy="2.111550 -0.398035 1.531327"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.007173 -0.077552 -0.013032" rpy="-2.637592 -0.290147 -1.049198"/>
    <axis xyz="-0.462914 0.699944 -0.543865"/>
    <limit lower="-1.27846" upper="0.11416" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.037054 0.024027 -0.000617" rpy="0.558831 0.745526 -2.922261"/>
    <axis xyz="0.589011 -0.768778 0.249091"/>
    <limit lower="-1.56609" upper="-0.19118" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.91547" offset="-0.34569"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.021520 -0.077552 -0.013620" rpy="1.570796 -0.000000 -0.077401"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01866" upper="1.53992" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.085311" rpy="0.154072 0.071213 -1.611193"/>
    <axis xyz="-0.040284 0.986907 -0.156178"/>
    <limit lower="0.18997" upper="1.95561" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.09492" offset="0.21953"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.001704 0.003665 0.023601" rpy="-2.949445 -0.194857 -2.886108"/>
  </joint>
</robot>
