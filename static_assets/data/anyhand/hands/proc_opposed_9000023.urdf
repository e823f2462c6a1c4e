<?xml version="1.0"?>
<robot name="proc_opposed_9000023">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017354" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.075828 0.091108 0.034708"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017354" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.075828 0.091108 0.034708"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017354"/><mass value="0.30000"/><inertia ixx="2.4902e-04" ixy="0" ixz="0" iyy="2.4902e-04" iyz="0" izz="2.4902e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008131"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008131"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3221e-07" ixy="0" ixz="0" iyy="1.3221e-07" iyz="0" izz="1.3221e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.039936" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008131" length="0.079873"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039936" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008131" length="0.079873"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039936"/><mass value="0.01000"/><inertia ixx="2.5519e-05" ixy="0" ixz="0" iyy="2.5519e-05" iyz="0" izz="2.5519e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008612" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007480" length="0.017223"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008612" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007480" length="0.017223"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008612"/><mass value="0.01000"/><inertia ixx="1.1865e-06" ixy="0" ixz="0" iyy="1.1865e-06" iyz="0" izz="1.1865e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003455" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006911"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003455" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006911"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003455"/><mass value="0.00400"/><inertia ixx="7.6418e-08" ixy="0" ixz="0" iyy="7.6418e-08" iyz="0" izz="7.6418e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008131"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008131"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3221e-07" ixy="0" ixz="0" iyy="1.3221e-07" iyz="0" izz="1.3221e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.031551 -0.019169 -0.016460" rpy="-1.994588 0.139545 -2.179413"/><geometry><box size="0.016261 0.016261 0.080843"/></geometry></visual>
    <collision><origin xyz="0.031551 -0.019169 -0.016460" rpy="-1.994588 0.139545 -2.179413"/><geometry><box size="0.016261 0.016261 0.080843"/></geometry></collision>
    <inertial><origin xyz="0.031551 -0.019169 -0.016460"/><mass value="0.01000"/><inertia ixx="6.5355e-06" ixy="0" ixz="0" iyy="6.5355e-06" iyz="0" izz="6.5355e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.006048" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007480" length="0.012097"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006048" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007480" length="0.012097"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006048"/><mass value="0.01000"/><inertia ixx="5.8531e-07" ixy="0" ixz="0" iyy="5.8531e-07" iyz="0" izz="5.8531e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000201 -0.002277 0.005596" rpy="0.272693 -0.279161 0.866191"/><geometry><box size="0.013659 0.013659 0.012090"/></geometry></visual>
    <collision><origin xyz="0.000201 -0.002277 0.005596" rpy="0.272693 -0.279161 0.866191"/><geometry><box size="0.013659 0.013659 0.012090"/></geometry></collision>
    <inertial><origin xyz="0.000201 -0.002277 0.005596"/><mass value="0.01000"/><inertia ixx="1.8658e-07" ixy="0" ixz="0" iyy="1.8658e-07" iyz="0" izz="1.8658e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008131"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008131"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3221e-07" ixy="0" ixz="0" iyy="1.3221e-07" iyz="0" izz="1.3221e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.022897" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008131" length="0.045794"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022897" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008131" length="0.045794"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022897"/><mass value="0.01000"/><inertia ixx="8.3883e-06" ixy="0" ixz="0" iyy="8.3883e-06" iyz="0" izz="8.3883e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.016305" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014960 0.014960 0.032610"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016305" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014960 0.014960 0.032610"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016305"/><mass value="0.01000"/><inertia ixx="1.0634e-06" ixy="0" ixz="0" iyy="1.0634e-06" iyz="0" izz="1.0634e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.010458" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010458"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010458" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010458"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010458"/><mass value="0.01000"/><inertia ixx="4.3746e-07" ixy="0" ixz="0" iyy="4.3746e-07" iyz="0" izz="4.3746e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008131"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008131"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3221e-07" ixy="0" ixz="0" iyy="1.3221e-07" iyz="0" izz="1.3221e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.015933" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008131" length="0.031865"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015933" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008131" length="0.031865"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015933"/><mass value="0.01000"/><inertia ixx="4.0616e-06" ixy="0" ixz="0" iyy="4.0616e-06" iyz="0" izz="4.0616e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.010246" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014960 0.014960 0.020492"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010246" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014960 0.014960 0.020492"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010246"/><mass value="0.01000"/><inertia ixx="4.1992e-07" ixy="0" ixz="0" iyy="4.1992e-07" iyz="0" izz="4.1992e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.008647" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013659 0.013659 0.017295"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008647" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013659 0.013659 0.017295"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008647"/><mass value="0.01000"/><inertia ixx="2.9911e-07" ixy="0" ixz="0" iyy="2.9911e-07" iyz="0" izz="2.9911e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000011 -0.006485 0.001508" rpy="1.237556 -0.806041 0.243044"/><geometry><box size="0.012358 0.012358 0.013316"/></geometry></visual>
    <collision><origin xyz="-0.000011 -0.006485 0.001508" rpy="1.237556 -0.806041 0.243044"/><geometry><box size="0.012358 0.012358 0.013316"/></geometry></collision>
    <inertial><origin xyz="-0.000011 -0.006485 0.001508"/><mass value="0.01000"/><inertia ixx="1.7733e-07" ixy="0" ixz="0" iyy="1.7733e-07" iyz="0" izz="1.7733e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.003455" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006911"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003455" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006911"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003455"/><mass value="0.00400"/><inertia ixx="7.6418e-08" ixy="0" ixz="0" iyy="7.6418e-08" iyz="0" izz="7.6418e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.014067 -0.055324 0.053472" rpy="2.255019 0.066731 2.609134"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.025783 0.033423 0.044838" rpy="-0.010846 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.37001" upper="0.37001" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11988" upper="0.16589" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.079873" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09585" upper="0.97160" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.60334" offset="0.24593"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.017223" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.025783 0.033423 0.044838" rpy="-0.139846 -0.000000 0.000000"/>
    <axis xyz="0.000000 -0.000000 1.000000"/>
    <limit lower="-0.37001" upper="0.37001" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.280322 -0.895565 -2.703984"/>
    <axis xyz="-0.566176 -0.812465 -0.139092"/>
    <limit lower="-0.16589" upper="1.11988" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.063103 -0.038338 -0.032921" rpy="-1.994588 0.139545 -2.179413"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91255" upper="0.08995" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.012097" rpy="-0.386377 -0.033310 -0.898220"/>
    <axis xyz="0.622658 0.732373 0.275549"/>
    <limit lower="-0.10072" upper="0.88690" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000403 -0.004554 0.011193" rpy="-2.750998 -0.117635 2.979416"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.025783 -0.033423 0.044838" rpy="-0.243954 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.37001" upper="0.37001" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.22323" upper="1.13729" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.045794" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.22459" upper="1.36456" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.09454" offset="0.06975"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.032610" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.41259" upper="0.31216" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.19421" offset="-0.00443"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.020915" rpy="-0.954066 -0.168105 -2.787221"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.025783 -0.033423 0.044838" rpy="-0.010735 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.37001" upper="0.37001" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.62541" upper="0.30660" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.031865" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65227" upper="0.44770" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.07292" offset="0.06874"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.020492" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.12239" upper="0.07682" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.17939" offset="-0.33478"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.017295" rpy="-1.342338 0.001669 -0.833872"/>
    <axis xyz="-0.672012 -0.166622 -0.721552"/>
    <limit lower="-0.72541" upper="0.44128" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.14450" offset="0.04037"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_pad"/>
    <origin xyz="-0.000022 -0.012970 0.003016" rpy="1.237556 -0.806041 0.243044"/>
  </joint>
</robot>
