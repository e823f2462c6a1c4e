<?xml version="1.0"?>
<robot name="proc_row_9000400">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.091092" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017006" length="0.182183"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.091092" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017006" length="0.182183"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.091092"/><mass value="0.50000"/><inertia ixx="6.6381e-03" ixy="0" ixz="0" iyy="6.6381e-03" iyz="0" izz="6.6381e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.027411 0.001867 0.022602" rpy="-0.551878 -0.728653 0.678244"/><geometry><box size="0.090564 0.020500 0.071153"/></geometry></visual>
    <collision><origin xyz="-0.027411 0.001867 0.022602" rpy="-0.551878 -0.728653 0.678244"/><geometry><box size="0.090564 0.020500 0.071153"/></geometry></collision>
    <inertial><origin xyz="-0.027411 0.001867 0.022602"/><mass value="0.30000"/><inertia ixx="2.4606e-04" ixy="0" ixz="0" iyy="2.4606e-04" iyz="0" izz="2.4606e-04"/></inertial>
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
  <link name="th_l1">
    <visual><origin xyz="0.003272 -0.008290 0.009719" rpy="0.702083 -0.264030 0.675141"/><geometry><cylinder radius="0.008011" length="0.026374"/></geometry></visual>
    <collision><origin xyz="0.003272 -0.008290 0.009719" rpy="0.702083 -0.264030 0.675141"/><geometry><cylinder radius="0.008011" length="0.026374"/></geometry></collision>
    <inertial><origin xyz="0.003272 -0.008290 0.009719"/><mass value="0.01000"/><inertia ixx="2.7823e-06" ixy="0" ixz="0" iyy="2.7823e-06" iyz="0" izz="2.7823e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009864" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007370" length="0.019727"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009864" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007370" length="0.019727"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009864"/><mass value="0.01000"/><inertia ixx="1.5566e-06" ixy="0" ixz="0" iyy="1.5566e-06" iyz="0" izz="1.5566e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.007561 0.000364 -0.001145" rpy="-1.949927 1.154639 -1.872166"/><geometry><box size="0.013458 0.013458 0.015311"/></geometry></visual>
    <collision><origin xyz="0.007561 0.000364 -0.001145" rpy="-1.949927 1.154639 -1.872166"/><geometry><box size="0.013458 0.013458 0.015311"/></geometry></collision>
    <inertial><origin xyz="0.007561 0.000364 -0.001145"/><mass value="0.01000"/><inertia ixx="2.3443e-07" ixy="0" ixz="0" iyy="2.3443e-07" iyz="0" izz="2.3443e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003405" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006809"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003405" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006809"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003405"/><mass value="0.00400"/><inertia ixx="7.4184e-08" ixy="0" ixz="0" iyy="7.4184e-08" iyz="0" izz="7.4184e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.001353 0.014644 -0.014011" rpy="-2.920877 -0.785659 1.355761"/><geometry><box size="0.014565 0.014565 0.040624"/></geometry></visual>
    <collision><origin xyz="-0.001353 0.014644 -0.014011" rpy="-2.920877 -0.785659 1.355761"/><geometry><box size="0.014565 0.014565 0.040624"/></geometry></collision>
    <inertial><origin xyz="-0.001353 0.014644 -0.014011"/><mass value="0.01000"/><inertia ixx="1.6503e-06" ixy="0" ixz="0" iyy="1.6503e-06" iyz="0" izz="1.6503e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011464" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013400 0.013400 0.022928"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011464" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013400 0.013400 0.022928"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011464"/><mass value="0.01000"/><inertia ixx="5.2567e-07" ixy="0" ixz="0" iyy="5.2567e-07" iyz="0" izz="5.2567e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.006414" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012235 0.012235 0.012829"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006414" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012235 0.012235 0.012829"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006414"/><mass value="0.01000"/><inertia ixx="1.6458e-07" ixy="0" ixz="0" iyy="1.6458e-07" iyz="0" izz="1.6458e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.003390 -0.000003 -0.002498" rpy="2.637926 0.826772 2.497743"/><geometry><box size="0.011069 0.011069 0.008423"/></geometry></visual>
    <collision><origin xyz="0.003390 -0.000003 -0.002498" rpy="2.637926 0.826772 2.497743"/><geometry><box size="0.011069 0.011069 0.008423"/></geometry></collision>
    <inertial><origin xyz="0.003390 -0.000003 -0.002498"/><mass value="0.01000"/><inertia ixx="1.2253e-07" ixy="0" ixz="0" iyy="1.2253e-07" iyz="0" izz="1.2253e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003095" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006190"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003095" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006190"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003095"/><mass value="0.00400"/><inertia ixx="6.1309e-08" ixy="0" ixz="0" iyy="6.1309e-08" iyz="0" izz="6.1309e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.035884" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007283" length="0.071767"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035884" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007283" length="0.071767"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035884"/><mass value="0.01000"/><inertia ixx="2.0602e-05" ixy="0" ixz="0" iyy="2.0602e-05" iyz="0" izz="2.0602e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.021346 -0.012250" rpy="1.988174 0.265550 0.924729"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.019136 0.010162 0.009552" rpy="-2.122675 -0.728653 0.678244"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.019136 0.010162 0.009552" rpy="-2.122675 -0.728653 0.678244"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.037759 0.008495 -0.039452" rpy="2.148215 -0.115795 -2.481916"/>
    <axis xyz="0.753567 0.603349 0.260973"/>
    <limit lower="0.01061" upper="0.84801" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.006543 -0.016580 0.019439" rpy="0.702083 -0.264030 0.675141"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73358" upper="0.12889" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.019727" rpy="2.834080 -1.413162 -2.440864"/>
    <axis xyz="-0.119993 -0.386030 -0.914649"/>
    <limit lower="-0.05269" upper="0.99385" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.015121 0.000728 -0.002291" rpy="-1.949927 1.154639 -1.872166"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.030600 -0.059090 -0.013415" rpy="-2.789130 -1.405137 0.509421"/>
    <axis xyz="0.150844 0.690641 0.707292"/>
    <limit lower="-0.15852" upper="0.61133" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.002706 0.029288 -0.028021" rpy="-2.920877 -0.785659 1.355761"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79707" upper="-0.08441" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.022928" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04241" upper="0.74645" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.012829" rpy="-3.140247 -0.935827 2.721844"/>
    <axis xyz="-0.541662 0.406541 -0.735749"/>
    <limit lower="0.01523" upper="0.91467" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="1.01341" offset="0.10821"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.006781 -0.000007 -0.004996" rpy="2.637926 0.826772 2.497743"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.030600 -0.059090 -0.009209" rpy="1.570796 -0.000000 -0.060904"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04766" upper="1.58185" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.071767" rpy="-2.429861 -0.820965 -0.556646"/>
  </joint>
</robot>
