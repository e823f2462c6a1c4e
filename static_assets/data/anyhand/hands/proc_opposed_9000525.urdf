<?xml version="1.0"?>
<robot name="proc_opposed_9000525">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.003089 -0.007125 -0.007798" rpy="2.376502 -0.188225 -0.601592"/><geometry><box size="0.084725 0.108324 0.022010"/></geometry></visual>
    <collision><origin xyz="-0.003089 -0.007125 -0.007798" rpy="2.376502 -0.188225 -0.601592"/><geometry><box size="0.084725 0.108324 0.022010"/></geometry></collision>
    <inertial><origin xyz="-0.003089 -0.007125 -0.007798"/><mass value="0.30000"/><inertia ixx="3.5203e-04" ixy="0" ixz="0" iyy="3.5203e-04" iyz="0" izz="3.5203e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010336"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010336"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1365e-07" ixy="0" ixz="0" iyy="2.1365e-07" iyz="0" izz="2.1365e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.034104" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010336" length="0.068208"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034104" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010336" length="0.068208"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034104"/><mass value="0.01000"/><inertia ixx="1.8609e-05" ixy="0" ixz="0" iyy="1.8609e-05" iyz="0" izz="1.8609e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012751" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012751"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012751" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012751"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012751"/><mass value="0.01000"/><inertia ixx="6.5037e-07" ixy="0" ixz="0" iyy="6.5037e-07" iyz="0" izz="6.5037e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010336"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010336"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1365e-07" ixy="0" ixz="0" iyy="2.1365e-07" iyz="0" izz="2.1365e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.028496" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010336" length="0.056991"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028496" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010336" length="0.056991"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028496"/><mass value="0.01000"/><inertia ixx="1.2992e-05" ixy="0" ixz="0" iyy="1.2992e-05" iyz="0" izz="1.2992e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014971" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009509" length="0.029942"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014971" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009509" length="0.029942"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014971"/><mass value="0.01000"/><inertia ixx="3.5862e-06" ixy="0" ixz="0" iyy="3.5862e-06" iyz="0" izz="3.5862e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="2.562262 0.366739 -1.222469"/><geometry><sphere radius="0.010336"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="2.562262 0.366739 -1.222469"/><geometry><sphere radius="0.010336"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1365e-07" ixy="0" ixz="0" iyy="2.1365e-07" iyz="0" izz="2.1365e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.034867 0.026504 -0.005419" rpy="1.696584 -0.206352 -2.246664"/><geometry><cylinder radius="0.010336" length="0.088262"/></geometry></visual>
    <collision><origin xyz="-0.034867 0.026504 -0.005419" rpy="1.696584 -0.206352 -2.246664"/><geometry><cylinder radius="0.010336" length="0.088262"/></geometry></collision>
    <inertial><origin xyz="-0.034867 0.026504 -0.005419"/><mass value="0.01000"/><inertia ixx="3.1160e-05" ixy="0" ixz="0" iyy="3.1160e-05" iyz="0" izz="3.1160e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010336"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010336"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1365e-07" ixy="0" ixz="0" iyy="2.1365e-07" iyz="0" izz="2.1365e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.010292 0.015794 -0.008590" rpy="-2.838347 -1.121334 1.813981"/><geometry><box size="0.020671 0.020671 0.041433"/></geometry></visual>
    <collision><origin xyz="-0.010292 0.015794 -0.008590" rpy="-2.838347 -1.121334 1.813981"/><geometry><box size="0.020671 0.020671 0.041433"/></geometry></collision>
    <inertial><origin xyz="-0.010292 0.015794 -0.008590"/><mass value="0.01000"/><inertia ixx="1.7167e-06" ixy="0" ixz="0" iyy="1.7167e-06" iyz="0" izz="1.7167e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.014006" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019018 0.019018 0.028012"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014006" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019018 0.019018 0.028012"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014006"/><mass value="0.01000"/><inertia ixx="7.8469e-07" ixy="0" ixz="0" iyy="7.8469e-07" iyz="0" izz="7.8469e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.010771" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010771"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010771" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010771"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010771"/><mass value="0.01000"/><inertia ixx="4.6404e-07" ixy="0" ixz="0" iyy="4.6404e-07" iyz="0" izz="4.6404e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010336"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010336"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1365e-07" ixy="0" ixz="0" iyy="2.1365e-07" iyz="0" izz="2.1365e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.014480 -0.006548 0.027145" rpy="0.357700 0.399400 0.340958"/><geometry><box size="0.020671 0.020671 0.062909"/></geometry></visual>
    <collision><origin xyz="0.014480 -0.006548 0.027145" rpy="0.357700 0.399400 0.340958"/><geometry><box size="0.020671 0.020671 0.062909"/></geometry></collision>
    <inertial><origin xyz="0.014480 -0.006548 0.027145"/><mass value="0.01000"/><inertia ixx="3.9575e-06" ixy="0" ixz="0" iyy="3.9575e-06" iyz="0" izz="3.9575e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.010717" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009509" length="0.021434"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010717" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009509" length="0.021434"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010717"/><mass value="0.01000"/><inertia ixx="1.8376e-06" ixy="0" ixz="0" iyy="1.8376e-06" iyz="0" izz="1.8376e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.079319 -0.080605 -0.041035" rpy="1.482186 -0.974074 -2.458945"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.258178 0.748267 0.791435"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.039827 0.028027 -0.034346" rpy="3.120759 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.33158" upper="0.33158" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.068208" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.025502" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.039827 0.000000 -0.034346" rpy="2.988357 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.33158" upper="0.33158" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.42571" upper="1.19601" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.056991" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.33269" upper="1.59189" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.12509" offset="0.19628"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.039827 -0.028027 -0.034346" rpy="-0.139831 -0.630947 -0.405634"/>
    <axis xyz="0.617006 -0.095180 0.781181"/>
    <limit lower="-0.33158" upper="0.33158" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.142067 -1.019256 1.026546"/>
    <axis xyz="0.612302 0.763613 -0.204891"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.069734 0.053008 -0.010838" rpy="0.411761 0.116940 -1.815657"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.039827 0.028027 -0.034346" rpy="3.011421 -0.000000 1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.33158" upper="0.33158" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="2.068939 0.519926 1.691641"/>
    <axis xyz="-0.104621 0.421697 0.900681"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.020585 0.031588 -0.017181" rpy="-2.838347 -1.121334 1.813981"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72408" upper="0.19709" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.028012" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.98718" upper="-0.11428" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="0.83904" offset="-0.32964"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.021542" rpy="-1.807974 -0.442880 -1.342087"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f4_spread"/>
    <origin xyz="0.039827 -0.028027 -0.034346" rpy="2.907580 -0.000000 1.570796"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.33158" upper="0.33158" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.236693 -0.478402 -0.209834"/>
    <axis xyz="0.868260 0.308072 -0.388866"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.028961 -0.013095 0.054289" rpy="0.357700 0.399400 0.340958"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02790" upper="1.63441" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="0.000000 -0.000000 0.021434" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
