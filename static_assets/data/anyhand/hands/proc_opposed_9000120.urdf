<?xml version="1.0"?>
<robot name="proc_opposed_9000120">
  <link name="post">
    <visual><origin xyz="0.009619 0.074951 0.057675" rpy="0.671828 -0.683810 -2.597907"/><geometry><cylinder radius="0.023471" length="0.190121"/></geometry></visual>
    <collision><origin xyz="0.009619 0.074951 0.057675" rpy="0.671828 -0.683810 -2.597907"/><geometry><cylinder radius="0.023471" length="0.190121"/></geometry></collision>
    <inertial><origin xyz="0.009619 0.074951 0.057675"/><mass value="0.50000"/><inertia ixx="7.2292e-03" ixy="0" ixz="0" iyy="7.2292e-03" iyz="0" izz="7.2292e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.013857 -0.013755 0.005824" rpy="1.277032 -0.160754 0.837475"/><geometry><box size="0.052761 0.083662 0.040750"/></geometry></visual>
    <collision><origin xyz="0.013857 -0.013755 0.005824" rpy="1.277032 -0.160754 0.837475"/><geometry><box size="0.052761 0.083662 0.040750"/></geometry></collision>
    <inertial><origin xyz="0.013857 -0.013755 0.005824"/><mass value="0.30000"/><inertia ixx="2.0998e-04" ixy="0" ixz="0" iyy="2.0998e-04" iyz="0" izz="2.0998e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.850686 -1.369431 0.857257"/><geometry><sphere radius="0.009397"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.850686 -1.369431 0.857257"/><geometry><sphere radius="0.009397"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7661e-07" ixy="0" ixz="0" iyy="1.7661e-07" iyz="0" izz="1.7661e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.002924 0.014498 -0.001010" rpy="-2.192696 -1.453587 0.817638"/><geometry><cylinder radius="0.009397" length="0.029649"/></geometry></visual>
    <collision><origin xyz="-0.002924 0.014498 -0.001010" rpy="-2.192696 -1.453587 0.817638"/><geometry><cylinder radius="0.009397" length="0.029649"/></geometry></collision>
    <inertial><origin xyz="-0.002924 0.014498 -0.001010"/><mass value="0.01000"/><inertia ixx="3.5163e-06" ixy="0" ixz="0" iyy="3.5163e-06" iyz="0" izz="3.5163e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.013329" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017290 0.017290 0.026658"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013329" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017290 0.017290 0.026658"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013329"/><mass value="0.01000"/><inertia ixx="7.1065e-07" ixy="0" ixz="0" iyy="7.1065e-07" iyz="0" izz="7.1065e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005407" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007893" length="0.010814"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005407" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007893" length="0.010814"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005407"/><mass value="0.01000"/><inertia ixx="4.6775e-07" ixy="0" ixz="0" iyy="4.6775e-07" iyz="0" izz="4.6775e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009397"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009397"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7661e-07" ixy="0" ixz="0" iyy="1.7661e-07" iyz="0" izz="1.7661e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.015105" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009397" length="0.030211"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015105" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009397" length="0.030211"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015105"/><mass value="0.01000"/><inertia ixx="3.6508e-06" ixy="0" ixz="0" iyy="3.6508e-06" iyz="0" izz="3.6508e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.006723 0.001820 0.000134" rpy="1.519114 -1.188789 -1.787167"/><geometry><cylinder radius="0.008645" length="0.013932"/></geometry></visual>
    <collision><origin xyz="-0.006723 0.001820 0.000134" rpy="1.519114 -1.188789 -1.787167"/><geometry><cylinder radius="0.008645" length="0.013932"/></geometry></collision>
    <inertial><origin xyz="-0.006723 0.001820 0.000134"/><mass value="0.01000"/><inertia ixx="7.7641e-07" ixy="0" ixz="0" iyy="7.7641e-07" iyz="0" izz="7.7641e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000569 -0.000583 -0.006837" rpy="-3.046059 -0.070248 3.000510"/><geometry><cylinder radius="0.007893" length="0.013771"/></geometry></visual>
    <collision><origin xyz="-0.000569 -0.000583 -0.006837" rpy="-3.046059 -0.070248 3.000510"/><geometry><cylinder radius="0.007893" length="0.013771"/></geometry></collision>
    <inertial><origin xyz="-0.000569 -0.000583 -0.006837"/><mass value="0.01000"/><inertia ixx="7.5856e-07" ixy="0" ixz="0" iyy="7.5856e-07" iyz="0" izz="7.5856e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.003324" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007142"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003324" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007142"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003324"/><mass value="0.01000"/><inertia ixx="2.0402e-07" ixy="0" ixz="0" iyy="2.0402e-07" iyz="0" izz="2.0402e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000202 -0.001577 -0.001213" rpy="3.135432 0.559449 -2.708829"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.026433 -0.032930 0.041770" rpy="1.466853 -1.451131 2.648262"/>
    <axis xyz="0.397494 0.897378 -0.191604"/>
    <limit lower="-0.23331" upper="0.23331" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.115184 -0.060139 -0.607687"/>
    <axis xyz="-0.079982 -0.085313 -0.993139"/>
    <limit lower="-0.80368" upper="0.33313" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.005848 0.028996 -0.002020" rpy="-2.192696 -1.453587 0.817638"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.28263" upper="0.15256" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.17451" offset="-0.28871"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.026658" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16753" upper="1.07458" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.00467" offset="0.21715"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.010814" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.044498 -0.037479 -0.011960" rpy="-1.357667 0.160754 -2.304118"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.33758" upper="0.33758" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61772" upper="0.47923" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.030211" rpy="1.497207 1.305779 1.881312"/>
    <axis xyz="-0.080031 -0.364091 0.927918"/>
    <limit lower="-0.26556" upper="1.09756" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.15149" offset="0.33627"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.013446 0.003639 0.000268" rpy="1.549452 1.051928 1.173223"/>
    <axis xyz="-0.987622 0.140269 0.070190"/>
    <limit lower="-0.66309" upper="0.79341" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.23662" offset="-0.02046"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.001137 -0.001165 -0.013674" rpy="-3.046059 -0.070248 3.000510"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99812" upper="0.49834" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.27305" offset="-0.16174"/>
  </joint>
</robot>
