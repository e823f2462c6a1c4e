<?xml version="1.0"?>
<robot name="proc_opposed_9000509">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017201" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.058649 0.096607 0.034402"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017201" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.058649 0.096607 0.034402"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017201"/><mass value="0.30000"/><inertia ixx="2.7999e-04" ixy="0" ixz="0" iyy="2.7999e-04" iyz="0" izz="2.7999e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.508904 -0.692900 0.991363"/><geometry><sphere radius="0.009952"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.508904 -0.692900 0.991363"/><geometry><sphere radius="0.009952"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9809e-07" ixy="0" ixz="0" iyy="1.9809e-07" iyz="0" izz="1.9809e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.030155" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009952" length="0.060309"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030155" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009952" length="0.060309"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030155"/><mass value="0.01000"/><inertia ixx="1.4549e-05" ixy="0" ixz="0" iyy="1.4549e-05" iyz="0" izz="1.4549e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.013678" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013678"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013678" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013678"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013678"/><mass value="0.01000"/><inertia ixx="7.4837e-07" ixy="0" ixz="0" iyy="7.4837e-07" iyz="0" izz="7.4837e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 -0.000000 0.004230" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008459"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004230" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008459"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004230"/><mass value="0.00400"/><inertia ixx="1.1449e-07" ixy="0" ixz="0" iyy="1.1449e-07" iyz="0" izz="1.1449e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009952"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009952"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9809e-07" ixy="0" ixz="0" iyy="1.9809e-07" iyz="0" izz="1.9809e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.010231 -0.016871 0.009774" rpy="-0.994728 0.618220 2.956502"/><geometry><box size="0.019904 0.019904 0.044038"/></geometry></visual>
    <collision><origin xyz="-0.010231 -0.016871 0.009774" rpy="-0.994728 0.618220 2.956502"/><geometry><box size="0.019904 0.019904 0.044038"/></geometry></collision>
    <inertial><origin xyz="-0.010231 -0.016871 0.009774"/><mass value="0.01000"/><inertia ixx="1.9394e-06" ixy="0" ixz="0" iyy="1.9394e-06" iyz="0" izz="1.9394e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.014029 0.011136 0.008480" rpy="1.119646 0.193076 -2.334425"/><geometry><cylinder radius="0.009156" length="0.039636"/></geometry></visual>
    <collision><origin xyz="-0.014029 0.011136 0.008480" rpy="1.119646 0.193076 -2.334425"/><geometry><cylinder radius="0.009156" length="0.039636"/></geometry></collision>
    <inertial><origin xyz="-0.014029 0.011136 0.008480"/><mass value="0.01000"/><inertia ixx="6.2841e-06" ixy="0" ixz="0" iyy="6.2841e-06" iyz="0" izz="6.2841e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.007233" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008360"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007233" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008360"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007233"/><mass value="0.01000"/><inertia ixx="2.7954e-07" ixy="0" ixz="0" iyy="2.7954e-07" iyz="0" izz="2.7954e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009952"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009952"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.9809e-07" ixy="0" ixz="0" iyy="1.9809e-07" iyz="0" izz="1.9809e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.013427" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019904 0.019904 0.026853"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013427" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019904 0.019904 0.026853"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013427"/><mass value="0.01000"/><inertia ixx="7.2110e-07" ixy="0" ixz="0" iyy="7.2110e-07" iyz="0" izz="7.2110e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012858" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009156" length="0.025716"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012858" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009156" length="0.025716"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012858"/><mass value="0.01000"/><inertia ixx="2.6453e-06" ixy="0" ixz="0" iyy="2.6453e-06" iyz="0" izz="2.6453e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.011631" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016720 0.016720 0.023261"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011631" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016720 0.016720 0.023261"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011631"/><mass value="0.01000"/><inertia ixx="5.4109e-07" ixy="0" ixz="0" iyy="5.4109e-07" iyz="0" izz="5.4109e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.001536 -0.000004 0.004970" rpy="0.262199 0.146855 1.068725"/><geometry><sphere radius="0.007564"/></geometry></visual>
    <collision><origin xyz="0.001536 -0.000004 0.004970" rpy="0.262199 0.146855 1.068725"/><geometry><sphere radius="0.007564"/></geometry></collision>
    <inertial><origin xyz="0.001536 -0.000004 0.004970"/><mass value="0.01000"/><inertia ixx="2.2883e-07" ixy="0" ixz="0" iyy="2.2883e-07" iyz="0" izz="2.2883e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.069215 -0.074763 0.028712" rpy="1.359993 -0.828211 -1.996446"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.015372 0.034351 0.046354" rpy="-1.873885 -1.088718 -0.430690"/>
    <axis xyz="-0.813538 0.579562 -0.047589"/>
    <limit lower="-0.36101" upper="0.36101" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.508904 -0.692900 0.991363"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18112" upper="1.09940" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.060309" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.46589" upper="-0.01194" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 -0.000000 0.027356" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.015372 0.034351 0.046354" rpy="-0.196018 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.30582" upper="0.30582" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.045681 0.483250 2.701181"/>
    <axis xyz="-0.800993 0.149973 -0.579585"/>
    <limit lower="-0.41486" upper="0.96385" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.020463 -0.033741 0.019549" rpy="1.878512 0.054529 0.324573"/>
    <axis xyz="-0.678697 -0.708909 -0.191879"/>
    <limit lower="-0.47489" upper="0.87329" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.90532" offset="-0.04931"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.028059 0.022273 0.016960" rpy="1.119646 0.193076 -2.334425"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.56179" upper="0.95153" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.02510" offset="-0.08652"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.014465" rpy="-2.409864 0.743739 -2.265048"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.000000 -0.034351 0.046354" rpy="-0.167422 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.25302" upper="0.25302" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.36811" upper="0.98947" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.026853" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09635" upper="0.69635" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.025716" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10131" upper="1.01813" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.023261" rpy="-0.000895 -0.299695 -1.049192"/>
    <axis xyz="0.476062 0.867152 -0.146328"/>
    <limit lower="-0.09031" upper="0.67239" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.003072 -0.000009 0.009941" rpy="2.224078 0.555571 2.844987"/>
  </joint>
</robot>
