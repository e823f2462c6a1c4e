<?xml version="1.0"?>
<robot name="proc_row_9000335">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.050042" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045629" length="0.100084"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050042" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045629" length="0.100084"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050042"/><mass value="0.30000"/><inertia ixx="1.2020e-03" ixy="0" ixz="0" iyy="1.2020e-03" iyz="0" izz="1.2020e-03"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="1.086748 -0.374327 0.945388"/><geometry><sphere radius="0.006965"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="1.086748 -0.374327 0.945388"/><geometry><sphere radius="0.006965"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="9.7035e-08" ixy="0" ixz="0" iyy="9.7035e-08" iyz="0" izz="9.7035e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.005182 0.013691 0.011609" rpy="0.271702 -0.869734 -1.558564"/><geometry><box size="0.013931 0.013931 0.037366"/></geometry></visual>
    <collision><origin xyz="-0.005182 0.013691 0.011609" rpy="0.271702 -0.869734 -1.558564"/><geometry><box size="0.013931 0.013931 0.037366"/></geometry></collision>
    <inertial><origin xyz="-0.005182 0.013691 0.011609"/><mass value="0.01000"/><inertia ixx="1.3962e-06" ixy="0" ixz="0" iyy="1.3962e-06" iyz="0" izz="1.3962e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015238" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012816 0.012816 0.030476"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015238" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012816 0.012816 0.030476"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015238"/><mass value="0.01000"/><inertia ixx="9.2876e-07" ixy="0" ixz="0" iyy="9.2876e-07" iyz="0" izz="9.2876e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000011 -0.001992 0.002190" rpy="0.736547 -0.050717 0.050327"/><geometry><sphere radius="0.005921"/></geometry></visual>
    <collision><origin xyz="-0.000011 -0.001992 0.002190" rpy="0.736547 -0.050717 0.050327"/><geometry><sphere radius="0.005921"/></geometry></collision>
    <inertial><origin xyz="-0.000011 -0.001992 0.002190"/><mass value="0.00400"/><inertia ixx="5.6086e-08" ixy="0" ixz="0" iyy="5.6086e-08" iyz="0" izz="5.6086e-08"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006332"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006332"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.0194e-08" ixy="0" ixz="0" iyy="8.0194e-08" iyz="0" izz="8.0194e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.027725" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012664 0.012664 0.055450"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.027725" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012664 0.012664 0.055450"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.027725"/><mass value="0.01000"/><inertia ixx="3.0747e-06" ixy="0" ixz="0" iyy="3.0747e-06" iyz="0" izz="3.0747e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.001638 0.004199 -0.014984" rpy="2.901403 0.168065 -2.914217"/><geometry><box size="0.011651 0.011651 0.031294"/></geometry></visual>
    <collision><origin xyz="0.001638 0.004199 -0.014984" rpy="2.901403 0.168065 -2.914217"/><geometry><box size="0.011651 0.011651 0.031294"/></geometry></collision>
    <inertial><origin xyz="0.001638 0.004199 -0.014984"/><mass value="0.01000"/><inertia ixx="9.7930e-07" ixy="0" ixz="0" iyy="9.7930e-07" iyz="0" izz="9.7930e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.847767 -1.217490 -0.251826"/><geometry><sphere radius="0.006332"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.847767 -1.217490 -0.251826"/><geometry><sphere radius="0.006332"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.0194e-08" ixy="0" ixz="0" iyy="8.0194e-08" iyz="0" izz="8.0194e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016252" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012664 0.012664 0.032504"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016252" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012664 0.012664 0.032504"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016252"/><mass value="0.01000"/><inertia ixx="1.0565e-06" ixy="0" ixz="0" iyy="1.0565e-06" iyz="0" izz="1.0565e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015960" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011651 0.011651 0.031919"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015960" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011651 0.011651 0.031919"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015960"/><mass value="0.01000"/><inertia ixx="1.0188e-06" ixy="0" ixz="0" iyy="1.0188e-06" iyz="0" izz="1.0188e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.008973" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010638 0.010638 0.017946"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008973" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010638 0.010638 0.017946"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008973"/><mass value="0.01000"/><inertia ixx="3.2205e-07" ixy="0" ixz="0" iyy="3.2205e-07" iyz="0" izz="3.2205e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.006821" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006821"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006821" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006821"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006821"/><mass value="0.01000"/><inertia ixx="1.8612e-07" ixy="0" ixz="0" iyy="1.8612e-07" iyz="0" izz="1.8612e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.037592 -0.063775 0.034971" rpy="-3.129387 -0.602558 -2.700935"/>
    <axis xyz="0.566752 -0.010055 -0.823827"/>
    <limit lower="-1.01644" upper="1.01644" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.360067 -0.739922 2.870739"/>
    <axis xyz="-0.007890 0.644982 -0.764157"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.010364 0.027381 0.023218" rpy="0.271702 -0.869734 -1.558564"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.000000 0.000000 0.030476" rpy="-0.737956 0.003715 -0.071338"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.024707 -0.003354 0.108417" rpy="0.000000 -0.006003 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.38469" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.055450" rpy="2.868333 -0.104858 -2.879459"/>
    <axis xyz="0.960534 0.222246 0.167275"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.003275 0.008399 -0.029967" rpy="2.901403 0.168065 -2.914217"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.024707 -0.006271 0.108417" rpy="2.988064 -1.135833 0.058564"/>
    <axis xyz="-0.024663 0.994661 0.100208"/>
    <limit lower="-0.42565" upper="0.42565" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.847767 -1.217490 -0.251826"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01402" upper="0.87371" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.032504" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67417" upper="-0.00236" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.031919" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01943" upper="0.76990" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.017946" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77830" upper="0.12346" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.013643" rpy="-2.871772 0.824210 1.252932"/>
  </joint>
</robot>
