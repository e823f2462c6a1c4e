<?xml version="1.0"?>
<robot name="proc_row_9000372">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.117654" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024346" length="0.235308"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.117654" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024346" length="0.235308"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.117654"/><mass value="0.50000"/><inertia ixx="1.1074e-02" ixy="0" ixz="0" iyy="1.1074e-02" iyz="0" izz="1.1074e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.042260 0.022724 -0.003002" rpy="1.728651 1.162382 2.209225"/><geometry><box size="0.076861 0.020554 0.096153"/></geometry></visual>
    <collision><origin xyz="0.042260 0.022724 -0.003002" rpy="1.728651 1.162382 2.209225"/><geometry><box size="0.076861 0.020554 0.096153"/></geometry></collision>
    <inertial><origin xyz="0.042260 0.022724 -0.003002"/><mass value="0.30000"/><inertia ixx="2.7736e-04" ixy="0" ixz="0" iyy="2.7736e-04" iyz="0" izz="2.7736e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.001970 -0.000849 0.003376" rpy="0.542270 0.171407 0.888181"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.001970 -0.000849 0.003376" rpy="0.542270 0.171407 0.888181"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.001970 -0.000849 0.003376"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.025089 0.015046 -0.002924" rpy="1.672511 -0.203320 -2.131596"/><geometry><box size="0.014885 0.014885 0.058801"/></geometry></visual>
    <collision><origin xyz="-0.025089 0.015046 -0.002924" rpy="1.672511 -0.203320 -2.131596"/><geometry><box size="0.014885 0.014885 0.058801"/></geometry></collision>
    <inertial><origin xyz="-0.025089 0.015046 -0.002924"/><mass value="0.01000"/><inertia ixx="3.4576e-06" ixy="0" ixz="0" iyy="3.4576e-06" iyz="0" izz="3.4576e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.007196 -0.004889 -0.010963" rpy="2.489560 0.170569 -0.755244"/><geometry><box size="0.013694 0.013694 0.027991"/></geometry></visual>
    <collision><origin xyz="-0.007196 -0.004889 -0.010963" rpy="2.489560 0.170569 -0.755244"/><geometry><box size="0.013694 0.013694 0.027991"/></geometry></collision>
    <inertial><origin xyz="-0.007196 -0.004889 -0.010963"/><mass value="0.01000"/><inertia ixx="7.8350e-07" ixy="0" ixz="0" iyy="7.8350e-07" iyz="0" izz="7.8350e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000701 0.001228 -0.002830" rpy="-3.028209 0.450321 -1.833345"/><geometry><sphere radius="0.006326"/></geometry></visual>
    <collision><origin xyz="0.000701 0.001228 -0.002830" rpy="-3.028209 0.450321 -1.833345"/><geometry><sphere radius="0.006326"/></geometry></collision>
    <inertial><origin xyz="0.000701 0.001228 -0.002830"/><mass value="0.00400"/><inertia ixx="6.4035e-08" ixy="0" ixz="0" iyy="6.4035e-08" iyz="0" izz="6.4035e-08"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.116795 0.155424 -2.434069"/><geometry><sphere radius="0.006766"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.116795 0.155424 -2.434069"/><geometry><sphere radius="0.006766"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.1559e-08" ixy="0" ixz="0" iyy="9.1559e-08" iyz="0" izz="9.1559e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.026331 0.007461 -0.014514" rpy="-2.162171 0.572790 0.945617"/><geometry><cylinder radius="0.006766" length="0.061957"/></geometry></visual>
    <collision><origin xyz="-0.026331 0.007461 -0.014514" rpy="-2.162171 0.572790 0.945617"/><geometry><cylinder radius="0.006766" length="0.061957"/></geometry></collision>
    <inertial><origin xyz="-0.026331 0.007461 -0.014514"/><mass value="0.01000"/><inertia ixx="1.5355e-05" ixy="0" ixz="0" iyy="1.5355e-05" iyz="0" izz="1.5355e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004563 0.003587 -0.000701" rpy="-1.707109 0.489283 -0.968975"/><geometry><sphere radius="0.006225"/></geometry></visual>
    <collision><origin xyz="0.004563 0.003587 -0.000701" rpy="-1.707109 0.489283 -0.968975"/><geometry><sphere radius="0.006225"/></geometry></collision>
    <inertial><origin xyz="0.004563 0.003587 -0.000701"/><mass value="0.01000"/><inertia ixx="1.5499e-07" ixy="0" ixz="0" iyy="1.5499e-07" iyz="0" izz="1.5499e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.002876" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005751"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002876" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005751"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002876"/><mass value="0.00400"/><inertia ixx="5.2921e-08" ixy="0" ixz="0" iyy="5.2921e-08" iyz="0" izz="5.2921e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006766"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006766"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.1559e-08" ixy="0" ixz="0" iyy="9.1559e-08" iyz="0" izz="9.1559e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.006979 0.002291 -0.021189" rpy="2.844527 0.154303 2.353334"/><geometry><cylinder radius="0.006766" length="0.044853"/></geometry></visual>
    <collision><origin xyz="0.006979 0.002291 -0.021189" rpy="2.844527 0.154303 2.353334"/><geometry><cylinder radius="0.006766" length="0.044853"/></geometry></collision>
    <inertial><origin xyz="0.006979 0.002291 -0.021189"/><mass value="0.01000"/><inertia ixx="8.0472e-06" ixy="0" ixz="0" iyy="8.0472e-06" iyz="0" izz="8.0472e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014027" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012450 0.012450 0.028054"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014027" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012450 0.012450 0.028054"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014027"/><mass value="0.01000"/><inertia ixx="7.8705e-07" ixy="0" ixz="0" iyy="7.8705e-07" iyz="0" izz="7.8705e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.002258" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005683" length="0.004516"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002258" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005683" length="0.004516"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002258"/><mass value="0.01000"/><inertia ixx="1.2921e-07" ixy="0" ixz="0" iyy="1.2921e-07" iyz="0" izz="1.2921e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.729671 -0.851973 2.994458"/><geometry><sphere radius="0.006766"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.729671 -0.851973 2.994458"/><geometry><sphere radius="0.006766"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.1559e-08" ixy="0" ixz="0" iyy="9.1559e-08" iyz="0" izz="9.1559e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.015033" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006766" length="0.030065"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015033" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006766" length="0.030065"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015033"/><mass value="0.01000"/><inertia ixx="3.6157e-06" ixy="0" ixz="0" iyy="3.6157e-06" iyz="0" izz="3.6157e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005531 -0.000043 0.008196" rpy="-0.321308 -0.508247 0.607705"/><geometry><box size="0.012450 0.012450 0.019776"/></geometry></visual>
    <collision><origin xyz="-0.005531 -0.000043 0.008196" rpy="-0.321308 -0.508247 0.607705"/><geometry><box size="0.012450 0.012450 0.019776"/></geometry></collision>
    <inertial><origin xyz="-0.005531 -0.000043 0.008196"/><mass value="0.01000"/><inertia ixx="3.9110e-07" ixy="0" ixz="0" iyy="3.9110e-07" iyz="0" izz="3.9110e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.007567" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005683" length="0.015135"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007567" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005683" length="0.015135"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007567"/><mass value="0.01000"/><inertia ixx="9.1622e-07" ixy="0" ixz="0" iyy="9.1622e-07" iyz="0" izz="9.1622e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.003878" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010284 0.010284 0.007757"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003878" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010284 0.010284 0.007757"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003878"/><mass value="0.01000"/><inertia ixx="1.0577e-07" ixy="0" ixz="0" iyy="1.0577e-07" iyz="0" izz="1.0577e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="2.934475 0.443327 0.619497"/><geometry><sphere radius="0.006766"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="2.934475 0.443327 0.619497"/><geometry><sphere radius="0.006766"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.1559e-08" ixy="0" ixz="0" iyy="9.1559e-08" iyz="0" izz="9.1559e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.007688 0.014685 -0.008383" rpy="-3.061959 -1.100987 1.963840"/><geometry><box size="0.013532 0.013532 0.037150"/></geometry></visual>
    <collision><origin xyz="-0.007688 0.014685 -0.008383" rpy="-3.061959 -1.100987 1.963840"/><geometry><box size="0.013532 0.013532 0.037150"/></geometry></collision>
    <inertial><origin xyz="-0.007688 0.014685 -0.008383"/><mass value="0.01000"/><inertia ixx="1.3802e-06" ixy="0" ixz="0" iyy="1.3802e-06" iyz="0" izz="1.3802e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000629 -0.006360 -0.010224" rpy="2.841698 -0.478745 -1.078186"/><geometry><box size="0.012450 0.012450 0.024114"/></geometry></visual>
    <collision><origin xyz="-0.000629 -0.006360 -0.010224" rpy="2.841698 -0.478745 -1.078186"/><geometry><box size="0.012450 0.012450 0.024114"/></geometry></collision>
    <inertial><origin xyz="-0.000629 -0.006360 -0.010224"/><mass value="0.01000"/><inertia ixx="5.8150e-07" ixy="0" ixz="0" iyy="5.8150e-07" iyz="0" izz="5.8150e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.005137 -0.005995 -0.000161" rpy="1.593310 -0.436281 0.698932"/><geometry><box size="0.011367 0.011367 0.015794"/></geometry></visual>
    <collision><origin xyz="0.005137 -0.005995 -0.000161" rpy="1.593310 -0.436281 0.698932"/><geometry><box size="0.011367 0.011367 0.015794"/></geometry></collision>
    <inertial><origin xyz="0.005137 -0.005995 -0.000161"/><mass value="0.01000"/><inertia ixx="2.4945e-07" ixy="0" ixz="0" iyy="2.4945e-07" iyz="0" izz="2.4945e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.028846 -0.012277" rpy="1.125361 0.426715 -1.833809"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.021103 0.022077 0.002230" rpy="-0.963237 0.428246 1.366673"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.035950 -0.020770 0.022569" rpy="-0.948248 1.354649 2.456459"/>
    <axis xyz="-0.520908 -0.829387 0.201922"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.050178 0.030092 -0.005848" rpy="-0.864653 0.264858 -1.513561"/>
    <axis xyz="-0.717538 0.675519 0.169743"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.014392 -0.009778 -0.021926" rpy="0.036540 0.775396 1.340131"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.099936 0.038045 0.014578" rpy="1.968197 -0.988741 0.591879"/>
    <axis xyz="0.390773 -0.242877 -0.887867"/>
    <limit lower="-0.42539" upper="0.42539" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.885833 0.658570 2.811449"/>
    <axis xyz="0.491834 0.681439 -0.541979"/>
    <limit lower="0.00429" upper="1.19224" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.052663 0.014922 -0.029028" rpy="-0.115899 0.383804 2.125702"/>
    <axis xyz="-0.499719 0.727590 0.469993"/>
    <limit lower="-1.59354" upper="0.02491" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.27822" offset="-0.01960"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.009126 0.007174 -0.001402" rpy="-1.707109 0.489283 -0.968975"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.093706 0.047907 0.001526" rpy="1.750630 1.160757 2.233182"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.34601" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.033870 -0.316446 2.393672"/>
    <axis xyz="-0.696704 0.700701 -0.153691"/>
    <limit lower="-0.08394" upper="0.87123" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.013958 0.004583 -0.042379" rpy="2.844527 0.154303 2.353334"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99296" upper="0.09212" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.028054" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.43236" upper="-0.10946" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.12702" offset="-0.26328"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.004516" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.092639 0.047520 -0.016420" rpy="-3.025337 -1.112891 2.006844"/>
    <axis xyz="0.758268 0.047556 0.650207"/>
    <limit lower="0.00000" upper="0.40253" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.729671 -0.851973 2.994458"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00076" upper="0.73384" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.030065" rpy="-0.005285 0.593654 -0.525189"/>
    <axis xyz="0.717191 0.498811 0.486647"/>
    <limit lower="-0.16667" upper="0.74640" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.011063 -0.000087 0.016392" rpy="-0.321308 -0.508247 0.607705"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77665" upper="0.05277" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.015135" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84744" upper="0.01921" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.086198 0.057801 -0.029272" rpy="-0.907166 0.405662 2.384584"/>
    <axis xyz="-0.640033 0.745554 -0.185761"/>
    <limit lower="-0.45031" upper="0.45031" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.558497 -0.651381 -0.830353"/>
    <axis xyz="0.173391 -0.418195 -0.891655"/>
    <limit lower="-0.92910" upper="0.02493" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.015377 0.029371 -0.016765" rpy="-0.518496 -0.444991 -2.836628"/>
    <axis xyz="0.419758 -0.782043 0.460665"/>
    <limit lower="0.08354" upper="0.99370" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.001258 -0.012720 -0.020448" rpy="1.077724 0.318347 -0.969565"/>
    <axis xyz="-0.693822 -0.583133 -0.422572"/>
    <limit lower="-0.85901" upper="0.15011" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.010274 -0.011991 -0.000322" rpy="0.543045 -0.494125 -1.526649"/>
  </joint>
</robot>
