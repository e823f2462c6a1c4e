<?xml version="1.0"?>
<robot name="proc_row_9000375">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.035047" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012201" length="0.070095"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035047" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012201" length="0.070095"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035047"/><mass value="0.50000"/><inertia ixx="9.8266e-04" ixy="0" ixz="0" iyy="9.8266e-04" iyz="0" izz="9.8266e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.039133" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.060768 0.024836 0.078266"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039133" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.060768 0.024836 0.078266"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039133"/><mass value="0.30000"/><inertia ixx="1.8377e-04" ixy="0" ixz="0" iyy="1.8377e-04" iyz="0" izz="1.8377e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010327"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010327"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1329e-07" ixy="0" ixz="0" iyy="2.1329e-07" iyz="0" izz="2.1329e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.026531" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020654 0.020654 0.053063"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026531" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020654 0.020654 0.053063"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026531"/><mass value="0.01000"/><inertia ixx="2.8156e-06" ixy="0" ixz="0" iyy="2.8156e-06" iyz="0" izz="2.8156e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.002337 0.008661 0.000439" rpy="-1.304922 -1.383537 0.002153"/><geometry><cylinder radius="0.009501" length="0.017964"/></geometry></visual>
    <collision><origin xyz="-0.002337 0.008661 0.000439" rpy="-1.304922 -1.383537 0.002153"/><geometry><cylinder radius="0.009501" length="0.017964"/></geometry></collision>
    <inertial><origin xyz="-0.002337 0.008661 0.000439"/><mass value="0.01000"/><inertia ixx="1.2908e-06" ixy="0" ixz="0" iyy="1.2908e-06" iyz="0" izz="1.2908e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.006172 -0.005346 -0.001528" rpy="-1.818730 0.723781 2.118519"/><geometry><sphere radius="0.008675"/></geometry></visual>
    <collision><origin xyz="-0.006172 -0.005346 -0.001528" rpy="-1.818730 0.723781 2.118519"/><geometry><sphere radius="0.008675"/></geometry></collision>
    <inertial><origin xyz="-0.006172 -0.005346 -0.001528"/><mass value="0.01000"/><inertia ixx="3.0100e-07" ixy="0" ixz="0" iyy="3.0100e-07" iyz="0" izz="3.0100e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009388"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009388"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7627e-07" ixy="0" ixz="0" iyy="1.7627e-07" iyz="0" izz="1.7627e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.014722 0.014519 0.003114" rpy="-1.180784 -1.168291 -1.153946"/><geometry><box size="0.018776 0.018776 0.041821"/></geometry></visual>
    <collision><origin xyz="0.014722 0.014519 0.003114" rpy="-1.180784 -1.168291 -1.153946"/><geometry><box size="0.018776 0.018776 0.041821"/></geometry></collision>
    <inertial><origin xyz="0.014722 0.014519 0.003114"/><mass value="0.01000"/><inertia ixx="1.7490e-06" ixy="0" ixz="0" iyy="1.7490e-06" iyz="0" izz="1.7490e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016823" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017274 0.017274 0.033646"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016823" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017274 0.017274 0.033646"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016823"/><mass value="0.01000"/><inertia ixx="1.1321e-06" ixy="0" ixz="0" iyy="1.1321e-06" iyz="0" izz="1.1321e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.010428" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007886" length="0.020856"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010428" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007886" length="0.020856"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010428"/><mass value="0.01000"/><inertia ixx="1.7399e-06" ixy="0" ixz="0" iyy="1.7399e-06" iyz="0" izz="1.7399e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.399542 0.030513 -1.365343"/><geometry><sphere radius="0.009388"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.399542 0.030513 -1.365343"/><geometry><sphere radius="0.009388"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7627e-07" ixy="0" ixz="0" iyy="1.7627e-07" iyz="0" izz="1.7627e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.050134" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018776 0.018776 0.100269"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050134" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018776 0.018776 0.100269"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050134"/><mass value="0.01000"/><inertia ixx="1.0054e-05" ixy="0" ixz="0" iyy="1.0054e-05" iyz="0" izz="1.0054e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000278 0.003929 0.000639" rpy="-1.405486 -0.231381 -0.109002"/><geometry><sphere radius="0.007980"/></geometry></visual>
    <collision><origin xyz="0.000278 0.003929 0.000639" rpy="-1.405486 -0.231381 -0.109002"/><geometry><sphere radius="0.007980"/></geometry></collision>
    <inertial><origin xyz="0.000278 0.003929 0.000639"/><mass value="0.00400"/><inertia ixx="1.0189e-07" ixy="0" ixz="0" iyy="1.0189e-07" iyz="0" izz="1.0189e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.634337 -0.740399 0.366978"/>
    <axis xyz="-0.689047 -0.651178 0.318090"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.742553 -0.030853 -0.196700"/>
    <axis xyz="0.253236 0.805127 0.536322"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.005642 0.025878 0.007596" rpy="2.567900 0.878180 0.567599"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.012418 0.023480" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.026788 -0.030165 0.024431" rpy="-1.570796 -0.000000 2.143588"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.69196" upper="0.69196" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15181" upper="0.93901" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.053063" rpy="1.520113 0.263267 1.376772"/>
    <axis xyz="-0.186166 -0.000401 -0.982518"/>
    <limit lower="-0.80188" upper="0.13322" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.004675 0.017323 0.000879" rpy="2.237457 0.543811 -0.733065"/>
    <axis xyz="0.390198 -0.639693 0.662222"/>
    <limit lower="-0.82938" upper="-0.04667" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="0.73010" offset="-0.19393"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.015296 -0.002684 0.089654" rpy="0.000000 0.053598 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.41441" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.359500 -0.781112 1.345554"/>
    <axis xyz="-0.158602 0.358181 -0.920083"/>
    <limit lower="-0.88983" upper="-0.06591" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.029445 0.029038 0.006229" rpy="-1.180784 -1.168291 -1.153946"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07317" upper="0.83999" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.033646" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85662" upper="0.03928" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.020856" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.015296 0.000159 0.089654" rpy="-2.928263 0.715949 -1.255917"/>
    <axis xyz="0.717376 0.170557 -0.675486"/>
    <limit lower="-0.43198" upper="0.43198" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.399542 0.030513 -1.365343"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02342" upper="1.03827" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.100269" rpy="1.409534 -0.069847 0.245816"/>
  </joint>
</robot>
