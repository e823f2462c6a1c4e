<?xml version="1.0"?>
<robot name="proc_row_9000435">
  <link name="post">
    <visual><origin xyz="0.023426 -0.055516 -0.107622" rpy="2.947837 0.475231 1.564972"/><geometry><cylinder radius="0.013845" length="0.246684"/></geometry></visual>
    <collision><origin xyz="0.023426 -0.055516 -0.107622" rpy="2.947837 0.475231 1.564972"/><geometry><cylinder radius="0.013845" length="0.246684"/></geometry></collision>
    <inertial><origin xyz="0.023426 -0.055516 -0.107622"/><mass value="0.50000"/><inertia ixx="1.2171e-02" ixy="0" ixz="0" iyy="1.2171e-02" iyz="0" izz="1.2171e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.002397 0.017503 0.026812" rpy="-0.565170 0.149846 0.367267"/><geometry><box size="0.071241 0.029841 0.064219"/></geometry></visual>
    <collision><origin xyz="-0.002397 0.017503 0.026812" rpy="-0.565170 0.149846 0.367267"/><geometry><box size="0.071241 0.029841 0.064219"/></geometry></collision>
    <inertial><origin xyz="-0.002397 0.017503 0.026812"/><mass value="0.30000"/><inertia ixx="1.5226e-04" ixy="0" ixz="0" iyy="1.5226e-04" iyz="0" izz="1.5226e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008845"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008845"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5648e-07" ixy="0" ixz="0" iyy="1.5648e-07" iyz="0" izz="1.5648e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021575" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008845" length="0.043150"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021575" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008845" length="0.043150"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021575"/><mass value="0.01000"/><inertia ixx="7.4476e-06" ixy="0" ixz="0" iyy="7.4476e-06" iyz="0" izz="7.4476e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.016818 0.008050 0.008982" rpy="-1.035727 0.552640 1.426056"/><geometry><box size="0.016275 0.016275 0.041392"/></geometry></visual>
    <collision><origin xyz="-0.016818 0.008050 0.008982" rpy="-1.035727 0.552640 1.426056"/><geometry><box size="0.016275 0.016275 0.041392"/></geometry></collision>
    <inertial><origin xyz="-0.016818 0.008050 0.008982"/><mass value="0.01000"/><inertia ixx="1.7133e-06" ixy="0" ixz="0" iyy="1.7133e-06" iyz="0" izz="1.7133e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.037899" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016082 0.016082 0.075798"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037899" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016082 0.016082 0.075798"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037899"/><mass value="0.01000"/><inertia ixx="5.7454e-06" ixy="0" ixz="0" iyy="5.7454e-06" iyz="0" izz="5.7454e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.001025 -0.000413 -0.003234" rpy="2.923356 -0.248401 0.350714"/><geometry><sphere radius="0.006835"/></geometry></visual>
    <collision><origin xyz="0.001025 -0.000413 -0.003234" rpy="2.923356 -0.248401 0.350714"/><geometry><sphere radius="0.006835"/></geometry></collision>
    <inertial><origin xyz="0.001025 -0.000413 -0.003234"/><mass value="0.00400"/><inertia ixx="7.4748e-08" ixy="0" ixz="0" iyy="7.4748e-08" iyz="0" izz="7.4748e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.015712 -0.011213 0.003226" rpy="-1.018319 -1.251238 1.661096"/><geometry><cylinder radius="0.008041" length="0.039141"/></geometry></visual>
    <collision><origin xyz="-0.015712 -0.011213 0.003226" rpy="-1.018319 -1.251238 1.661096"/><geometry><cylinder radius="0.008041" length="0.039141"/></geometry></collision>
    <inertial><origin xyz="-0.015712 -0.011213 0.003226"/><mass value="0.01000"/><inertia ixx="6.1281e-06" ixy="0" ixz="0" iyy="6.1281e-06" iyz="0" izz="6.1281e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014503" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007398" length="0.029006"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014503" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007398" length="0.029006"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014503"/><mass value="0.01000"/><inertia ixx="3.3653e-06" ixy="0" ixz="0" iyy="3.3653e-06" iyz="0" izz="3.3653e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011483" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006755" length="0.022967"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011483" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006755" length="0.022967"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011483"/><mass value="0.01000"/><inertia ixx="2.1099e-06" ixy="0" ixz="0" iyy="2.1099e-06" iyz="0" izz="2.1099e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.008811" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006111" length="0.017622"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008811" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006111" length="0.017622"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008811"/><mass value="0.01000"/><inertia ixx="1.2422e-06" ixy="0" ixz="0" iyy="1.2422e-06" iyz="0" izz="1.2422e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.040257" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016082 0.016082 0.080514"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.040257" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016082 0.016082 0.080514"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.040257"/><mass value="0.01000"/><inertia ixx="6.4825e-06" ixy="0" ixz="0" iyy="6.4825e-06" iyz="0" izz="6.4825e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000950 0.011505 -0.022176" rpy="3.055690 0.472801 -1.675347"/><geometry><box size="0.016082 0.016082 0.050001"/></geometry></visual>
    <collision><origin xyz="-0.000950 0.011505 -0.022176" rpy="3.055690 0.472801 -1.675347"/><geometry><box size="0.016082 0.016082 0.050001"/></geometry></collision>
    <inertial><origin xyz="-0.000950 0.011505 -0.022176"/><mass value="0.01000"/><inertia ixx="2.5001e-06" ixy="0" ixz="0" iyy="2.5001e-06" iyz="0" izz="2.5001e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.004413 0.005946 -0.001852" rpy="1.816151 -0.046429 -2.514743"/><geometry><cylinder radius="0.007398" length="0.015266"/></geometry></visual>
    <collision><origin xyz="-0.004413 0.005946 -0.001852" rpy="1.816151 -0.046429 -2.514743"/><geometry><cylinder radius="0.007398" length="0.015266"/></geometry></collision>
    <inertial><origin xyz="-0.004413 0.005946 -0.001852"/><mass value="0.01000"/><inertia ixx="9.3216e-07" ixy="0" ixz="0" iyy="9.3216e-07" iyz="0" izz="9.3216e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.006639" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013509 0.013509 0.013278"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006639" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013509 0.013509 0.013278"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006639"/><mass value="0.01000"/><inertia ixx="1.8250e-07" ixy="0" ixz="0" iyy="1.8250e-07" iyz="0" izz="1.8250e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.002799 0.001306 -0.003513" rpy="2.767735 0.632113 2.992064"/><geometry><sphere radius="0.006111"/></geometry></visual>
    <collision><origin xyz="0.002799 0.001306 -0.003513" rpy="2.767735 0.632113 2.992064"/><geometry><sphere radius="0.006111"/></geometry></collision>
    <inertial><origin xyz="0.002799 0.001306 -0.003513"/><mass value="0.01000"/><inertia ixx="1.4939e-07" ixy="0" ixz="0" iyy="1.4939e-07" iyz="0" izz="1.4939e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.003418" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006835"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003418" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006835"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003418"/><mass value="0.00400"/><inertia ixx="7.4748e-08" ixy="0" ixz="0" iyy="7.4748e-08" iyz="0" izz="7.4748e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.015701 0.009203 0.018062" rpy="-1.171638 0.079860 1.564483"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.020491 -0.020866 0.041812" rpy="-1.152935 0.418633 2.536328"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-1.27009" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.043150" rpy="0.730704 0.948653 -1.358552"/>
    <axis xyz="0.122765 0.842241 -0.524936"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.024867 0.032423 0.065541" rpy="-0.558874 0.050429 0.430146"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19170" upper="1.20366" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.075798" rpy="-3.014558 -0.304480 0.303845"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.010103 0.034014 0.065823" rpy="-1.517202 0.338130 -1.379366"/>
    <axis xyz="-0.028329 0.312867 0.949374"/>
    <limit lower="-0.10049" upper="0.70004" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.031424 -0.022426 0.006453" rpy="-1.018319 -1.251238 1.661096"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68817" upper="-0.03884" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.029006" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73064" upper="-0.01281" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.022967" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68446" upper="-0.08446" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.017622" rpy="2.034057 -1.102152 0.004236"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.001303 0.042352 0.061399" rpy="-0.574069 0.223405 0.319345"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.35045" upper="0.19902" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.015454 0.045176 0.060820" rpy="2.581084 -0.530741 -1.222269"/>
    <axis xyz="0.092912 0.885435 0.455382"/>
    <limit lower="-0.72410" upper="0.01478" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.001899 0.023010 -0.044352" rpy="-0.988429 -1.061613 1.142145"/>
    <axis xyz="-0.809007 -0.585964 0.046412"/>
    <limit lower="-0.10807" upper="0.73961" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.008826 0.011892 -0.003704" rpy="1.816151 -0.046429 -2.514743"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01959" upper="0.61959" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.013278" rpy="2.785686 -0.641386 -3.048237"/>
    <axis xyz="0.797778 -0.120188 0.590851"/>
    <limit lower="-0.74332" upper="0.08645" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_pad"/>
    <origin xyz="0.005597 0.002612 -0.007026" rpy="2.767735 0.632113 2.992064"/>
  </joint>
</robot>
