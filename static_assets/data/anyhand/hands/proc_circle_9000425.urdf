<?xml version="1.0"?>
<robot name="proc_circle_9000425">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.096574" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024320" length="0.193148"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.096574" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024320" length="0.193148"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.096574"/><mass value="0.50000"/><inertia ixx="7.4612e-03" ixy="0" ixz="0" iyy="7.4612e-03" iyz="0" izz="7.4612e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.002235 -0.021995 -0.001535" rpy="1.640689 -0.127925 -0.110187"/><geometry><cylinder radius="0.056537" length="0.044324"/></geometry></visual>
    <collision><origin xyz="-0.002235 -0.021995 -0.001535" rpy="1.640689 -0.127925 -0.110187"/><geometry><cylinder radius="0.056537" length="0.044324"/></geometry></collision>
    <inertial><origin xyz="-0.002235 -0.021995 -0.001535"/><mass value="0.30000"/><inertia ixx="3.8358e-04" ixy="0" ixz="0" iyy="3.8358e-04" iyz="0" izz="3.8358e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010613"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010613"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2525e-07" ixy="0" ixz="0" iyy="2.2525e-07" iyz="0" izz="2.2525e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.030361 -0.023020 0.011933" rpy="-1.181496 0.664167 2.467216"/><geometry><cylinder radius="0.010613" length="0.079853"/></geometry></visual>
    <collision><origin xyz="-0.030361 -0.023020 0.011933" rpy="-1.181496 0.664167 2.467216"/><geometry><cylinder radius="0.010613" length="0.079853"/></geometry></collision>
    <inertial><origin xyz="-0.030361 -0.023020 0.011933"/><mass value="0.01000"/><inertia ixx="2.5506e-05" ixy="0" ixz="0" iyy="2.5506e-05" iyz="0" izz="2.5506e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010613"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010613"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2525e-07" ixy="0" ixz="0" iyy="2.2525e-07" iyz="0" izz="2.2525e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.016128 0.004142 -0.011264" rpy="-2.183286 0.225783 1.163403"/><geometry><box size="0.021225 0.021225 0.040207"/></geometry></visual>
    <collision><origin xyz="-0.016128 0.004142 -0.011264" rpy="-2.183286 0.225783 1.163403"/><geometry><box size="0.021225 0.021225 0.040207"/></geometry></collision>
    <inertial><origin xyz="-0.016128 0.004142 -0.011264"/><mass value="0.01000"/><inertia ixx="1.6166e-06" ixy="0" ixz="0" iyy="1.6166e-06" iyz="0" izz="1.6166e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.008765 -0.010089 0.003075" rpy="-1.328200 -0.366763 2.337786"/><geometry><box size="0.019527 0.019527 0.027427"/></geometry></visual>
    <collision><origin xyz="-0.008765 -0.010089 0.003075" rpy="-1.328200 -0.366763 2.337786"/><geometry><box size="0.019527 0.019527 0.027427"/></geometry></collision>
    <inertial><origin xyz="-0.008765 -0.010089 0.003075"/><mass value="0.01000"/><inertia ixx="7.5226e-07" ixy="0" ixz="0" iyy="7.5226e-07" iyz="0" izz="7.5226e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007349" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008915" length="0.014698"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007349" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008915" length="0.014698"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007349"/><mass value="0.01000"/><inertia ixx="8.6418e-07" ixy="0" ixz="0" iyy="8.6418e-07" iyz="0" izz="8.6418e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.004707" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008066"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004707" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008066"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004707"/><mass value="0.01000"/><inertia ixx="2.6021e-07" ixy="0" ixz="0" iyy="2.6021e-07" iyz="0" izz="2.6021e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010613"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010613"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2525e-07" ixy="0" ixz="0" iyy="2.2525e-07" iyz="0" izz="2.2525e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.022995" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.021225 0.021225 0.045990"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.022995" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.021225 0.021225 0.045990"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.022995"/><mass value="0.01000"/><inertia ixx="2.1151e-06" ixy="0" ixz="0" iyy="2.1151e-06" iyz="0" izz="2.1151e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017277" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.017277"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017277" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.017277"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017277"/><mass value="0.01000"/><inertia ixx="1.1940e-06" ixy="0" ixz="0" iyy="1.1940e-06" iyz="0" izz="1.1940e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010613"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010613"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.2525e-07" ixy="0" ixz="0" iyy="2.2525e-07" iyz="0" izz="2.2525e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.037112" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021225 0.021225 0.074225"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037112" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021225 0.021225 0.074225"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037112"/><mass value="0.01000"/><inertia ixx="5.5093e-06" ixy="0" ixz="0" iyy="5.5093e-06" iyz="0" izz="5.5093e-06"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010613"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010613"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2525e-07" ixy="0" ixz="0" iyy="2.2525e-07" iyz="0" izz="2.2525e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.012035" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021225 0.021225 0.024069"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012035" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021225 0.021225 0.024069"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012035"/><mass value="0.01000"/><inertia ixx="5.7933e-07" ixy="0" ixz="0" iyy="5.7933e-07" iyz="0" izz="5.7933e-07"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 -0.000000 0.009970" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019527 0.019527 0.019940"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009970" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019527 0.019527 0.019940"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009970"/><mass value="0.01000"/><inertia ixx="3.9760e-07" ixy="0" ixz="0" iyy="3.9760e-07" iyz="0" izz="3.9760e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.008378" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017829 0.017829 0.016756"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008378" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017829 0.017829 0.016756"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008378"/><mass value="0.01000"/><inertia ixx="3.1788e-07" ixy="0" ixz="0" iyy="3.1788e-07" iyz="0" izz="3.1788e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="0.000000 0.000000 0.006827" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008066" length="0.013653"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006827" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008066" length="0.013653"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006827"/><mass value="0.01000"/><inertia ixx="7.4563e-07" ixy="0" ixz="0" iyy="7.4563e-07" iyz="0" izz="7.4563e-07"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.003242 0.001238 -0.002881" rpy="-3.135295 -0.877873 0.356511"/><geometry><sphere radius="0.009021"/></geometry></visual>
    <collision><origin xyz="0.003242 0.001238 -0.002881" rpy="-3.135295 -0.877873 0.356511"/><geometry><sphere radius="0.009021"/></geometry></collision>
    <inertial><origin xyz="0.003242 0.001238 -0.002881"/><mass value="0.00400"/><inertia ixx="1.3020e-07" ixy="0" ixz="0" iyy="1.3020e-07" iyz="0" izz="1.3020e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="1.501120 -0.101012 -1.435525"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.032315 -0.061153 0.007198" rpy="1.602666 1.279151 0.132140"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.41761" upper="0.41761" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.092580 0.863970 2.814824"/>
    <axis xyz="0.615059 -0.491680 0.616404"/>
    <limit lower="-1.02293" upper="0.49496" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.060722 -0.046041 0.023865" rpy="-1.181496 0.664167 2.467216"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.006941 -0.059166 0.035875" rpy="1.394236 -0.023114 -0.102861"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.41761" upper="0.41761" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.789246 0.931052 0.867355"/>
    <axis xyz="0.386161 0.894853 -0.223869"/>
    <limit lower="-0.49496" upper="1.02293" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.032256 0.008284 -0.022529" rpy="0.360568 -0.985798 -1.436637"/>
    <axis xyz="-0.647817 0.672118 0.358596"/>
    <limit lower="-0.18144" upper="0.65205" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.017530 -0.020178 0.006151" rpy="-1.328200 -0.366763 2.337786"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65819" upper="-0.05819" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.014698" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.05739" upper="0.73272" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.042930 -0.053725 0.010314" rpy="1.746980 -1.198485 -0.279998"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.41761" upper="0.41761" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49496" upper="1.02293" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.045990" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11006" upper="1.18333" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.034555" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.029372 -0.051885 -0.035790" rpy="-1.786627 -0.642394 3.092315"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.41761" upper="0.41761" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02293" upper="0.49496" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="0.015093 -0.056249 -0.038000" rpy="-1.697035 0.543654 2.998359"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.41761" upper="0.41761" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02293" upper="0.49496" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.000000 0.000000 0.024069" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02079" upper="0.62987" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.019940" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12357" upper="0.56852" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="-0.000000 -0.000000 0.016756" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.48926" upper="0.11074" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_pad"/>
    <origin xyz="0.000000 0.000000 0.013653" rpy="2.735835 -0.802062 0.533472"/>
  </joint>
</robot>
