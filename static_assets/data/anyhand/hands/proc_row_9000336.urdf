<?xml version="1.0"?>
<robot name="proc_row_9000336">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.092194" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015465" length="0.184388"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.092194" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015465" length="0.184388"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.092194"/><mass value="0.50000"/><inertia ixx="6.7998e-03" ixy="0" ixz="0" iyy="6.7998e-03" iyz="0" izz="6.7998e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.022128 0.025302 -0.035673" rpy="-2.584433 0.540414 0.028286"/><geometry><box size="0.076007 0.029215 0.098028"/></geometry></visual>
    <collision><origin xyz="-0.022128 0.025302 -0.035673" rpy="-2.584433 0.540414 0.028286"/><geometry><box size="0.076007 0.029215 0.098028"/></geometry></collision>
    <inertial><origin xyz="-0.022128 0.025302 -0.035673"/><mass value="0.30000"/><inertia ixx="2.8829e-04" ixy="0" ixz="0" iyy="2.8829e-04" iyz="0" izz="2.8829e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000715 -0.003823 0.000933" rpy="0.419359 -1.312624 1.323592"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000715 -0.003823 0.000933" rpy="0.419359 -1.312624 1.323592"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000715 -0.003823 0.000933"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.019714" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007079" length="0.039429"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019714" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007079" length="0.039429"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019714"/><mass value="0.01000"/><inertia ixx="6.2185e-06" ixy="0" ixz="0" iyy="6.2185e-06" iyz="0" izz="6.2185e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.001463 -0.003046 -0.010687" rpy="2.837243 -0.034774 0.337417"/><geometry><cylinder radius="0.006513" length="0.022416"/></geometry></visual>
    <collision><origin xyz="0.001463 -0.003046 -0.010687" rpy="2.837243 -0.034774 0.337417"/><geometry><cylinder radius="0.006513" length="0.022416"/></geometry></collision>
    <inertial><origin xyz="0.001463 -0.003046 -0.010687"/><mass value="0.01000"/><inertia ixx="2.0100e-06" ixy="0" ixz="0" iyy="2.0100e-06" iyz="0" izz="2.0100e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003009" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006017"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003009" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006017"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003009"/><mass value="0.00400"/><inertia ixx="5.7934e-08" ixy="0" ixz="0" iyy="5.7934e-08" iyz="0" izz="5.7934e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.020768 -0.008608 0.008045" rpy="-1.218949 0.211999 2.040824"/><geometry><cylinder radius="0.006436" length="0.047754"/></geometry></visual>
    <collision><origin xyz="-0.020768 -0.008608 0.008045" rpy="-1.218949 0.211999 2.040824"/><geometry><cylinder radius="0.006436" length="0.047754"/></geometry></collision>
    <inertial><origin xyz="-0.020768 -0.008608 0.008045"/><mass value="0.01000"/><inertia ixx="9.1217e-06" ixy="0" ixz="0" iyy="9.1217e-06" iyz="0" izz="9.1217e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.006799 0.014018 -0.000281" rpy="-1.595587 0.754616 0.434638"/><geometry><box size="0.011842 0.011842 0.031164"/></geometry></visual>
    <collision><origin xyz="-0.006799 0.014018 -0.000281" rpy="-1.595587 0.754616 0.434638"/><geometry><box size="0.011842 0.011842 0.031164"/></geometry></collision>
    <inertial><origin xyz="-0.006799 0.014018 -0.000281"/><mass value="0.01000"/><inertia ixx="9.7121e-07" ixy="0" ixz="0" iyy="9.7121e-07" iyz="0" izz="9.7121e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.008158" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010812 0.010812 0.016316"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008158" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010812 0.010812 0.016316"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008158"/><mass value="0.01000"/><inertia ixx="2.6622e-07" ixy="0" ixz="0" iyy="2.6622e-07" iyz="0" izz="2.6622e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.006509" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006509"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006509" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006509"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006509"/><mass value="0.01000"/><inertia ixx="1.6946e-07" ixy="0" ixz="0" iyy="1.6946e-07" iyz="0" izz="1.6946e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.023921" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006436" length="0.047841"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023921" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006436" length="0.047841"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023921"/><mass value="0.01000"/><inertia ixx="9.1552e-06" ixy="0" ixz="0" iyy="9.1552e-06" iyz="0" izz="9.1552e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.017765 0.002969 0.001842" rpy="-1.426038 0.788109 1.508165"/><geometry><cylinder radius="0.005921" length="0.036210"/></geometry></visual>
    <collision><origin xyz="-0.017765 0.002969 0.001842" rpy="-1.426038 0.788109 1.508165"/><geometry><cylinder radius="0.005921" length="0.036210"/></geometry></collision>
    <inertial><origin xyz="-0.017765 0.002969 0.001842"/><mass value="0.01000"/><inertia ixx="5.2447e-06" ixy="0" ixz="0" iyy="5.2447e-06" iyz="0" izz="5.2447e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.030075" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006436" length="0.060150"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.030075" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006436" length="0.060150"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.030075"/><mass value="0.01000"/><inertia ixx="1.4472e-05" ixy="0" ixz="0" iyy="1.4472e-05" iyz="0" izz="1.4472e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018692" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005921" length="0.037384"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018692" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005921" length="0.037384"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018692"/><mass value="0.01000"/><inertia ixx="5.5901e-06" ixy="0" ixz="0" iyy="5.5901e-06" iyz="0" izz="5.5901e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.029408 -0.016608" rpy="-2.057866 0.250551 0.484777"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.016898 0.002675 -0.028027" rpy="2.794376 0.975214 2.455504"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.027977 0.033468 0.019571" rpy="0.815512 -0.027118 -2.451804"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.29173" upper="-0.02116" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.039429" rpy="-2.863898 -0.130879 0.313768"/>
    <axis xyz="-0.943043 -0.330850 -0.034767"/>
    <limit lower="-1.36566" upper="-0.18244" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.85255" offset="-0.21440"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="0.002925 -0.006093 -0.021373" rpy="2.837243 -0.034774 0.337417"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.069521 0.053701 -0.065067" rpy="-0.239521 -1.263505 -1.201245"/>
    <axis xyz="0.442772 -0.871596 0.210414"/>
    <limit lower="-0.58078" upper="0.09023" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.041535 -0.017216 0.016089" rpy="0.576043 -0.277952 1.340017"/>
    <axis xyz="0.660797 0.306773 -0.685009"/>
    <limit lower="0.08875" upper="0.68875" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.013599 0.028035 -0.000563" rpy="-1.595587 0.754616 0.434638"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00500" upper="0.59500" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.016316" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12945" upper="0.58886" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.013018" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.046837 0.059196 -0.075241" rpy="-2.608746 0.467739 -0.022011"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.047841" rpy="1.015637 1.376579 -1.340059"/>
    <axis xyz="0.044138 0.703805 -0.709021"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.035529 0.005939 0.003684" rpy="2.558902 1.025976 -1.623152"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.025063 0.061547 -0.087079" rpy="-2.585406 0.537803 0.026392"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12210" upper="1.04015" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.060150" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.88319" upper="-0.03307" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.64540" offset="-0.16187"/>
  </joint>
</robot>
