<?xml version="1.0"?>
<robot name="proc_circle_9000201">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.061708" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013342" length="0.123415"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.061708" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013342" length="0.123415"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.061708"/><mass value="0.50000"/><inertia ixx="3.0463e-03" ixy="0" ixz="0" iyy="3.0463e-03" iyz="0" izz="3.0463e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.016988 -0.006153 -0.015472" rpy="-2.283673 0.104789 -2.008450"/><geometry><cylinder radius="0.049817" length="0.047575"/></geometry></visual>
    <collision><origin xyz="0.016988 -0.006153 -0.015472" rpy="-2.283673 0.104789 -2.008450"/><geometry><cylinder radius="0.049817" length="0.047575"/></geometry></collision>
    <inertial><origin xyz="0.016988 -0.006153 -0.015472"/><mass value="0.30000"/><inertia ixx="2.9781e-04" ixy="0" ixz="0" iyy="2.9781e-04" iyz="0" izz="2.9781e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016263" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018282 0.018282 0.032526"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016263" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018282 0.018282 0.032526"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016263"/><mass value="0.01000"/><inertia ixx="1.0579e-06" ixy="0" ixz="0" iyy="1.0579e-06" iyz="0" izz="1.0579e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.011912" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008410" length="0.023824"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011912" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008410" length="0.023824"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011912"/><mass value="0.01000"/><inertia ixx="2.2703e-06" ixy="0" ixz="0" iyy="2.2703e-06" iyz="0" izz="2.2703e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.011060" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015357 0.015357 0.022120"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011060" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015357 0.015357 0.022120"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011060"/><mass value="0.01000"/><inertia ixx="4.8929e-07" ixy="0" ixz="0" iyy="4.8929e-07" iyz="0" izz="4.8929e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.003620 -0.008135 -0.004798" rpy="2.778704 1.038645 0.737059"/><geometry><sphere radius="0.010114"/></geometry></visual>
    <collision><origin xyz="-0.003620 -0.008135 -0.004798" rpy="2.778704 1.038645 0.737059"/><geometry><sphere radius="0.010114"/></geometry></collision>
    <inertial><origin xyz="-0.003620 -0.008135 -0.004798"/><mass value="0.01000"/><inertia ixx="4.0920e-07" ixy="0" ixz="0" iyy="4.0920e-07" iyz="0" izz="4.0920e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003885" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007770"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003885" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007770"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003885"/><mass value="0.00400"/><inertia ixx="9.6593e-08" ixy="0" ixz="0" iyy="9.6593e-08" iyz="0" izz="9.6593e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.021310" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018282 0.018282 0.042621"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.021310" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018282 0.018282 0.042621"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.021310"/><mass value="0.01000"/><inertia ixx="1.8165e-06" ixy="0" ixz="0" iyy="1.8165e-06" iyz="0" izz="1.8165e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.014366" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016819 0.016819 0.028732"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014366" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016819 0.016819 0.028732"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014366"/><mass value="0.01000"/><inertia ixx="8.2552e-07" ixy="0" ixz="0" iyy="8.2552e-07" iyz="0" izz="8.2552e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008361" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008361"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008361" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008361"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008361"/><mass value="0.01000"/><inertia ixx="2.7960e-07" ixy="0" ixz="0" iyy="2.7960e-07" iyz="0" izz="2.7960e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003885" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007770"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003885" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007770"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003885"/><mass value="0.00400"/><inertia ixx="9.6593e-08" ixy="0" ixz="0" iyy="9.6593e-08" iyz="0" izz="9.6593e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.035813" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018282 0.018282 0.071625"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.035813" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018282 0.018282 0.071625"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.035813"/><mass value="0.01000"/><inertia ixx="5.1302e-06" ixy="0" ixz="0" iyy="5.1302e-06" iyz="0" izz="5.1302e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.025224" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009141" length="0.050449"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025224" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009141" length="0.050449"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025224"/><mass value="0.01000"/><inertia ixx="1.0180e-05" ixy="0" ixz="0" iyy="1.0180e-05" iyz="0" izz="1.0180e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.023443" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016819 0.016819 0.046886"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023443" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016819 0.016819 0.046886"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023443"/><mass value="0.01000"/><inertia ixx="2.1983e-06" ixy="0" ixz="0" iyy="2.1983e-06" iyz="0" izz="2.1983e-06"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.003762 0.017648 -0.008166" rpy="-2.373676 0.960489 -0.493660"/><geometry><box size="0.018282 0.018282 0.039612"/></geometry></visual>
    <collision><origin xyz="-0.003762 0.017648 -0.008166" rpy="-2.373676 0.960489 -0.493660"/><geometry><box size="0.018282 0.018282 0.039612"/></geometry></collision>
    <inertial><origin xyz="-0.003762 0.017648 -0.008166"/><mass value="0.01000"/><inertia ixx="1.5691e-06" ixy="0" ixz="0" iyy="1.5691e-06" iyz="0" izz="1.5691e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.003387 -0.005521 -0.007104" rpy="-2.475649 0.348914 -3.001780"/><geometry><cylinder radius="0.008410" length="0.019226"/></geometry></visual>
    <collision><origin xyz="0.003387 -0.005521 -0.007104" rpy="-2.475649 0.348914 -3.001780"/><geometry><cylinder radius="0.008410" length="0.019226"/></geometry></collision>
    <inertial><origin xyz="0.003387 -0.005521 -0.007104"/><mass value="0.01000"/><inertia ixx="1.4786e-06" ixy="0" ixz="0" iyy="1.4786e-06" iyz="0" izz="1.4786e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.008182" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007678" length="0.016364"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008182" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007678" length="0.016364"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008182"/><mass value="0.01000"/><inertia ixx="1.0711e-06" ixy="0" ixz="0" iyy="1.0711e-06" iyz="0" izz="1.0711e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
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
    <origin xyz="0.000000 0.000000 -0.002000" rpy="0.378488 0.795447 0.646202"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.053288 0.017573 -0.038750" rpy="2.871463 0.862388 2.826817"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.25324" upper="0.58866" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.032526" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63464" upper="0.18256" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.023824" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.13640" upper="0.55880" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.022120" rpy="-2.103656 0.366040 1.156715"/>
    <axis xyz="0.375695 0.341022 -0.861718"/>
    <limit lower="0.01718" upper="0.61718" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.007240 -0.016270 -0.009595" rpy="2.778704 1.038645 0.737059"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.066089 -0.009229 -0.014036" rpy="2.044607 0.307713 1.498944"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89033" upper="0.25097" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.042621" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.07376" upper="1.02369" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.028732" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86733" upper="0.09104" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.016721" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.044740 -0.046134 -0.022801" rpy="2.446684 -0.664217 0.488594"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.28793" upper="1.29020" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.022693 -0.042084 -0.048620" rpy="-2.884428 -0.771868 -0.932956"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17282" upper="1.09651" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.050449" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.20214" upper="1.07648" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.92854" offset="0.00833"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.025916 0.002985 -0.063003" rpy="-0.322444 -0.637794 -1.581453"/>
    <axis xyz="0.504691 -0.271574 -0.819472"/>
    <limit lower="-0.46947" upper="0.68701" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.007525 0.035296 -0.016331" rpy="0.027425 -0.615900 2.434249"/>
    <axis xyz="-0.930575 -0.130960 -0.341878"/>
    <limit lower="-0.38553" upper="0.42858" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="0.61748" offset="-0.04564"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.006773 -0.011042 -0.014207" rpy="-2.475649 0.348914 -3.001780"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.62044" upper="0.55147" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.92687" offset="0.06634"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.016364" rpy="-2.187908 -0.503046 2.984582"/>
  </joint>
</robot>
