<?xml version="1.0"?>
<robot name="proc_row_9000156">
  <link name="post">
    <visual><origin xyz="0.049957 -0.004398 0.072822" rpy="0.338548 -0.509159 2.428215"/><geometry><cylinder radius="0.017441" length="0.176839"/></geometry></visual>
    <collision><origin xyz="0.049957 -0.004398 0.072822" rpy="0.338548 -0.509159 2.428215"/><geometry><cylinder radius="0.017441" length="0.176839"/></geometry></collision>
    <inertial><origin xyz="0.049957 -0.004398 0.072822"/><mass value="0.50000"/><inertia ixx="6.2544e-03" ixy="0" ixz="0" iyy="6.2544e-03" iyz="0" izz="6.2544e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.035532 -0.029331 0.000393" rpy="-1.562184 -0.130970 -2.261998"/><geometry><box size="0.062938 0.030640 0.092152"/></geometry></visual>
    <collision><origin xyz="0.035532 -0.029331 0.000393" rpy="-1.562184 -0.130970 -2.261998"/><geometry><box size="0.062938 0.030640 0.092152"/></geometry></collision>
    <inertial><origin xyz="0.035532 -0.029331 0.000393"/><mass value="0.30000"/><inertia ixx="2.5476e-04" ixy="0" ixz="0" iyy="2.5476e-04" iyz="0" izz="2.5476e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.785495 -0.874906 0.592324"/><geometry><sphere radius="0.009841"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.785495 -0.874906 0.592324"/><geometry><sphere radius="0.009841"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9369e-07" ixy="0" ixz="0" iyy="1.9369e-07" iyz="0" izz="1.9369e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.017841" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019682 0.019682 0.035682"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017841" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019682 0.019682 0.035682"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017841"/><mass value="0.01000"/><inertia ixx="1.2732e-06" ixy="0" ixz="0" iyy="1.2732e-06" iyz="0" izz="1.2732e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.010957" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018107 0.018107 0.021913"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010957" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018107 0.018107 0.021913"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010957"/><mass value="0.01000"/><inertia ixx="4.8020e-07" ixy="0" ixz="0" iyy="4.8020e-07" iyz="0" izz="4.8020e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.007871" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008266" length="0.015741"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007871" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008266" length="0.015741"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007871"/><mass value="0.01000"/><inertia ixx="9.9113e-07" ixy="0" ixz="0" iyy="9.9113e-07" iyz="0" izz="9.9113e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.217581 -0.713350 1.010965"/><geometry><sphere radius="0.008946"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.217581 -0.713350 1.010965"/><geometry><sphere radius="0.008946"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6007e-07" ixy="0" ixz="0" iyy="1.6007e-07" iyz="0" izz="1.6007e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.038500 0.024616 -0.024948" rpy="2.175869 0.569039 -1.782956"/><geometry><box size="0.017893 0.017893 0.104128"/></geometry></visual>
    <collision><origin xyz="-0.038500 0.024616 -0.024948" rpy="2.175869 0.569039 -1.782956"/><geometry><box size="0.017893 0.017893 0.104128"/></geometry></collision>
    <inertial><origin xyz="-0.038500 0.024616 -0.024948"/><mass value="0.01000"/><inertia ixx="1.0843e-05" ixy="0" ixz="0" iyy="1.0843e-05" iyz="0" izz="1.0843e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000409 0.001180 0.003591" rpy="0.226286 -0.248655 -2.656510"/><geometry><sphere radius="0.007604"/></geometry></visual>
    <collision><origin xyz="0.000409 0.001180 0.003591" rpy="0.226286 -0.248655 -2.656510"/><geometry><sphere radius="0.007604"/></geometry></collision>
    <inertial><origin xyz="0.000409 0.001180 0.003591"/><mass value="0.00400"/><inertia ixx="9.2522e-08" ixy="0" ixz="0" iyy="9.2522e-08" iyz="0" izz="9.2522e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008946"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008946"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6007e-07" ixy="0" ixz="0" iyy="1.6007e-07" iyz="0" izz="1.6007e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.002531 -0.003547 -0.020905" rpy="-2.936096 -0.001886 -2.512769"/><geometry><cylinder radius="0.008946" length="0.042709"/></geometry></visual>
    <collision><origin xyz="0.002531 -0.003547 -0.020905" rpy="-2.936096 -0.001886 -2.512769"/><geometry><cylinder radius="0.008946" length="0.042709"/></geometry></collision>
    <inertial><origin xyz="0.002531 -0.003547 -0.020905"/><mass value="0.01000"/><inertia ixx="7.2963e-06" ixy="0" ixz="0" iyy="7.2963e-06" iyz="0" izz="7.2963e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012737" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.012737"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012737" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.012737"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012737"/><mass value="0.01000"/><inertia ixx="6.4891e-07" ixy="0" ixz="0" iyy="6.4891e-07" iyz="0" izz="6.4891e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008946"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008946"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6007e-07" ixy="0" ixz="0" iyy="1.6007e-07" iyz="0" izz="1.6007e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.007169 -0.015523 -0.000693" rpy="1.636253 0.902806 -0.381258"/><geometry><cylinder radius="0.008946" length="0.034224"/></geometry></visual>
    <collision><origin xyz="-0.007169 -0.015523 -0.000693" rpy="1.636253 0.902806 -0.381258"/><geometry><cylinder radius="0.008946" length="0.034224"/></geometry></collision>
    <inertial><origin xyz="-0.007169 -0.015523 -0.000693"/><mass value="0.01000"/><inertia ixx="4.6852e-06" ixy="0" ixz="0" iyy="4.6852e-06" iyz="0" izz="4.6852e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.015553" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016461 0.016461 0.031106"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015553" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016461 0.016461 0.031106"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015553"/><mass value="0.01000"/><inertia ixx="9.6760e-07" ixy="0" ixz="0" iyy="9.6760e-07" iyz="0" izz="9.6760e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.004727 -0.004553 -0.009026" rpy="-2.992769 0.613156 1.021494"/><geometry><cylinder radius="0.007515" length="0.022319"/></geometry></visual>
    <collision><origin xyz="-0.004727 -0.004553 -0.009026" rpy="-2.992769 0.613156 1.021494"/><geometry><cylinder radius="0.007515" length="0.022319"/></geometry></collision>
    <inertial><origin xyz="-0.004727 -0.004553 -0.009026"/><mass value="0.01000"/><inertia ixx="1.9926e-06" ixy="0" ixz="0" iyy="1.9926e-06" iyz="0" izz="1.9926e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000000 0.000000 0.008258" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006799" length="0.016516"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008258" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006799" length="0.016516"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008258"/><mass value="0.01000"/><inertia ixx="1.0911e-06" ixy="0" ixz="0" iyy="1.0911e-06" iyz="0" izz="1.0911e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000331 0.003549 0.001322" rpy="-0.757615 1.071530 0.655200"/><geometry><sphere radius="0.007604"/></geometry></visual>
    <collision><origin xyz="0.000331 0.003549 0.001322" rpy="-0.757615 1.071530 0.655200"/><geometry><sphere radius="0.007604"/></geometry></collision>
    <inertial><origin xyz="0.000331 0.003549 0.001322"/><mass value="0.00400"/><inertia ixx="9.2522e-08" ixy="0" ixz="0" iyy="9.2522e-08" iyz="0" izz="9.2522e-08"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008946"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008946"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6007e-07" ixy="0" ixz="0" iyy="1.6007e-07" iyz="0" izz="1.6007e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.017797" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008946" length="0.035594"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017797" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008946" length="0.035594"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017797"/><mass value="0.01000"/><inertia ixx="5.0676e-06" ixy="0" ixz="0" iyy="5.0676e-06" iyz="0" izz="5.0676e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013717" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016461 0.016461 0.027434"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013717" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016461 0.016461 0.027434"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013717"/><mass value="0.01000"/><inertia ixx="7.5265e-07" ixy="0" ixz="0" iyy="7.5265e-07" iyz="0" izz="7.5265e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.023466 -0.021785 -0.006248" rpy="-2.792267 0.637010 0.348367"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.041829 0.002051 0.033093" rpy="2.733179 -0.048060 1.723573"/>
    <axis xyz="-0.745245 0.628222 0.223489"/>
    <limit lower="0.00000" upper="1.13742" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.785495 -0.874906 0.592324"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03062" upper="-0.00956" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.035682" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01655" upper="0.18696" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.021913" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.14329" upper="1.48296" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-1.03004" offset="0.38587"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.089828 -0.053191 -0.004060" rpy="-0.658945 -0.014153 2.883340"/>
    <axis xyz="0.032936 0.703943 -0.709492"/>
    <limit lower="-0.44961" upper="0.44961" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.945258 -0.151809 -0.938525"/>
    <axis xyz="0.177390 0.823531 0.538823"/>
    <limit lower="-1.19762" upper="0.03784" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="-0.077001 0.049233 -0.049897" rpy="-2.301748 -0.861993 1.972033"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.082892 -0.061559 -0.001472" rpy="-1.564037 -0.131078 -2.247810"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.43470" upper="0.43470" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.973515 -0.118809 -2.522594"/>
    <axis xyz="0.808718 0.588193 -0.001886"/>
    <limit lower="-1.06945" upper="0.01014" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.005062 -0.007094 -0.041811" rpy="-2.936096 -0.001886 -2.512769"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.45907" upper="-0.00284" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.075788 -0.070159 -0.001056" rpy="-1.571878 -0.131247 -2.187879"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.49403" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.615432 0.432295 0.885138"/>
    <axis xyz="-0.574934 0.230475 0.785068"/>
    <limit lower="-0.67371" upper="0.13620" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.014339 -0.031045 -0.001387" rpy="1.636253 0.902806 -0.381258"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09093" upper="0.84104" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.031106" rpy="-2.674429 0.437394 1.079964"/>
    <axis xyz="-0.426985 -0.697523 0.575452"/>
    <limit lower="-0.82097" upper="0.01403" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.009454 -0.009105 -0.018052" rpy="-2.992769 0.613156 1.021494"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05044" upper="0.66214" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="-0.000000 0.000000 0.016516" rpy="1.214135 -0.087120 -1.179828"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.068888 -0.078477 0.001994" rpy="-1.556460 -0.130470 -2.305904"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.45178" upper="0.45178" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.035594" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.027434" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
