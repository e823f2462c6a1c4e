<?xml version="1.0"?>
<robot name="proc_circle_9000241">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010378" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045406" length="0.020755"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010378" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045406" length="0.020755"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010378"/><mass value="0.30000"/><inertia ixx="2.4741e-04" ixy="0" ixz="0" iyy="2.4741e-04" iyz="0" izz="2.4741e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.021313" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009438" length="0.042625"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.021313" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009438" length="0.042625"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.021313"/><mass value="0.01000"/><inertia ixx="7.2676e-06" ixy="0" ixz="0" iyy="7.2676e-06" iyz="0" izz="7.2676e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.011120" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017367 0.017367 0.022239"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011120" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017367 0.017367 0.022239"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011120"/><mass value="0.01000"/><inertia ixx="4.9459e-07" ixy="0" ixz="0" iyy="4.9459e-07" iyz="0" izz="4.9459e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.005246 -0.005240 -0.002257" rpy="-1.868837 -0.129382 2.395251"/><geometry><sphere radius="0.007928"/></geometry></visual>
    <collision><origin xyz="-0.005246 -0.005240 -0.002257" rpy="-1.868837 -0.129382 2.395251"/><geometry><sphere radius="0.007928"/></geometry></collision>
    <inertial><origin xyz="-0.005246 -0.005240 -0.002257"/><mass value="0.01000"/><inertia ixx="2.5143e-07" ixy="0" ixz="0" iyy="2.5143e-07" iyz="0" izz="2.5143e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.004011" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008023"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004011" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008023"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004011"/><mass value="0.00400"/><inertia ixx="1.0298e-07" ixy="0" ixz="0" iyy="1.0298e-07" iyz="0" izz="1.0298e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016544" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.018877 0.018877 0.033088"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016544" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.018877 0.018877 0.033088"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016544"/><mass value="0.01000"/><inertia ixx="1.0948e-06" ixy="0" ixz="0" iyy="1.0948e-06" iyz="0" izz="1.0948e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.003540 -0.005403 -0.014641" rpy="-2.809595 0.254568 3.090722"/><geometry><cylinder radius="0.008683" length="0.032004"/></geometry></visual>
    <collision><origin xyz="0.003540 -0.005403 -0.014641" rpy="-2.809595 0.254568 3.090722"/><geometry><cylinder radius="0.008683" length="0.032004"/></geometry></collision>
    <inertial><origin xyz="0.003540 -0.005403 -0.014641"/><mass value="0.01000"/><inertia ixx="4.0971e-06" ixy="0" ixz="0" iyy="4.0971e-06" iyz="0" izz="4.0971e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.028254" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018877 0.018877 0.056509"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.028254" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018877 0.018877 0.056509"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.028254"/><mass value="0.01000"/><inertia ixx="3.1933e-06" ixy="0" ixz="0" iyy="3.1933e-06" iyz="0" izz="3.1933e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.016159" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017367 0.017367 0.032318"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.016159" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017367 0.017367 0.032318"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.016159"/><mass value="0.01000"/><inertia ixx="1.0444e-06" ixy="0" ixz="0" iyy="1.0444e-06" iyz="0" izz="1.0444e-06"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.019914 -0.022394 0.032194" rpy="-0.065786 -0.000000 -2.414737"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.27372" upper="1.01268" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.042625" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="0.02487" upper="0.82684" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.022239" rpy="-1.977488 0.743462 2.993214"/>
    <axis xyz="0.728042 -0.673282 -0.129021"/>
    <limit lower="-1.02694" upper="0.03278" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="-0.010492 -0.010480 -0.004514" rpy="-1.868837 -0.129382 2.395251"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.007733 0.028953 0.032194" rpy="-0.294759 -0.000000 -0.260999"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.27731" upper="1.46748" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.033088" rpy="-2.788083 -0.223039 3.007846"/>
    <axis xyz="0.966520 -0.049210 0.251828"/>
    <limit lower="-1.32927" upper="-0.10828" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.64248" offset="-0.33644"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.007079 -0.010805 -0.029281" rpy="-2.087849 0.652820 -0.058180"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.028127 -0.010341 0.032194" rpy="-0.124670 -0.000000 1.923113"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.48980" upper="0.18546" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.056509" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.77407" upper="0.15720" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.09312" offset="-0.09553"/>
  </joint>
</robot>
