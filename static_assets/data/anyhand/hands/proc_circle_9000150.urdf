<?xml version="1.0"?>
<robot name="proc_circle_9000150">
  <link name="post">
    <visual><origin xyz="0.070972 0.013053 -0.075586" rpy="-2.506482 0.454466 -1.926127"/><geometry><cylinder radius="0.024470" length="0.209004"/></geometry></visual>
    <collision><origin xyz="0.070972 0.013053 -0.075586" rpy="-2.506482 0.454466 -1.926127"/><geometry><cylinder radius="0.024470" length="0.209004"/></geometry></collision>
    <inertial><origin xyz="0.070972 0.013053 -0.075586"/><mass value="0.50000"/><inertia ixx="8.7365e-03" ixy="0" ixz="0" iyy="8.7365e-03" iyz="0" izz="8.7365e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.017239 -0.012808 -0.011508" rpy="-2.106257 0.388040 1.988961"/><geometry><cylinder radius="0.056154" length="0.048731"/></geometry></visual>
    <collision><origin xyz="-0.017239 -0.012808 -0.011508" rpy="-2.106257 0.388040 1.988961"/><geometry><cylinder radius="0.056154" length="0.048731"/></geometry></collision>
    <inertial><origin xyz="-0.017239 -0.012808 -0.011508"/><mass value="0.30000"/><inertia ixx="3.7839e-04" ixy="0" ixz="0" iyy="3.7839e-04" iyz="0" izz="3.7839e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.778241 -0.392316 2.183654"/><geometry><sphere radius="0.008711"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.778241 -0.392316 2.183654"/><geometry><sphere radius="0.008711"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.5176e-07" ixy="0" ixz="0" iyy="1.5176e-07" iyz="0" izz="1.5176e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005802 -0.002520 0.018239" rpy="0.301629 -0.145313 1.596677"/><geometry><box size="0.017422 0.017422 0.038609"/></geometry></visual>
    <collision><origin xyz="0.005802 -0.002520 0.018239" rpy="0.301629 -0.145313 1.596677"/><geometry><box size="0.017422 0.017422 0.038609"/></geometry></collision>
    <inertial><origin xyz="0.005802 -0.002520 0.018239"/><mass value="0.01000"/><inertia ixx="1.4906e-06" ixy="0" ixz="0" iyy="1.4906e-06" iyz="0" izz="1.4906e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.002522 0.011460 -0.009126" rpy="2.367476 -0.538355 2.441983"/><geometry><cylinder radius="0.008014" length="0.029731"/></geometry></visual>
    <collision><origin xyz="0.002522 0.011460 -0.009126" rpy="2.367476 -0.538355 2.441983"/><geometry><cylinder radius="0.008014" length="0.029731"/></geometry></collision>
    <inertial><origin xyz="0.002522 0.011460 -0.009126"/><mass value="0.01000"/><inertia ixx="3.5358e-06" ixy="0" ixz="0" iyy="3.5358e-06" iyz="0" izz="3.5358e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.110534 -0.849482 -3.062004"/><geometry><sphere radius="0.008711"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.110534 -0.849482 -3.062004"/><geometry><sphere radius="0.008711"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5176e-07" ixy="0" ixz="0" iyy="1.5176e-07" iyz="0" izz="1.5176e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017428" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017422 0.017422 0.034856"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017428" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017422 0.017422 0.034856"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017428"/><mass value="0.01000"/><inertia ixx="1.2149e-06" ixy="0" ixz="0" iyy="1.2149e-06" iyz="0" izz="1.2149e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012753" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008014" length="0.025507"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012753" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008014" length="0.025507"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012753"/><mass value="0.01000"/><inertia ixx="2.6023e-06" ixy="0" ixz="0" iyy="2.6023e-06" iyz="0" izz="2.6023e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008711"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008711"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.5176e-07" ixy="0" ixz="0" iyy="1.5176e-07" iyz="0" izz="1.5176e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.023218 0.018923 -0.003501" rpy="-1.693064 -0.311600 -0.849291"/><geometry><box size="0.017422 0.017422 0.060313"/></geometry></visual>
    <collision><origin xyz="0.023218 0.018923 -0.003501" rpy="-1.693064 -0.311600 -0.849291"/><geometry><box size="0.017422 0.017422 0.060313"/></geometry></collision>
    <inertial><origin xyz="0.023218 0.018923 -0.003501"/><mass value="0.01000"/><inertia ixx="3.6376e-06" ixy="0" ixz="0" iyy="3.6376e-06" iyz="0" izz="3.6376e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-2.910290 0.521534 0.056220"/><geometry><sphere radius="0.008711"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-2.910290 0.521534 0.056220"/><geometry><sphere radius="0.008711"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.5176e-07" ixy="0" ixz="0" iyy="1.5176e-07" iyz="0" izz="1.5176e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.027322" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.017422 0.017422 0.054644"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.027322" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.017422 0.017422 0.054644"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.027322"/><mass value="0.01000"/><inertia ixx="2.9859e-06" ixy="0" ixz="0" iyy="2.9859e-06" iyz="0" izz="2.9859e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.004157 -0.004536 0.017283" rpy="0.066799 -0.335654 0.628607"/><geometry><box size="0.016028 0.016028 0.036691"/></geometry></visual>
    <collision><origin xyz="-0.004157 -0.004536 0.017283" rpy="0.066799 -0.335654 0.628607"/><geometry><box size="0.016028 0.016028 0.036691"/></geometry></collision>
    <inertial><origin xyz="-0.004157 -0.004536 0.017283"/><mass value="0.01000"/><inertia ixx="1.3462e-06" ixy="0" ixz="0" iyy="1.3462e-06" iyz="0" izz="1.3462e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001358 -0.000250 0.001447" rpy="3.106772 0.466122 1.083937"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.013985 -0.060049 -0.038071" rpy="-2.404745 -0.117231 -2.568292"/>
    <axis xyz="0.730879 0.181088 0.658044"/>
    <limit lower="0.00000" upper="0.37553" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.278752 0.445033 0.780281"/>
    <axis xyz="-0.025605 0.989129 0.144802"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.011604 -0.005040 0.036477" rpy="1.921093 -0.284966 -2.290578"/>
    <axis xyz="0.656874 -0.552839 -0.512724"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.005044 0.022921 -0.018252" rpy="2.367476 -0.538355 2.441983"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.048847 -0.053133 0.006457" rpy="-1.890820 -0.157787 -3.046247"/>
    <axis xyz="0.735223 0.169298 0.656342"/>
    <limit lower="-0.47618" upper="0.47618" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.110534 -0.849482 -3.062004"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.49833" upper="1.07611" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.034856" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04177" upper="-0.04296" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.025507" rpy="-2.974121 -0.506070 -1.536248"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.071144 -0.006351 -0.012211" rpy="2.404375 -0.917330 -1.706936"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.30084" upper="0.30084" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.753729 -0.878693 0.172313"/>
    <axis xyz="-0.628708 0.714657 -0.306582"/>
    <limit lower="-1.27985" upper="0.43017" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.046435 0.037847 -0.007002" rpy="-1.693064 -0.311600 -0.849291"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.028998 -0.016181 -0.064407" rpy="0.921108 -0.395906 1.816813"/>
    <axis xyz="-0.497058 0.201634 -0.843965"/>
    <limit lower="0.00000" upper="0.33374" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-2.910290 0.521534 0.056220"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.38841" upper="1.28455" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.054644" rpy="-0.256654 0.228564 -0.669549"/>
    <axis xyz="0.763710 0.555205 0.329387"/>
    <limit lower="-0.19869" upper="1.73835" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.09808" offset="0.27781"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.008313 -0.009072 0.034566" rpy="0.066799 -0.335654 0.628607"/>
  </joint>
</robot>
