<?xml version="1.0"?>
<robot name="proc_circle_9000476">
  <link name="palm">
    <visual><origin xyz="0.010650 0.008873 0.001279" rpy="-1.396671 -1.011902 -1.024170"/><geometry><box size="0.083368 0.083368 0.027841"/></geometry></visual>
    <collision><origin xyz="0.010650 0.008873 0.001279" rpy="-1.396671 -1.011902 -1.024170"/><geometry><box size="0.083368 0.083368 0.027841"/></geometry></collision>
    <inertial><origin xyz="0.010650 0.008873 0.001279"/><mass value="0.30000"/><inertia ixx="2.0851e-04" ixy="0" ixz="0" iyy="2.0851e-04" iyz="0" izz="2.0851e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.002826 -0.002467 -0.001389" rpy="-2.266280 -0.998146 -1.676749"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.002826 -0.002467 -0.001389" rpy="-2.266280 -0.998146 -1.676749"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.002826 -0.002467 -0.001389"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009207"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009207"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6953e-07" ixy="0" ixz="0" iyy="1.6953e-07" iyz="0" izz="1.6953e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.006056 -0.013045 0.018460" rpy="0.088172 -0.656831 1.861666"/><geometry><box size="0.018413 0.018413 0.046802"/></geometry></visual>
    <collision><origin xyz="0.006056 -0.013045 0.018460" rpy="0.088172 -0.656831 1.861666"/><geometry><box size="0.018413 0.018413 0.046802"/></geometry></collision>
    <inertial><origin xyz="0.006056 -0.013045 0.018460"/><mass value="0.01000"/><inertia ixx="2.1905e-06" ixy="0" ixz="0" iyy="2.1905e-06" iyz="0" izz="2.1905e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.007076 -0.017888 0.007669" rpy="1.190408 -0.072281 0.405554"/><geometry><box size="0.016940 0.016940 0.041417"/></geometry></visual>
    <collision><origin xyz="0.007076 -0.017888 0.007669" rpy="1.190408 -0.072281 0.405554"/><geometry><box size="0.016940 0.016940 0.041417"/></geometry></collision>
    <inertial><origin xyz="0.007076 -0.017888 0.007669"/><mass value="0.01000"/><inertia ixx="1.7154e-06" ixy="0" ixz="0" iyy="1.7154e-06" iyz="0" izz="1.7154e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.008209 -0.007015 -0.000913" rpy="-2.168276 1.420522 1.685715"/><geometry><box size="0.015467 0.015467 0.021673"/></geometry></visual>
    <collision><origin xyz="-0.008209 -0.007015 -0.000913" rpy="-2.168276 1.420522 1.685715"/><geometry><box size="0.015467 0.015467 0.021673"/></geometry></collision>
    <inertial><origin xyz="-0.008209 -0.007015 -0.000913"/><mass value="0.01000"/><inertia ixx="4.6972e-07" ixy="0" ixz="0" iyy="4.6972e-07" iyz="0" izz="4.6972e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009207"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009207"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6953e-07" ixy="0" ixz="0" iyy="1.6953e-07" iyz="0" izz="1.6953e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.028438 -0.004012 0.006693" rpy="-0.390983 -1.322785 -2.879700"/><geometry><box size="0.018413 0.018413 0.058977"/></geometry></visual>
    <collision><origin xyz="0.028438 -0.004012 0.006693" rpy="-0.390983 -1.322785 -2.879700"/><geometry><box size="0.018413 0.018413 0.058977"/></geometry></collision>
    <inertial><origin xyz="0.028438 -0.004012 0.006693"/><mass value="0.01000"/><inertia ixx="3.4783e-06" ixy="0" ixz="0" iyy="3.4783e-06" iyz="0" izz="3.4783e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.006264 0.022370 -0.000558" rpy="1.605775 -0.813967 2.843124"/><geometry><box size="0.016940 0.016940 0.046474"/></geometry></visual>
    <collision><origin xyz="0.006264 0.022370 -0.000558" rpy="1.605775 -0.813967 2.843124"/><geometry><box size="0.016940 0.016940 0.046474"/></geometry></collision>
    <inertial><origin xyz="0.006264 0.022370 -0.000558"/><mass value="0.01000"/><inertia ixx="2.1599e-06" ixy="0" ixz="0" iyy="2.1599e-06" iyz="0" izz="2.1599e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009207"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009207"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6953e-07" ixy="0" ixz="0" iyy="1.6953e-07" iyz="0" izz="1.6953e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.051191" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009207" length="0.102382"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.051191" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009207" length="0.102382"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.051191"/><mass value="0.01000"/><inertia ixx="4.1928e-05" ixy="0" ixz="0" iyy="4.1928e-05" iyz="0" izz="4.1928e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009207"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009207"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6953e-07" ixy="0" ixz="0" iyy="1.6953e-07" iyz="0" izz="1.6953e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.024514" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018413 0.018413 0.049029"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024514" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018413 0.018413 0.049029"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024514"/><mass value="0.01000"/><inertia ixx="2.4038e-06" ixy="0" ixz="0" iyy="2.4038e-06" iyz="0" izz="2.4038e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000340 0.011294 0.002850" rpy="-0.876960 -1.178374 -0.625181"/><geometry><box size="0.016940 0.016940 0.023306"/></geometry></visual>
    <collision><origin xyz="-0.000340 0.011294 0.002850" rpy="-0.876960 -1.178374 -0.625181"/><geometry><box size="0.016940 0.016940 0.023306"/></geometry></collision>
    <inertial><origin xyz="-0.000340 0.011294 0.002850"/><mass value="0.01000"/><inertia ixx="5.4319e-07" ixy="0" ixz="0" iyy="5.4319e-07" iyz="0" izz="5.4319e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.307826 -0.527348 -1.941044"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.046922 0.004785 0.001116" rpy="-0.958021 -1.439473 -1.649355"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.25998" upper="0.25998" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.615168 -0.261772 -1.808143"/>
    <axis xyz="-0.227114 0.758666 0.610610"/>
    <limit lower="-0.21919" upper="1.13958" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.012112 -0.026089 0.036920" rpy="-0.807806 -0.952119 1.439978"/>
    <axis xyz="-0.916485 -0.393498 -0.072218"/>
    <limit lower="-1.14645" upper="-0.01834" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.014152 -0.035775 0.015337" rpy="-1.802347 -0.328469 2.019225"/>
    <axis xyz="-0.017167 0.148722 -0.988730"/>
    <limit lower="-0.13916" upper="0.85714" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.028762 0.029964 -0.022376" rpy="-1.568441 0.174196 -0.859885"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.32213" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.540048 -1.302997 -2.681609"/>
    <axis xyz="-0.237107 -0.063556 0.969402"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.056875 -0.008024 0.013385" rpy="0.596297 0.695709 -1.122376"/>
    <axis xyz="-0.656263 0.201905 0.727017"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.012822 0.044891 0.006800" rpy="0.681390 1.418021 1.623031"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.28287" upper="0.28287" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.22240" upper="1.57896" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.102382" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.029245 0.021854 0.029882" rpy="1.325823 -0.072694 2.272191"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.25762" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.36766" upper="1.38548" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.049029" rpy="1.323624 0.029189 1.255365"/>
    <axis xyz="-0.310095 0.223814 -0.923985"/>
    <limit lower="-1.47960" upper="0.17865" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.000680 0.022588 0.005700" rpy="-0.797322 0.355335 -0.799659"/>
  </joint>
</robot>
