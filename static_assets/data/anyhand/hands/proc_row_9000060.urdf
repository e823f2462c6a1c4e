<?xml version="1.0"?>
<robot name="proc_row_9000060">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.024766 -0.034087 -0.003591" rpy="-1.697292 0.832286 -2.607023"/><geometry><box size="0.073051 0.020376 0.084574"/></geometry></visual>
    <collision><origin xyz="0.024766 -0.034087 -0.003591" rpy="-1.697292 0.832286 -2.607023"/><geometry><box size="0.073051 0.020376 0.084574"/></geometry></collision>
    <inertial><origin xyz="0.024766 -0.034087 -0.003591"/><mass value="0.30000"/><inertia ixx="2.1458e-04" ixy="0" ixz="0" iyy="2.1458e-04" iyz="0" izz="2.1458e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.004192 -0.003570 -0.004322" rpy="-2.262475 -0.253338 2.480982"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.004192 -0.003570 -0.004322" rpy="-2.262475 -0.253338 2.480982"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.004192 -0.003570 -0.004322"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006723"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006723"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.0401e-08" ixy="0" ixz="0" iyy="9.0401e-08" iyz="0" izz="9.0401e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.016313 -0.022016 0.000543" rpy="1.548519 -0.473559 -0.627531"/><geometry><box size="0.013446 0.013446 0.054813"/></geometry></visual>
    <collision><origin xyz="-0.016313 -0.022016 0.000543" rpy="1.548519 -0.473559 -0.627531"/><geometry><box size="0.013446 0.013446 0.054813"/></geometry></collision>
    <inertial><origin xyz="-0.016313 -0.022016 0.000543"/><mass value="0.01000"/><inertia ixx="3.0044e-06" ixy="0" ixz="0" iyy="3.0044e-06" iyz="0" izz="3.0044e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.014856" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006185" length="0.029713"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014856" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006185" length="0.029713"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014856"/><mass value="0.01000"/><inertia ixx="3.5314e-06" ixy="0" ixz="0" iyy="3.5314e-06" iyz="0" izz="3.5314e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023893" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012224 0.012224 0.047785"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023893" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012224 0.012224 0.047785"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023893"/><mass value="0.01000"/><inertia ixx="2.2835e-06" ixy="0" ixz="0" iyy="2.2835e-06" iyz="0" izz="2.2835e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.019725" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005623" length="0.039450"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019725" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005623" length="0.039450"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019725"/><mass value="0.01000"/><inertia ixx="6.2251e-06" ixy="0" ixz="0" iyy="6.2251e-06" iyz="0" izz="6.2251e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014593" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012224 0.012224 0.029186"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014593" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012224 0.012224 0.029186"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014593"/><mass value="0.01000"/><inertia ixx="8.5183e-07" ixy="0" ixz="0" iyy="8.5183e-07" iyz="0" izz="8.5183e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000176 0.000103 -0.011453" rpy="-3.123884 -0.001921 1.148945"/><geometry><box size="0.011246 0.011246 0.022909"/></geometry></visual>
    <collision><origin xyz="-0.000176 0.000103 -0.011453" rpy="-3.123884 -0.001921 1.148945"/><geometry><box size="0.011246 0.011246 0.022909"/></geometry></collision>
    <inertial><origin xyz="-0.000176 0.000103 -0.011453"/><mass value="0.01000"/><inertia ixx="5.2483e-07" ixy="0" ixz="0" iyy="5.2483e-07" iyz="0" izz="5.2483e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007764" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010268 0.010268 0.015527"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007764" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010268 0.010268 0.015527"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007764"/><mass value="0.01000"/><inertia ixx="2.4109e-07" ixy="0" ixz="0" iyy="2.4109e-07" iyz="0" izz="2.4109e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.006737" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.004645" length="0.013474"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006737" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.004645" length="0.013474"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006737"/><mass value="0.01000"/><inertia ixx="7.2615e-07" ixy="0" ixz="0" iyy="7.2615e-07" iyz="0" izz="7.2615e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.031565" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012224 0.012224 0.063130"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031565" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012224 0.012224 0.063130"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031565"/><mass value="0.01000"/><inertia ixx="3.9855e-06" ixy="0" ixz="0" iyy="3.9855e-06" iyz="0" izz="3.9855e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.046306 0.059974 -0.015148" rpy="-2.556540 0.031247 -0.468352"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.020636 -0.015539 -0.008958" rpy="-0.272857 -1.399987 1.788061"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="0.046422 -0.000910 0.009539" rpy="-1.535458 0.728672 -1.884486"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.61204" upper="0.61204" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.546123 0.637546 -0.458972"/>
    <axis xyz="0.720397 -0.522532 0.456057"/>
    <limit lower="-0.09516" upper="1.08638" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.032626 -0.044032 0.001087" rpy="1.548519 -0.473559 -0.627531"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.38148" upper="-0.00286" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.011168 -0.048261 0.053594" rpy="-0.704850 -0.307786 2.528525"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.047785" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.039450" rpy="0.303061 -0.029574 -1.831814"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.007094 -0.034217 0.059459" rpy="-0.712105 -0.333287 2.551548"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06048" upper="0.64625" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.029186" rpy="3.132588 0.015369 1.148893"/>
    <axis xyz="0.409449 0.912331 0.001921"/>
    <limit lower="0.07625" upper="0.64414" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.66204" offset="0.16630"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000352 0.000206 -0.022905" rpy="-3.123884 -0.001921 1.148945"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.88105" upper="-0.27238" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.71975" offset="-0.36591"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.015527" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61230" upper="0.09395" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.85783" offset="-0.00794"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.013474" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="-0.027478 -0.021980 0.063136" rpy="-0.712065 -0.333154 2.551427"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13427" upper="1.41100" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.063130" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
