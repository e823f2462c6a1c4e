<?xml version="1.0"?>
<robot name="proc_opposed_9000117">
  <link name="palm">
    <visual><origin xyz="-0.010001 -0.009083 -0.006728" rpy="-2.037572 0.136788 2.239512"/><geometry><box size="0.048999 0.087682 0.030184"/></geometry></visual>
    <collision><origin xyz="-0.010001 -0.009083 -0.006728" rpy="-2.037572 0.136788 2.239512"/><geometry><box size="0.048999 0.087682 0.030184"/></geometry></collision>
    <inertial><origin xyz="-0.010001 -0.009083 -0.006728"/><mass value="0.30000"/><inertia ixx="2.3064e-04" ixy="0" ixz="0" iyy="2.3064e-04" iyz="0" izz="2.3064e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.011335 0.019387 -0.001993" rpy="-1.714706 -0.906501 -0.415491"/><geometry><box size="0.019451 0.019451 0.045091"/></geometry></visual>
    <collision><origin xyz="0.011335 0.019387 -0.001993" rpy="-1.714706 -0.906501 -0.415491"/><geometry><box size="0.019451 0.019451 0.045091"/></geometry></collision>
    <inertial><origin xyz="0.011335 0.019387 -0.001993"/><mass value="0.01000"/><inertia ixx="2.0332e-06" ixy="0" ixz="0" iyy="2.0332e-06" iyz="0" izz="2.0332e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.006230 -0.004257 -0.013707" rpy="3.086816 0.500492 0.485729"/><geometry><cylinder radius="0.008947" length="0.031292"/></geometry></visual>
    <collision><origin xyz="-0.006230 -0.004257 -0.013707" rpy="3.086816 0.500492 0.485729"/><geometry><cylinder radius="0.008947" length="0.031292"/></geometry></collision>
    <inertial><origin xyz="-0.006230 -0.004257 -0.013707"/><mass value="0.01000"/><inertia ixx="3.9169e-06" ixy="0" ixz="0" iyy="3.9169e-06" iyz="0" izz="3.9169e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009093" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008169" length="0.018186"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009093" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008169" length="0.018186"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009093"/><mass value="0.01000"/><inertia ixx="1.3229e-06" ixy="0" ixz="0" iyy="1.3229e-06" iyz="0" izz="1.3229e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.005331" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007391"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005331" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007391"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005331"/><mass value="0.01000"/><inertia ixx="2.1853e-07" ixy="0" ixz="0" iyy="2.1853e-07" iyz="0" izz="2.1853e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000571 -0.003622 -0.001907" rpy="2.420495 0.909358 0.575263"/><geometry><sphere radius="0.008267"/></geometry></visual>
    <collision><origin xyz="-0.000571 -0.003622 -0.001907" rpy="2.420495 0.909358 0.575263"/><geometry><sphere radius="0.008267"/></geometry></collision>
    <inertial><origin xyz="-0.000571 -0.003622 -0.001907"/><mass value="0.00400"/><inertia ixx="1.0934e-07" ixy="0" ixz="0" iyy="1.0934e-07" iyz="0" izz="1.0934e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.020307 0.032398 -0.030021" rpy="3.072131 0.903284 -1.099259"/><geometry><box size="0.019451 0.019451 0.097226"/></geometry></visual>
    <collision><origin xyz="-0.020307 0.032398 -0.030021" rpy="3.072131 0.903284 -1.099259"/><geometry><box size="0.019451 0.019451 0.097226"/></geometry></collision>
    <inertial><origin xyz="-0.020307 0.032398 -0.030021"/><mass value="0.01000"/><inertia ixx="9.4529e-06" ixy="0" ixz="0" iyy="9.4529e-06" iyz="0" izz="9.4529e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.296840 -1.085812 -2.737152"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.030116 0.000000 -0.041910" rpy="-1.597182 0.384117 -2.487569"/>
    <axis xyz="-0.564051 0.248845 -0.787351"/>
    <limit lower="-0.85600" upper="0.34985" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.022671 0.038773 -0.003987" rpy="1.930054 -0.354897 -0.933416"/>
    <axis xyz="0.775868 0.409592 -0.479857"/>
    <limit lower="-0.13135" upper="0.83521" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.012459 -0.008515 -0.027413" rpy="3.086816 0.500492 0.485729"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77719" upper="-0.03739" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.018186" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.13865" upper="0.96647" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-0.98381" offset="0.15187"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.010663" rpy="-2.055354 0.138545 1.023507"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.030116 0.000000 -0.041910" rpy="-0.832777 -0.404624 2.830707"/>
    <axis xyz="-0.281200 0.551480 0.785364"/>
    <limit lower="-1.26366" upper="0.20686" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.040614 0.064796 -0.060041" rpy="3.072131 0.903284 -1.099259"/>
  </joint>
</robot>
