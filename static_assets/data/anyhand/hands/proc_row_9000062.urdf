<?xml version="1.0"?>
<robot name="proc_row_9000062">
  <link name="palm">
    <visual><origin xyz="-0.031640 0.019259 0.011854" rpy="1.087103 -0.856091 -1.739863"/><geometry><box size="0.075917 0.029813 0.077783"/></geometry></visual>
    <collision><origin xyz="-0.031640 0.019259 0.011854" rpy="1.087103 -0.856091 -1.739863"/><geometry><box size="0.075917 0.029813 0.077783"/></geometry></collision>
    <inertial><origin xyz="-0.031640 0.019259 0.011854"/><mass value="0.30000"/><inertia ixx="1.8150e-04" ixy="0" ixz="0" iyy="1.8150e-04" iyz="0" izz="1.8150e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.031326" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015893 0.015893 0.062652"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031326" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015893 0.015893 0.062652"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031326"/><mass value="0.01000"/><inertia ixx="3.9253e-06" ixy="0" ixz="0" iyy="3.9253e-06" iyz="0" izz="3.9253e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.005045 0.003245 0.008074" rpy="-0.141760 0.625199 2.330752"/><geometry><box size="0.014622 0.014622 0.020117"/></geometry></visual>
    <collision><origin xyz="-0.005045 0.003245 0.008074" rpy="-0.141760 0.625199 2.330752"/><geometry><box size="0.014622 0.014622 0.020117"/></geometry></collision>
    <inertial><origin xyz="-0.005045 0.003245 0.008074"/><mass value="0.01000"/><inertia ixx="4.0471e-07" ixy="0" ixz="0" iyy="4.0471e-07" iyz="0" izz="4.0471e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000078 0.002050 0.002683" rpy="-0.565823 0.344746 0.527175"/><geometry><sphere radius="0.006755"/></geometry></visual>
    <collision><origin xyz="-0.000078 0.002050 0.002683" rpy="-0.565823 0.344746 0.527175"/><geometry><sphere radius="0.006755"/></geometry></collision>
    <inertial><origin xyz="-0.000078 0.002050 0.002683"/><mass value="0.00400"/><inertia ixx="7.3000e-08" ixy="0" ixz="0" iyy="7.3000e-08" iyz="0" izz="7.3000e-08"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.285784 -1.159112 0.043362"/><geometry><sphere radius="0.007224"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.285784 -1.159112 0.043362"/><geometry><sphere radius="0.007224"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0438e-07" ixy="0" ixz="0" iyy="1.0438e-07" iyz="0" izz="1.0438e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.009896" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014448 0.014448 0.019791"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009896" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014448 0.014448 0.019791"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009896"/><mass value="0.01000"/><inertia ixx="3.9169e-07" ixy="0" ixz="0" iyy="3.9169e-07" iyz="0" izz="3.9169e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.002194 0.002146 0.007427" rpy="0.289097 0.268261 1.617149"/><geometry><box size="0.013293 0.013293 0.016072"/></geometry></visual>
    <collision><origin xyz="0.002194 0.002146 0.007427" rpy="0.289097 0.268261 1.617149"/><geometry><box size="0.013293 0.013293 0.016072"/></geometry></collision>
    <inertial><origin xyz="0.002194 0.002146 0.007427"/><mass value="0.01000"/><inertia ixx="2.5832e-07" ixy="0" ixz="0" iyy="2.5832e-07" iyz="0" izz="2.5832e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.001364 0.006232 0.002428" rpy="-0.120080 1.204305 1.226859"/><geometry><cylinder radius="0.006068" length="0.013652"/></geometry></visual>
    <collision><origin xyz="0.001364 0.006232 0.002428" rpy="-0.120080 1.204305 1.226859"/><geometry><cylinder radius="0.006068" length="0.013652"/></geometry></collision>
    <inertial><origin xyz="0.001364 0.006232 0.002428"/><mass value="0.01000"/><inertia ixx="7.4549e-07" ixy="0" ixz="0" iyy="7.4549e-07" iyz="0" izz="7.4549e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.005264" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005490" length="0.010528"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005264" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005490" length="0.010528"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005264"/><mass value="0.01000"/><inertia ixx="4.4334e-07" ixy="0" ixz="0" iyy="4.4334e-07" iyz="0" izz="4.4334e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007224"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007224"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0438e-07" ixy="0" ixz="0" iyy="1.0438e-07" iyz="0" izz="1.0438e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.014961" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007224" length="0.029923"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014961" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007224" length="0.029923"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014961"/><mass value="0.01000"/><inertia ixx="3.5815e-06" ixy="0" ixz="0" iyy="3.5815e-06" iyz="0" izz="3.5815e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012887" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013293 0.013293 0.025775"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012887" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013293 0.013293 0.025775"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012887"/><mass value="0.01000"/><inertia ixx="6.6433e-07" ixy="0" ixz="0" iyy="6.6433e-07" iyz="0" izz="6.6433e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.012565" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012137 0.012137 0.025131"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012565" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012137 0.012137 0.025131"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012565"/><mass value="0.01000"/><inertia ixx="6.3157e-07" ixy="0" ixz="0" iyy="6.3157e-07" iyz="0" izz="6.3157e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.001255 0.000537 -0.002275" rpy="-2.917360 -0.495846 2.290402"/><geometry><cylinder radius="0.005490" length="0.005305"/></geometry></visual>
    <collision><origin xyz="-0.001255 0.000537 -0.002275" rpy="-2.917360 -0.495846 2.290402"/><geometry><cylinder radius="0.005490" length="0.005305"/></geometry></collision>
    <inertial><origin xyz="-0.001255 0.000537 -0.002275"/><mass value="0.01000"/><inertia ixx="1.2058e-07" ixy="0" ixz="0" iyy="1.2058e-07" iyz="0" izz="1.2058e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.032579 0.013068 -0.036742" rpy="-2.826601 0.180180 1.082343"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.062652" rpy="0.382185 0.525386 -2.272689"/>
    <axis xyz="0.558584 -0.587755 0.585259"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.010090 0.006491 0.016149" rpy="0.152037 0.442323 1.635816"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.069724 0.057011 0.006728" rpy="-0.230639 0.317053 -1.938267"/>
    <axis xyz="0.890839 -0.242781 -0.384010"/>
    <limit lower="0.00000" upper="0.20644" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.285784 -1.159112 0.043362"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68764" upper="-0.08764" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.019791" rpy="0.281228 -0.276519 -1.617256"/>
    <axis xyz="-0.044679 0.963198 -0.265055"/>
    <limit lower="-0.02564" upper="0.57436" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.004388 0.004291 0.014854" rpy="0.966474 0.114951 0.140901"/>
    <axis xyz="-0.120832 -0.337355 0.933590"/>
    <limit lower="-0.55755" upper="0.18647" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.002727 0.012464 0.004857" rpy="-0.120080 1.204305 1.226859"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.20836" upper="0.84082" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-0.71566" offset="0.39181"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.010528" rpy="-2.974284 -0.855478 1.019557"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.073398 0.027582 0.044733" rpy="1.188936 -0.895351 -1.872353"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.34006" upper="0.34006" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67652" upper="0.01852" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.029923" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08969" upper="0.54783" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.025775" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.60612" upper="-0.00612" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.025131" rpy="2.909919 0.492642 2.288892"/>
    <axis xyz="-0.579712 0.661492 0.475776"/>
    <limit lower="0.01011" upper="0.63354" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.002509 0.001073 -0.004549" rpy="-2.917360 -0.495846 2.290402"/>
  </joint>
</robot>
