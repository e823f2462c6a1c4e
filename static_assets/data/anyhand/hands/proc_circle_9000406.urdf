<?xml version="1.0"?>
<robot name="proc_circle_9000406">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.023441" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.049707" length="0.046882"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023441" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.049707" length="0.046882"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023441"/><mass value="0.30000"/><inertia ixx="2.9650e-04" ixy="0" ixz="0" iyy="2.9650e-04" iyz="0" izz="2.9650e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.050937" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007675" length="0.101875"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.050937" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007675" length="0.101875"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.050937"/><mass value="0.01000"/><inertia ixx="4.1514e-05" ixy="0" ixz="0" iyy="4.1514e-05" iyz="0" izz="4.1514e-05"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.027070" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015349 0.015349 0.054140"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.027070" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015349 0.015349 0.054140"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.027070"/><mass value="0.01000"/><inertia ixx="2.9311e-06" ixy="0" ixz="0" iyy="2.9311e-06" iyz="0" izz="2.9311e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.013851" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014121 0.014121 0.027701"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013851" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014121 0.014121 0.027701"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013851"/><mass value="0.01000"/><inertia ixx="7.6736e-07" ixy="0" ixz="0" iyy="7.6736e-07" iyz="0" izz="7.6736e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016726" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007675" length="0.033451"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016726" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007675" length="0.033451"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016726"/><mass value="0.01000"/><inertia ixx="4.4759e-06" ixy="0" ixz="0" iyy="4.4759e-06" iyz="0" izz="4.4759e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000601 -0.006429 0.006095" rpy="-0.725009 -0.410242 2.625341"/><geometry><cylinder radius="0.007061" length="0.017759"/></geometry></visual>
    <collision><origin xyz="-0.000601 -0.006429 0.006095" rpy="-0.725009 -0.410242 2.625341"/><geometry><cylinder radius="0.007061" length="0.017759"/></geometry></collision>
    <inertial><origin xyz="-0.000601 -0.006429 0.006095"/><mass value="0.01000"/><inertia ixx="1.2615e-06" ixy="0" ixz="0" iyy="1.2615e-06" iyz="0" izz="1.2615e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.003999 -0.002628 0.003442" rpy="0.553913 0.814043 -1.855356"/><geometry><cylinder radius="0.006447" length="0.011788"/></geometry></visual>
    <collision><origin xyz="-0.003999 -0.002628 0.003442" rpy="0.553913 0.814043 -1.855356"/><geometry><cylinder radius="0.006447" length="0.011788"/></geometry></collision>
    <inertial><origin xyz="-0.003999 -0.002628 0.003442"/><mass value="0.01000"/><inertia ixx="5.5586e-07" ixy="0" ixz="0" iyy="5.5586e-07" iyz="0" izz="5.5586e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000000 0.000000 0.004702" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005833" length="0.009404"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004702" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005833" length="0.009404"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004702"/><mass value="0.01000"/><inertia ixx="3.5378e-07" ixy="0" ixz="0" iyy="3.5378e-07" iyz="0" izz="3.5378e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.036717" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015349 0.015349 0.073433"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036717" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015349 0.015349 0.073433"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036717"/><mass value="0.01000"/><inertia ixx="5.3924e-06" ixy="0" ixz="0" iyy="5.3924e-06" iyz="0" izz="5.3924e-06"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.028585" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007675" length="0.057169"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028585" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007675" length="0.057169"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028585"/><mass value="0.01000"/><inertia ixx="1.3073e-05" ixy="0" ixz="0" iyy="1.3073e-05" iyz="0" izz="1.3073e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.013151 -0.004780 -0.004167" rpy="2.460360 -1.194579 0.368318"/><geometry><cylinder radius="0.007061" length="0.029199"/></geometry></visual>
    <collision><origin xyz="0.013151 -0.004780 -0.004167" rpy="2.460360 -1.194579 0.368318"/><geometry><cylinder radius="0.007061" length="0.029199"/></geometry></collision>
    <inertial><origin xyz="0.013151 -0.004780 -0.004167"/><mass value="0.01000"/><inertia ixx="3.4104e-06" ixy="0" ixz="0" iyy="3.4104e-06" iyz="0" izz="3.4104e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.011242" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.012893 0.012893 0.022483"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011242" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.012893 0.012893 0.022483"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011242"/><mass value="0.01000"/><inertia ixx="5.0551e-07" ixy="0" ixz="0" iyy="5.0551e-07" iyz="0" izz="5.0551e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.094229 -0.007449 0.006082" rpy="-2.459121 -0.076455 -2.327671"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.007122 0.035322 0.056557" rpy="-0.018231 0.000000 0.198974"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.67967" upper="0.34445" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.035820 0.003907 0.056557" rpy="-0.280763 -0.000000 1.462147"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.22506" upper="1.09978" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.054140" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.14582" upper="0.00680" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.027701" rpy="2.731705 -0.635813 1.774333"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.023771 -0.027079 0.056557" rpy="-0.262859 -0.000000 2.421155"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18017" upper="0.67054" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.033451" rpy="-0.812113 0.067777 -2.497007"/>
    <axis xyz="0.797513 -0.452665 -0.398832"/>
    <limit lower="-0.56823" upper="0.03177" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.001203 -0.012859 0.012190" rpy="-2.068240 1.340739 2.987052"/>
    <axis xyz="0.192743 0.658954 0.727069"/>
    <limit lower="-0.68346" upper="-0.08346" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.007998 -0.005255 0.006883" rpy="0.553913 0.814043 -1.855356"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03452" upper="0.69706" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-1.05262" offset="-0.07237"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.009404" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.024464 -0.026454 0.056557" rpy="-0.033653 -0.000000 -2.395255"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.05594" upper="0.25367" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.034354 0.010870 0.056557" rpy="-0.037825 -0.000000 -1.264357"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.33000" upper="0.37111" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.057169" rpy="-2.287771 -1.121506 -0.661312"/>
    <axis xyz="-0.342764 -0.132283 -0.930061"/>
    <limit lower="-1.29118" upper="0.47665" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="0.98044" offset="0.06280"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.026301 -0.009560 -0.008333" rpy="2.460360 -1.194579 0.368318"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06116" upper="1.30906" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.67480" offset="0.36158"/>
  </joint>
</robot>
