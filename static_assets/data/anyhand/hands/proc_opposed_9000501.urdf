<?xml version="1.0"?>
<robot name="proc_opposed_9000501">
  <link name="post">
    <visual><origin xyz="0.005129 0.112027 -0.017256" rpy="1.832201 0.941629 -2.974326"/><geometry><cylinder radius="0.023926" length="0.226929"/></geometry></visual>
    <collision><origin xyz="0.005129 0.112027 -0.017256" rpy="1.832201 0.941629 -2.974326"/><geometry><cylinder radius="0.023926" length="0.226929"/></geometry></collision>
    <inertial><origin xyz="0.005129 0.112027 -0.017256"/><mass value="0.50000"/><inertia ixx="1.0299e-02" ixy="0" ixz="0" iyy="1.0299e-02" iyz="0" izz="1.0299e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.013028 -0.008377 0.016091" rpy="-0.675421 0.394614 2.589696"/><geometry><box size="0.076379 0.070035 0.044669"/></geometry></visual>
    <collision><origin xyz="-0.013028 -0.008377 0.016091" rpy="-0.675421 0.394614 2.589696"/><geometry><box size="0.076379 0.070035 0.044669"/></geometry></collision>
    <inertial><origin xyz="-0.013028 -0.008377 0.016091"/><mass value="0.30000"/><inertia ixx="1.7501e-04" ixy="0" ixz="0" iyy="1.7501e-04" iyz="0" izz="1.7501e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.006918 -0.020135 0.003544" rpy="-1.396552 0.326728 2.867067"/><geometry><cylinder radius="0.007278" length="0.043166"/></geometry></visual>
    <collision><origin xyz="-0.006918 -0.020135 0.003544" rpy="-1.396552 0.326728 2.867067"/><geometry><cylinder radius="0.007278" length="0.043166"/></geometry></collision>
    <inertial><origin xyz="-0.006918 -0.020135 0.003544"/><mass value="0.01000"/><inertia ixx="7.4531e-06" ixy="0" ixz="0" iyy="7.4531e-06" iyz="0" izz="7.4531e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.020574" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013392 0.013392 0.041148"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.020574" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013392 0.013392 0.041148"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.020574"/><mass value="0.01000"/><inertia ixx="1.6932e-06" ixy="0" ixz="0" iyy="1.6932e-06" iyz="0" izz="1.6932e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.010550 0.006680 -0.000112" rpy="-1.581973 0.637827 0.999669"/><geometry><cylinder radius="0.006114" length="0.024974"/></geometry></visual>
    <collision><origin xyz="-0.010550 0.006680 -0.000112" rpy="-1.581973 0.637827 0.999669"/><geometry><cylinder radius="0.006114" length="0.024974"/></geometry></collision>
    <inertial><origin xyz="-0.010550 0.006680 -0.000112"/><mass value="0.01000"/><inertia ixx="2.4949e-06" ixy="0" ixz="0" iyy="2.4949e-06" iyz="0" izz="2.4949e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003093" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006186"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003093" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006186"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003093"/><mass value="0.00400"/><inertia ixx="6.1234e-08" ixy="0" ixz="0" iyy="6.1234e-08" iyz="0" izz="6.1234e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.012295" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014556 0.014556 0.024591"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012295" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014556 0.014556 0.024591"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012295"/><mass value="0.01000"/><inertia ixx="6.0471e-07" ixy="0" ixz="0" iyy="6.0471e-07" iyz="0" izz="6.0471e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.007138 -0.008481 0.000039" rpy="-1.565107 0.894838 -2.437538"/><geometry><cylinder radius="0.006696" length="0.022170"/></geometry></visual>
    <collision><origin xyz="0.007138 -0.008481 0.000039" rpy="-1.565107 0.894838 -2.437538"/><geometry><cylinder radius="0.006696" length="0.022170"/></geometry></collision>
    <inertial><origin xyz="0.007138 -0.008481 0.000039"/><mass value="0.01000"/><inertia ixx="1.9661e-06" ixy="0" ixz="0" iyy="1.9661e-06" iyz="0" izz="1.9661e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.008520" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006114" length="0.017039"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008520" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006114" length="0.017039"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008520"/><mass value="0.01000"/><inertia ixx="1.1613e-06" ixy="0" ixz="0" iyy="1.1613e-06" iyz="0" izz="1.1613e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.004270" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005531"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004270" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005531"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004270"/><mass value="0.01000"/><inertia ixx="1.2238e-07" ixy="0" ixz="0" iyy="1.2238e-07" iyz="0" izz="1.2238e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.021697 0.029101 -0.033899" rpy="2.496338 -0.546621 -3.105286"/><geometry><box size="0.014556 0.014556 0.099334"/></geometry></visual>
    <collision><origin xyz="-0.021697 0.029101 -0.033899" rpy="2.496338 -0.546621 -3.105286"/><geometry><box size="0.014556 0.014556 0.099334"/></geometry></collision>
    <inertial><origin xyz="-0.021697 0.029101 -0.033899"/><mass value="0.01000"/><inertia ixx="9.8672e-06" ixy="0" ixz="0" iyy="9.8672e-06" iyz="0" izz="9.8672e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.026354 0.020099 -0.011607" rpy="-2.192688 0.967496 0.386043"/><geometry><cylinder radius="0.007278" length="0.070235"/></geometry></visual>
    <collision><origin xyz="-0.026354 0.020099 -0.011607" rpy="-2.192688 0.967496 0.386043"/><geometry><cylinder radius="0.007278" length="0.070235"/></geometry></collision>
    <inertial><origin xyz="-0.026354 0.020099 -0.011607"/><mass value="0.01000"/><inertia ixx="1.9732e-05" ixy="0" ixz="0" iyy="1.9732e-05" iyz="0" izz="1.9732e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.563403 -0.374294 1.688189"/>
    <axis xyz="-0.322912 -0.086797 0.942440"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.001704 -0.000813 -0.000659" rpy="1.198195 -0.444464 -0.580881"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.015168 -0.052029 0.035511" rpy="-0.568103 0.026415 -0.504498"/>
    <axis xyz="0.911632 -0.256749 0.320946"/>
    <limit lower="-0.85776" upper="0.21388" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.013836 -0.040269 0.007088" rpy="-1.396552 0.326728 2.867067"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69707" upper="-0.09707" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.041148" rpy="1.587579 1.006260 -0.623677"/>
    <axis xyz="0.434298 0.675887 -0.595451"/>
    <limit lower="0.33896" upper="1.09119" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-1.08704" offset="0.28344"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="-0.021099 0.013360 -0.000224" rpy="-1.581973 0.637827 0.999669"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.057477 -0.025978 0.014819" rpy="-0.746337 0.394614 2.589696"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.21388" upper="0.85776" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.024591" rpy="-1.566144 -0.699610 2.243751"/>
    <axis xyz="-0.476882 -0.404989 -0.780108"/>
    <limit lower="-0.15325" upper="0.55965" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.014276 -0.016962 0.000079" rpy="-1.565107 0.894838 -2.437538"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65568" upper="-0.05568" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.017039" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.15116" upper="0.77141" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.86708" offset="0.15289"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.008539" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.005458 -0.014492 0.062915" rpy="1.733694 0.596409 2.007120"/>
    <axis xyz="0.853723 0.031010 -0.519803"/>
    <limit lower="-0.85776" upper="0.21388" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.043394 0.058203 -0.067798" rpy="2.496338 -0.546621 -3.105286"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.047767 0.011559 0.042223" rpy="3.021999 0.615975 -0.428249"/>
    <axis xyz="0.525609 0.213627 -0.823467"/>
    <limit lower="-0.21388" upper="0.85776" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
</robot>
