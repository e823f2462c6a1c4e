<?xml version="1.0"?>
<robot name="proc_circle_9000333">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.072031" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023627" length="0.144063"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.072031" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023627" length="0.144063"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.072031"/><mass value="0.50000"/><inertia ixx="4.1508e-03" ixy="0" ixz="0" iyy="4.1508e-03" iyz="0" izz="4.1508e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.022390 0.006229 0.009878" rpy="-0.840734 -0.943995 -1.926696"/><geometry><cylinder radius="0.040802" length="0.050505"/></geometry></visual>
    <collision><origin xyz="0.022390 0.006229 0.009878" rpy="-0.840734 -0.943995 -1.926696"/><geometry><cylinder radius="0.040802" length="0.050505"/></geometry></collision>
    <inertial><origin xyz="0.022390 0.006229 0.009878"/><mass value="0.30000"/><inertia ixx="3.0609e-04" ixy="0" ixz="0" iyy="3.0609e-04" iyz="0" izz="3.0609e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.014600" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010893" length="0.029199"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014600" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010893" length="0.029199"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014600"/><mass value="0.01000"/><inertia ixx="3.4104e-06" ixy="0" ixz="0" iyy="3.4104e-06" iyz="0" izz="3.4104e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.008660 -0.010784 -0.001849" rpy="1.706839 0.213751 0.705589"/><geometry><box size="0.020043 0.020043 0.027908"/></geometry></visual>
    <collision><origin xyz="0.008660 -0.010784 -0.001849" rpy="1.706839 0.213751 0.705589"/><geometry><box size="0.020043 0.020043 0.027908"/></geometry></collision>
    <inertial><origin xyz="0.008660 -0.010784 -0.001849"/><mass value="0.01000"/><inertia ixx="7.7887e-07" ixy="0" ixz="0" iyy="7.7887e-07" iyz="0" izz="7.7887e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.004738 -0.005018 -0.009107" rpy="-2.636275 -0.425467 -1.743893"/><geometry><box size="0.018300 0.018300 0.022853"/></geometry></visual>
    <collision><origin xyz="0.004738 -0.005018 -0.009107" rpy="-2.636275 -0.425467 -1.743893"/><geometry><box size="0.018300 0.018300 0.022853"/></geometry></collision>
    <inertial><origin xyz="0.004738 -0.005018 -0.009107"/><mass value="0.01000"/><inertia ixx="5.2225e-07" ixy="0" ixz="0" iyy="5.2225e-07" iyz="0" izz="5.2225e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.003364 -0.002486 0.008760" rpy="0.290596 0.342593 -1.777733"/><geometry><cylinder radius="0.008279" length="0.019416"/></geometry></visual>
    <collision><origin xyz="-0.003364 -0.002486 0.008760" rpy="0.290596 0.342593 -1.777733"/><geometry><cylinder radius="0.008279" length="0.019416"/></geometry></collision>
    <inertial><origin xyz="-0.003364 -0.002486 0.008760"/><mass value="0.01000"/><inertia ixx="1.5079e-06" ixy="0" ixz="0" iyy="1.5079e-06" iyz="0" izz="1.5079e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.014680 0.012456 0.001635" rpy="-1.480280 0.359919 -0.835247"/><geometry><box size="0.021786 0.021786 0.038644"/></geometry></visual>
    <collision><origin xyz="0.014680 0.012456 0.001635" rpy="-1.480280 0.359919 -0.835247"/><geometry><box size="0.021786 0.021786 0.038644"/></geometry></collision>
    <inertial><origin xyz="0.014680 0.012456 0.001635"/><mass value="0.01000"/><inertia ixx="1.4933e-06" ixy="0" ixz="0" iyy="1.4933e-06" iyz="0" izz="1.4933e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.016250" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.016250"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016250" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.016250"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016250"/><mass value="0.01000"/><inertia ixx="1.0563e-06" ixy="0" ixz="0" iyy="1.0563e-06" iyz="0" izz="1.0563e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.010335 0.010314 0.007354" rpy="0.881637 0.784966 -2.882519"/><geometry><box size="0.021786 0.021786 0.032697"/></geometry></visual>
    <collision><origin xyz="-0.010335 0.010314 0.007354" rpy="0.881637 0.784966 -2.882519"/><geometry><box size="0.021786 0.021786 0.032697"/></geometry></collision>
    <inertial><origin xyz="-0.010335 0.010314 0.007354"/><mass value="0.01000"/><inertia ixx="1.0691e-06" ixy="0" ixz="0" iyy="1.0691e-06" iyz="0" izz="1.0691e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.004776 -0.005693 -0.010479" rpy="-2.724397 -0.468548 -3.044814"/><geometry><box size="0.020043 0.020043 0.025692"/></geometry></visual>
    <collision><origin xyz="-0.004776 -0.005693 -0.010479" rpy="-2.724397 -0.468548 -3.044814"/><geometry><box size="0.020043 0.020043 0.025692"/></geometry></collision>
    <inertial><origin xyz="-0.004776 -0.005693 -0.010479"/><mass value="0.01000"/><inertia ixx="6.6008e-07" ixy="0" ixz="0" iyy="6.6008e-07" iyz="0" izz="6.6008e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000179 0.012326 -0.002605" rpy="2.240480 -1.231182 2.514807"/><geometry><cylinder radius="0.009150" length="0.025199"/></geometry></visual>
    <collision><origin xyz="-0.000179 0.012326 -0.002605" rpy="2.240480 -1.231182 2.514807"/><geometry><cylinder radius="0.009150" length="0.025199"/></geometry></collision>
    <inertial><origin xyz="-0.000179 0.012326 -0.002605"/><mass value="0.01000"/><inertia ixx="2.5399e-06" ixy="0" ixz="0" iyy="2.5399e-06" iyz="0" izz="2.5399e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 -0.000000 0.008990" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016557 0.016557 0.017979"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008990" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016557 0.016557 0.017979"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008990"/><mass value="0.01000"/><inertia ixx="3.2325e-07" ixy="0" ixz="0" iyy="3.2325e-07" iyz="0" izz="3.2325e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.010940 -0.012245 0.003203" rpy="-1.377633 0.071084 2.426320"/><geometry><cylinder radius="0.010893" length="0.033460"/></geometry></visual>
    <collision><origin xyz="-0.010940 -0.012245 0.003203" rpy="-1.377633 0.071084 2.426320"/><geometry><cylinder radius="0.010893" length="0.033460"/></geometry></collision>
    <inertial><origin xyz="-0.010940 -0.012245 0.003203"/><mass value="0.01000"/><inertia ixx="4.4783e-06" ixy="0" ixz="0" iyy="4.4783e-06" iyz="0" izz="4.4783e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012512" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.020043 0.020043 0.025024"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012512" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.020043 0.020043 0.025024"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012512"/><mass value="0.01000"/><inertia ixx="6.2618e-07" ixy="0" ixz="0" iyy="6.2618e-07" iyz="0" izz="6.2618e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.005392" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009150" length="0.010784"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.005392" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009150" length="0.010784"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.005392"/><mass value="0.01000"/><inertia ixx="4.6514e-07" ixy="0" ixz="0" iyy="4.6514e-07" iyz="0" izz="4.6514e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.003990" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008279"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003990" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008279"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003990"/><mass value="0.01000"/><inertia ixx="2.7414e-07" ixy="0" ixz="0" iyy="2.7414e-07" iyz="0" izz="2.7414e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-2.579010 1.090030 2.683839"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.055178 0.036830 0.013779" rpy="-1.114156 0.921555 -0.705053"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.60998" upper="0.44976" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.029199" rpy="-1.740634 -0.669496 0.321709"/>
    <axis xyz="0.743906 0.633724 -0.212127"/>
    <limit lower="-0.48432" upper="0.93995" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.24961" offset="0.12771"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.017320 -0.021569 -0.003699" rpy="2.678987 1.096344 -1.750405"/>
    <axis xyz="0.156878 0.897235 -0.412746"/>
    <limit lower="-0.73123" upper="0.09820" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.68831" offset="-0.26138"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.009476 -0.010036 -0.018214" rpy="-3.092481 0.209929 2.847519"/>
    <axis xyz="0.193523 0.921792 0.335930"/>
    <limit lower="-0.76559" upper="0.27317" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.88584" offset="-0.17525"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.006728 -0.004973 0.017521" rpy="0.290596 0.342593 -1.777733"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.045169 0.027972 0.042051" rpy="1.955172 0.099889 0.745289"/>
    <axis xyz="0.628001 -0.693953 -0.352199"/>
    <limit lower="-0.35258" upper="1.25223" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.029361 0.024911 0.003269" rpy="-1.480280 0.359919 -0.835247"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.17600" upper="1.00918" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.032500" rpy="-2.732658 0.507004 3.093517"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.055449 -0.003759 0.038758" rpy="-1.592854 1.274259 -2.408839"/>
    <axis xyz="0.683804 0.181229 0.706801"/>
    <limit lower="-0.74169" upper="0.43554" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.020670 0.020628 0.014708" rpy="2.765659 -0.318110 0.137765"/>
    <axis xyz="0.888050 0.086213 -0.451591"/>
    <limit lower="-1.10009" upper="0.42091" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.20707" offset="-0.15482"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.009552 -0.011387 -0.020957" rpy="-0.973230 0.476154 1.588285"/>
    <axis xyz="0.269803 -0.195392 -0.942883"/>
    <limit lower="-1.16105" upper="0.27213" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.13246" offset="-0.27111"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000357 0.024652 -0.005211" rpy="2.240480 -1.231182 2.514807"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.38973" upper="0.62064" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.77332" offset="-0.00292"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.017979" rpy="-2.203910 -1.380938 -1.087573"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.067183 0.001920 0.008581" rpy="0.494126 0.584172 2.390012"/>
    <axis xyz="0.753008 -0.654167 0.071024"/>
    <limit lower="-0.62406" upper="0.49784" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.021880 -0.024491 0.006407" rpy="-1.377633 0.071084 2.426320"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49116" upper="0.62629" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.90689" offset="0.01033"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 -0.000000 0.025024" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29727" upper="0.56502" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.67947" offset="0.09100"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.000000 -0.000000 0.010784" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84810" upper="0.26947" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.90700" offset="-0.23208"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 -0.000000 0.007979" rpy="-0.516706 1.227027 -2.715037"/>
  </joint>
</robot>
