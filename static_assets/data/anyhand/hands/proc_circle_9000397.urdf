<?xml version="1.0"?>
<robot name="proc_circle_9000397">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.079347" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017765" length="0.158693"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.079347" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017765" length="0.158693"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.079347"/><mass value="0.50000"/><inertia ixx="5.0367e-03" ixy="0" ixz="0" iyy="5.0367e-03" iyz="0" izz="5.0367e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.010805 -0.012360 -0.010294" rpy="-2.429393 -0.792838 3.113055"/><geometry><box size="0.100053 0.100053 0.038755"/></geometry></visual>
    <collision><origin xyz="-0.010805 -0.012360 -0.010294" rpy="-2.429393 -0.792838 3.113055"/><geometry><box size="0.100053 0.100053 0.038755"/></geometry></collision>
    <inertial><origin xyz="-0.010805 -0.012360 -0.010294"/><mass value="0.30000"/><inertia ixx="3.0032e-04" ixy="0" ixz="0" iyy="3.0032e-04" iyz="0" izz="3.0032e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.276171 -0.490412 0.169347"/><geometry><sphere radius="0.010220"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.276171 -0.490412 0.169347"/><geometry><sphere radius="0.010220"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0888e-07" ixy="0" ixz="0" iyy="2.0888e-07" iyz="0" izz="2.0888e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.003174 -0.011750 -0.001903" rpy="-1.770042 0.675127 2.752226"/><geometry><box size="0.020439 0.020439 0.024638"/></geometry></visual>
    <collision><origin xyz="-0.003174 -0.011750 -0.001903" rpy="-1.770042 0.675127 2.752226"/><geometry><box size="0.020439 0.020439 0.024638"/></geometry></collision>
    <inertial><origin xyz="-0.003174 -0.011750 -0.001903"/><mass value="0.01000"/><inertia ixx="6.0703e-07" ixy="0" ixz="0" iyy="6.0703e-07" iyz="0" izz="6.0703e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010408" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018804 0.018804 0.020816"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010408" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018804 0.018804 0.020816"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010408"/><mass value="0.01000"/><inertia ixx="4.3331e-07" ixy="0" ixz="0" iyy="4.3331e-07" iyz="0" izz="4.3331e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008415" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008584" length="0.016830"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008415" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008584" length="0.016830"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008415"/><mass value="0.01000"/><inertia ixx="1.1330e-06" ixy="0" ixz="0" iyy="1.1330e-06" iyz="0" izz="1.1330e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.008155" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015534 0.015534 0.016310"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008155" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015534 0.015534 0.016310"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008155"/><mass value="0.01000"/><inertia ixx="2.6601e-07" ixy="0" ixz="0" iyy="2.6601e-07" iyz="0" izz="2.6601e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010220"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010220"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0888e-07" ixy="0" ixz="0" iyy="2.0888e-07" iyz="0" izz="2.0888e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.033834" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020439 0.020439 0.067669"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.033834" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020439 0.020439 0.067669"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.033834"/><mass value="0.01000"/><inertia ixx="4.5791e-06" ixy="0" ixz="0" iyy="4.5791e-06" iyz="0" izz="4.5791e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010220"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010220"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0888e-07" ixy="0" ixz="0" iyy="2.0888e-07" iyz="0" izz="2.0888e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.003761 -0.001048 0.013665" rpy="-0.206514 -0.187950 1.114276"/><geometry><cylinder radius="0.010220" length="0.028423"/></geometry></visual>
    <collision><origin xyz="-0.003761 -0.001048 0.013665" rpy="-0.206514 -0.187950 1.114276"/><geometry><cylinder radius="0.010220" length="0.028423"/></geometry></collision>
    <inertial><origin xyz="-0.003761 -0.001048 0.013665"/><mass value="0.01000"/><inertia ixx="3.2316e-06" ixy="0" ixz="0" iyy="3.2316e-06" iyz="0" izz="3.2316e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005161 -0.002681 0.007719" rpy="-0.088980 0.640407 -2.810640"/><geometry><cylinder radius="0.009402" length="0.019329"/></geometry></visual>
    <collision><origin xyz="-0.005161 -0.002681 0.007719" rpy="-0.088980 0.640407 -2.810640"/><geometry><cylinder radius="0.009402" length="0.019329"/></geometry></collision>
    <inertial><origin xyz="-0.005161 -0.002681 0.007719"/><mass value="0.01000"/><inertia ixx="1.4945e-06" ixy="0" ixz="0" iyy="1.4945e-06" iyz="0" izz="1.4945e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.003890 -0.006786 0.004664" rpy="-1.030140 -0.099571 2.561452"/><geometry><cylinder radius="0.008584" length="0.018214"/></geometry></visual>
    <collision><origin xyz="-0.003890 -0.006786 0.004664" rpy="-1.030140 -0.099571 2.561452"/><geometry><cylinder radius="0.008584" length="0.018214"/></geometry></collision>
    <inertial><origin xyz="-0.003890 -0.006786 0.004664"/><mass value="0.01000"/><inertia ixx="1.3270e-06" ixy="0" ixz="0" iyy="1.3270e-06" iyz="0" izz="1.3270e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010220"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010220"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0888e-07" ixy="0" ixz="0" iyy="2.0888e-07" iyz="0" izz="2.0888e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.017328" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010220" length="0.034656"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017328" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010220" length="0.034656"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017328"/><mass value="0.01000"/><inertia ixx="4.8041e-06" ixy="0" ixz="0" iyy="4.8041e-06" iyz="0" izz="4.8041e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.005619" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018804 0.018804 0.011238"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005619" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018804 0.018804 0.011238"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005619"/><mass value="0.01000"/><inertia ixx="3.5359e-07" ixy="0" ixz="0" iyy="3.5359e-07" iyz="0" izz="3.5359e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.005521" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017169 0.017169 0.011043"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005521" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017169 0.017169 0.011043"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005521"/><mass value="0.01000"/><inertia ixx="2.9477e-07" ixy="0" ixz="0" iyy="2.9477e-07" iyz="0" izz="2.9477e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.002216 0.000885 -0.003491" rpy="-2.847334 0.530226 0.159688"/><geometry><cylinder radius="0.007767" length="0.008457"/></geometry></visual>
    <collision><origin xyz="-0.002216 0.000885 -0.003491" rpy="-2.847334 0.530226 0.159688"/><geometry><cylinder radius="0.007767" length="0.008457"/></geometry></collision>
    <inertial><origin xyz="-0.002216 0.000885 -0.003491"/><mass value="0.01000"/><inertia ixx="2.8610e-07" ixy="0" ixz="0" iyy="2.8610e-07" iyz="0" izz="2.8610e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010220"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010220"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0888e-07" ixy="0" ixz="0" iyy="2.0888e-07" iyz="0" izz="2.0888e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.031479" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.020439 0.020439 0.062957"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.031479" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.020439 0.020439 0.062957"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.031479"/><mass value="0.01000"/><inertia ixx="3.9636e-06" ixy="0" ixz="0" iyy="3.9636e-06" iyz="0" izz="3.9636e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.017130" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018804 0.018804 0.034260"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.017130" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018804 0.018804 0.034260"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.017130"/><mass value="0.01000"/><inertia ixx="1.1737e-06" ixy="0" ixz="0" iyy="1.1737e-06" iyz="0" izz="1.1737e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.001505 0.002379 0.004660" rpy="-0.540876 0.055352 -0.472015"/><geometry><cylinder radius="0.008584" length="0.010889"/></geometry></visual>
    <collision><origin xyz="0.001505 0.002379 0.004660" rpy="-0.540876 0.055352 -0.472015"/><geometry><cylinder radius="0.008584" length="0.010889"/></geometry></collision>
    <inertial><origin xyz="0.001505 0.002379 0.004660"/><mass value="0.01000"/><inertia ixx="4.7429e-07" ixy="0" ixz="0" iyy="4.7429e-07" iyz="0" izz="4.7429e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="0.876345 -0.591519 1.006814"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.930023 -0.476468 -1.047949"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.008790 0.032644 -0.050975" rpy="-1.189634 0.042760 2.889658"/>
    <axis xyz="0.172663 0.801941 -0.571907"/>
    <limit lower="0.00000" upper="0.32483" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.165793 0.673756 -2.071897"/>
    <axis xyz="-0.722198 0.296328 -0.624996"/>
    <limit lower="-0.47935" upper="0.83191" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.006348 -0.023500 -0.003807" rpy="-1.770042 0.675127 2.752226"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.62913" upper="-0.02913" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.020816" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.04420" upper="0.56366" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.016830" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.14643" upper="0.65548" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.026361 0.021166 -0.050975" rpy="2.872779 0.000000 2.247332"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.45094" upper="0.45094" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.26617" upper="1.47560" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.026748 -0.020675 -0.050975" rpy="3.111193 -0.000000 0.912784"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.33457" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.076558 0.267859 -1.105062"/>
    <axis xyz="0.433064 0.881784 0.186846"/>
    <limit lower="-0.34431" upper="0.89599" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.007523 -0.002096 0.027330" rpy="-0.190263 0.818966 -2.412220"/>
    <axis xyz="0.758338 0.260557 0.597522"/>
    <limit lower="-0.86564" upper="0.12635" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.010322 -0.005363 0.015438" rpy="-1.140268 -0.182303 0.738702"/>
    <axis xyz="0.832243 -0.545427 -0.099407"/>
    <limit lower="-1.33575" upper="-0.07700" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="1.16811" offset="-0.27459"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.007780 -0.013572 0.009328" rpy="-1.030140 -0.099571 2.561452"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="-0.011582 -0.031761 -0.050975" rpy="2.977522 -0.000000 -0.349679"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.40668" upper="0.40668" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.86764" upper="0.30790" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.034656" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.74403" upper="0.09691" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.011238" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01513" upper="0.62582" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 -0.000000 0.011043" rpy="2.893222 0.551483 0.008647"/>
    <axis xyz="0.851717 0.137177 -0.505729"/>
    <limit lower="0.06621" upper="0.66621" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.004431 0.001771 -0.006982" rpy="0.554944 0.413687 -1.998770"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f4_spread"/>
    <origin xyz="-0.033408 0.005181 -0.050975" rpy="2.903325 -0.000000 -1.724653"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.24502" upper="0.24502" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49650" upper="0.90351" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 -0.000000 0.062957" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.82001" upper="0.11690" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.000000 -0.000000 0.034260" rpy="0.472070 -0.279995 0.388905"/>
    <axis xyz="0.889290 -0.453985 -0.055324"/>
    <limit lower="0.13430" upper="1.28738" effort="2" velocity="4"/>
    <mimic joint="f4_j2" multiplier="-1.12399" offset="0.31570"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_tip"/>
    <origin xyz="0.003009 0.004759 0.009320" rpy="-2.139946 0.650407 -2.920962"/>
  </joint>
</robot>
