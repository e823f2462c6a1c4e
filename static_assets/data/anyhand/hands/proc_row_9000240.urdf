<?xml version="1.0"?>
<robot name="proc_row_9000240">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.038833" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012577" length="0.077666"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038833" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012577" length="0.077666"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038833"/><mass value="0.50000"/><inertia ixx="1.2064e-03" ixy="0" ixz="0" iyy="1.2064e-03" iyz="0" izz="1.2064e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.016174 -0.044501 0.012300" rpy="-1.305543 -0.286961 -2.869721"/><geometry><box size="0.065812 0.034440 0.097841"/></geometry></visual>
    <collision><origin xyz="0.016174 -0.044501 0.012300" rpy="-1.305543 -0.286961 -2.869721"/><geometry><box size="0.065812 0.034440 0.097841"/></geometry></collision>
    <inertial><origin xyz="0.016174 -0.044501 0.012300"/><mass value="0.30000"/><inertia ixx="2.8719e-04" ixy="0" ixz="0" iyy="2.8719e-04" iyz="0" izz="2.8719e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009150"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009150"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6744e-07" ixy="0" ixz="0" iyy="1.6744e-07" iyz="0" izz="1.6744e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.013302 -0.012188 -0.008789" rpy="-2.449456 0.965688 -3.093974"/><geometry><box size="0.018300 0.018300 0.040136"/></geometry></visual>
    <collision><origin xyz="0.013302 -0.012188 -0.008789" rpy="-2.449456 0.965688 -3.093974"/><geometry><box size="0.018300 0.018300 0.040136"/></geometry></collision>
    <inertial><origin xyz="0.013302 -0.012188 -0.008789"/><mass value="0.01000"/><inertia ixx="1.6109e-06" ixy="0" ixz="0" iyy="1.6109e-06" iyz="0" izz="1.6109e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.006070 -0.003485 0.006119" rpy="-0.806360 -0.314724 -2.380548"/><geometry><box size="0.016836 0.016836 0.018594"/></geometry></visual>
    <collision><origin xyz="0.006070 -0.003485 0.006119" rpy="-0.806360 -0.314724 -2.380548"/><geometry><box size="0.016836 0.016836 0.018594"/></geometry></collision>
    <inertial><origin xyz="0.006070 -0.003485 0.006119"/><mass value="0.01000"/><inertia ixx="3.4574e-07" ixy="0" ixz="0" iyy="3.4574e-07" iyz="0" izz="3.4574e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.004033 0.004019 0.001234" rpy="1.130951 -1.049990 -1.966799"/><geometry><box size="0.015372 0.015372 0.011652"/></geometry></visual>
    <collision><origin xyz="-0.004033 0.004019 0.001234" rpy="1.130951 -1.049990 -1.966799"/><geometry><box size="0.015372 0.015372 0.011652"/></geometry></collision>
    <inertial><origin xyz="-0.004033 0.004019 0.001234"/><mass value="0.01000"/><inertia ixx="2.3629e-07" ixy="0" ixz="0" iyy="2.3629e-07" iyz="0" izz="2.3629e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008318"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008318"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3838e-07" ixy="0" ixz="0" iyy="1.3838e-07" iyz="0" izz="1.3838e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.015153" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008318" length="0.030306"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015153" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008318" length="0.030306"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015153"/><mass value="0.01000"/><inertia ixx="3.6738e-06" ixy="0" ixz="0" iyy="3.6738e-06" iyz="0" izz="3.6738e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013878" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007653" length="0.027757"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013878" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007653" length="0.027757"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013878"/><mass value="0.01000"/><inertia ixx="3.0818e-06" ixy="0" ixz="0" iyy="3.0818e-06" iyz="0" izz="3.0818e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009854" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009854"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009854" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009854"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009854"/><mass value="0.01000"/><inertia ixx="3.8842e-07" ixy="0" ixz="0" iyy="3.8842e-07" iyz="0" izz="3.8842e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.535031 0.024468 -0.773420"/><geometry><sphere radius="0.008318"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.535031 0.024468 -0.773420"/><geometry><sphere radius="0.008318"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3838e-07" ixy="0" ixz="0" iyy="1.3838e-07" iyz="0" izz="1.3838e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.025700" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016636 0.016636 0.051400"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025700" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016636 0.016636 0.051400"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025700"/><mass value="0.01000"/><inertia ixx="2.6420e-06" ixy="0" ixz="0" iyy="2.6420e-06" iyz="0" izz="2.6420e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.015811" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007653" length="0.031623"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015811" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007653" length="0.031623"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015811"/><mass value="0.01000"/><inertia ixx="3.9999e-06" ixy="0" ixz="0" iyy="3.9999e-06" iyz="0" izz="3.9999e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.001387 0.002739 0.001753" rpy="-0.243852 -1.034375 -1.757890"/><geometry><sphere radius="0.007070"/></geometry></visual>
    <collision><origin xyz="0.001387 0.002739 0.001753" rpy="-0.243852 -1.034375 -1.757890"/><geometry><sphere radius="0.007070"/></geometry></collision>
    <inertial><origin xyz="0.001387 0.002739 0.001753"/><mass value="0.00400"/><inertia ixx="7.9983e-08" ixy="0" ixz="0" iyy="7.9983e-08" iyz="0" izz="7.9983e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="2.777322 -0.997700 0.939927"/><geometry><sphere radius="0.008318"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="2.777322 -0.997700 0.939927"/><geometry><sphere radius="0.008318"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3838e-07" ixy="0" ixz="0" iyy="1.3838e-07" iyz="0" izz="1.3838e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.020417" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008318" length="0.040833"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020417" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008318" length="0.040833"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020417"/><mass value="0.01000"/><inertia ixx="6.6694e-06" ixy="0" ixz="0" iyy="6.6694e-06" iyz="0" izz="6.6694e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.005972 -0.012938 0.005064" rpy="-0.978216 -0.927825 3.079786"/><geometry><box size="0.015305 0.015305 0.030246"/></geometry></visual>
    <collision><origin xyz="0.005972 -0.012938 0.005064" rpy="-0.978216 -0.927825 3.079786"/><geometry><box size="0.015305 0.015305 0.030246"/></geometry></collision>
    <inertial><origin xyz="0.005972 -0.012938 0.005064"/><mass value="0.01000"/><inertia ixx="9.1483e-07" ixy="0" ixz="0" iyy="9.1483e-07" iyz="0" izz="9.1483e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008855" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013974 0.013974 0.017710"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008855" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013974 0.013974 0.017710"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008855"/><mass value="0.01000"/><inertia ixx="3.1363e-07" ixy="0" ixz="0" iyy="3.1363e-07" iyz="0" izz="3.1363e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.008067" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012643 0.012643 0.016133"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008067" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012643 0.012643 0.016133"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008067"/><mass value="0.01000"/><inertia ixx="2.6028e-07" ixy="0" ixz="0" iyy="2.6028e-07" iyz="0" izz="2.6028e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008318"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008318"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3838e-07" ixy="0" ixz="0" iyy="1.3838e-07" iyz="0" izz="1.3838e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.015887 -0.014154 0.019003" rpy="0.671597 0.553067 -1.426991"/><geometry><box size="0.016636 0.016636 0.057055"/></geometry></visual>
    <collision><origin xyz="-0.015887 -0.014154 0.019003" rpy="0.671597 0.553067 -1.426991"/><geometry><box size="0.016636 0.016636 0.057055"/></geometry></collision>
    <inertial><origin xyz="-0.015887 -0.014154 0.019003"/><mass value="0.01000"/><inertia ixx="3.2553e-06" ixy="0" ixz="0" iyy="3.2553e-06" iyz="0" izz="3.2553e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.006324" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007653"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006324" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007653"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006324"/><mass value="0.01000"/><inertia ixx="2.3425e-07" ixy="0" ixz="0" iyy="2.3425e-07" iyz="0" izz="2.3425e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.029352 -0.019220" rpy="-2.803067 0.193923 -2.797935"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.045477 -0.014214 0.032120" rpy="-0.746680 1.191585 -0.361471"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.91784" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.195555 -0.724611 2.432366"/>
    <axis xyz="0.568207 0.027078 0.822440"/>
    <limit lower="-1.00691" upper="-0.08773" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.026604 -0.024375 -0.017577" rpy="1.873166 -0.166549 -0.129491"/>
    <axis xyz="-0.688549 -0.655802 0.309554"/>
    <limit lower="-0.11594" upper="1.01890" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.012141 -0.006971 0.012237" rpy="-0.631574 1.447880 -2.530041"/>
    <axis xyz="-0.191933 -0.459072 0.867418"/>
    <limit lower="-0.06926" upper="1.01331" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.054573 -0.090749 0.030092" rpy="-1.309834 -0.290849 -2.854659"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.34337" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.09131" upper="0.16006" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.030306" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.36246" upper="0.02990" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.03276" offset="-0.18540"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.027757" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.11584" upper="1.77201" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.24357" offset="0.36489"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.019708" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.042895 -0.094379 0.032314" rpy="1.006246 -0.983896 -2.576809"/>
    <axis xyz="-0.583946 -0.578142 -0.569876"/>
    <limit lower="-0.46547" upper="0.46547" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.535031 0.024468 -0.773420"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.48646" upper="0.01567" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.051400" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.30489" upper="-0.15961" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.69587" offset="-0.22051"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.031623" rpy="1.001328 -0.403215 1.674329"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.030069 -0.099952 0.029018" rpy="1.650525 0.255267 -1.755959"/>
    <axis xyz="-0.577961 0.792870 -0.193181"/>
    <limit lower="-0.33106" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="2.777322 -0.997700 0.939927"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02607" upper="0.63822" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.040833" rpy="-1.197714 -0.405949 -2.280183"/>
    <axis xyz="0.598431 -0.037034 -0.800318"/>
    <limit lower="-0.97597" upper="-0.04719" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.011944 -0.025876 0.010128" rpy="-0.978216 -0.927825 3.079786"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19425" upper="0.61399" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.017710" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73093" upper="0.19883" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-1.02663" offset="-0.05060"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.016133" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.019546 -0.101630 0.036786" rpy="-1.334386 -0.310942 -2.771865"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.24866" upper="0.24866" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.640183 0.590628 1.423446"/>
    <axis xyz="0.121945 -0.842134 -0.525299"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.031773 -0.028308 0.038006" rpy="0.671597 0.553067 -1.426991"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
</robot>
