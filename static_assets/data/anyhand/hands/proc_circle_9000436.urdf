<?xml version="1.0"?>
<robot name="proc_circle_9000436">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.051756" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017319" length="0.103512"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051756" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017319" length="0.103512"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051756"/><mass value="0.50000"/><inertia ixx="2.1429e-03" ixy="0" ixz="0" iyy="2.1429e-03" iyz="0" izz="2.1429e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000335 0.005289 -0.010411" rpy="2.768668 -0.294465 2.440163"/><geometry><cylinder radius="0.060074" length="0.023364"/></geometry></visual>
    <collision><origin xyz="0.000335 0.005289 -0.010411" rpy="2.768668 -0.294465 2.440163"/><geometry><cylinder radius="0.060074" length="0.023364"/></geometry></collision>
    <inertial><origin xyz="0.000335 0.005289 -0.010411"/><mass value="0.30000"/><inertia ixx="4.3306e-04" ixy="0" ixz="0" iyy="4.3306e-04" iyz="0" izz="4.3306e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.228434 0.422382 -2.435066"/><geometry><sphere radius="0.008180"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.228434 0.422382 -2.435066"/><geometry><sphere radius="0.008180"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3382e-07" ixy="0" ixz="0" iyy="1.3382e-07" iyz="0" izz="1.3382e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.009122 -0.028178 -0.038804" rpy="-2.535566 -0.257042 -2.476903"/><geometry><box size="0.016360 0.016360 0.097631"/></geometry></visual>
    <collision><origin xyz="0.009122 -0.028178 -0.038804" rpy="-2.535566 -0.257042 -2.476903"/><geometry><box size="0.016360 0.016360 0.097631"/></geometry></collision>
    <inertial><origin xyz="0.009122 -0.028178 -0.038804"/><mass value="0.01000"/><inertia ixx="9.5319e-06" ixy="0" ixz="0" iyy="9.5319e-06" iyz="0" izz="9.5319e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008180"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008180"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3382e-07" ixy="0" ixz="0" iyy="1.3382e-07" iyz="0" izz="1.3382e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017626" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008180" length="0.035253"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017626" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008180" length="0.035253"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017626"/><mass value="0.01000"/><inertia ixx="4.9711e-06" ixy="0" ixz="0" iyy="4.9711e-06" iyz="0" izz="4.9711e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.015936" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015051 0.015051 0.031872"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.015936" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015051 0.015051 0.031872"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.015936"/><mass value="0.01000"/><inertia ixx="1.0158e-06" ixy="0" ixz="0" iyy="1.0158e-06" iyz="0" izz="1.0158e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.015559" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006871" length="0.031117"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015559" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006871" length="0.031117"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015559"/><mass value="0.01000"/><inertia ixx="3.8731e-06" ixy="0" ixz="0" iyy="3.8731e-06" iyz="0" izz="3.8731e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008180"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008180"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3382e-07" ixy="0" ixz="0" iyy="1.3382e-07" iyz="0" izz="1.3382e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021639" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016360 0.016360 0.043277"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021639" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016360 0.016360 0.043277"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021639"/><mass value="0.01000"/><inertia ixx="1.8729e-06" ixy="0" ixz="0" iyy="1.8729e-06" iyz="0" izz="1.8729e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.004196 -0.018104 -0.000865" rpy="-1.617307 -0.021142 2.914833"/><geometry><cylinder radius="0.007525" length="0.037209"/></geometry></visual>
    <collision><origin xyz="-0.004196 -0.018104 -0.000865" rpy="-1.617307 -0.021142 2.914833"/><geometry><cylinder radius="0.007525" length="0.037209"/></geometry></collision>
    <inertial><origin xyz="-0.004196 -0.018104 -0.000865"/><mass value="0.01000"/><inertia ixx="5.5379e-06" ixy="0" ixz="0" iyy="5.5379e-06" iyz="0" izz="5.5379e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.002574 0.002332 0.000147" rpy="1.332587 -1.391146 -2.072260"/><geometry><sphere radius="0.006953"/></geometry></visual>
    <collision><origin xyz="-0.002574 0.002332 0.000147" rpy="1.332587 -1.391146 -2.072260"/><geometry><sphere radius="0.006953"/></geometry></collision>
    <inertial><origin xyz="-0.002574 0.002332 0.000147"/><mass value="0.00400"/><inertia ixx="7.7348e-08" ixy="0" ixz="0" iyy="7.7348e-08" iyz="0" izz="7.7348e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.470046 0.028645 2.321309"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.038219 -0.005590 -0.041708" rpy="2.710848 -0.737021 3.036221"/>
    <axis xyz="0.450717 0.086970 -0.888420"/>
    <limit lower="-0.44913" upper="0.44913" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.977436 -0.357388 1.469101"/>
    <axis xyz="-0.761249 -0.596550 0.254221"/>
    <limit lower="-0.46397" upper="1.04203" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.018245 -0.056355 -0.077608" rpy="1.186794 -0.451348 -2.388997"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.011396 0.054895 -0.009385" rpy="2.515866 -0.078241 2.923782"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.44913" upper="0.44913" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.95056" upper="0.20618" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.035253" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.34646" upper="-0.10835" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.98389" offset="-0.36121"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.031872" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.18471" upper="0.39683" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.28079" offset="0.08276"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.038322 -0.009042 -0.041002" rpy="-3.092498 -0.393782 0.891646"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.44913" upper="0.44913" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.043277" rpy="-1.618527 0.227493 -3.131200"/>
    <axis xyz="0.974182 -0.224771 -0.021141"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="-0.008392 -0.036209 -0.001730" rpy="-1.771826 0.685490 1.250206"/>
  </joint>
</robot>
