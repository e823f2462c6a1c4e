<?xml version="1.0"?>
<robot name="proc_row_9000449">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.042676" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074850 0.024394 0.085351"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042676" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074850 0.024394 0.085351"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042676"/><mass value="0.30000"/><inertia ixx="2.1855e-04" ixy="0" ixz="0" iyy="2.1855e-04" iyz="0" izz="2.1855e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.025232" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013935 0.013935 0.050464"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025232" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013935 0.013935 0.050464"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025232"/><mass value="0.01000"/><inertia ixx="2.5466e-06" ixy="0" ixz="0" iyy="2.5466e-06" iyz="0" izz="2.5466e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.019683" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006410" length="0.039367"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019683" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006410" length="0.039367"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019683"/><mass value="0.01000"/><inertia ixx="6.1989e-06" ixy="0" ixz="0" iyy="6.1989e-06" iyz="0" izz="6.1989e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.013469 -0.007361 0.018318" rpy="-0.190882 -0.675070 0.800069"/><geometry><cylinder radius="0.006334" length="0.047797"/></geometry></visual>
    <collision><origin xyz="-0.013469 -0.007361 0.018318" rpy="-0.190882 -0.675070 0.800069"/><geometry><cylinder radius="0.006334" length="0.047797"/></geometry></collision>
    <inertial><origin xyz="-0.013469 -0.007361 0.018318"/><mass value="0.01000"/><inertia ixx="9.1382e-06" ixy="0" ixz="0" iyy="9.1382e-06" iyz="0" izz="9.1382e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013467" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005827" length="0.026933"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013467" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005827" length="0.026933"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013467"/><mass value="0.01000"/><inertia ixx="2.9016e-06" ixy="0" ixz="0" iyy="2.9016e-06" iyz="0" izz="2.9016e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.001994 -0.001703 -0.000609" rpy="1.805622 0.237078 -0.807904"/><geometry><sphere radius="0.005384"/></geometry></visual>
    <collision><origin xyz="-0.001994 -0.001703 -0.000609" rpy="1.805622 0.237078 -0.807904"/><geometry><sphere radius="0.005384"/></geometry></collision>
    <inertial><origin xyz="-0.001994 -0.001703 -0.000609"/><mass value="0.00400"/><inertia ixx="4.6377e-08" ixy="0" ixz="0" iyy="4.6377e-08" iyz="0" izz="4.6377e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.001306 -0.009141 -0.010125" rpy="2.616377 -0.547176 -0.589646"/><geometry><box size="0.012668 0.012668 0.027407"/></geometry></visual>
    <collision><origin xyz="0.001306 -0.009141 -0.010125" rpy="2.616377 -0.547176 -0.589646"/><geometry><box size="0.012668 0.012668 0.027407"/></geometry></collision>
    <inertial><origin xyz="0.001306 -0.009141 -0.010125"/><mass value="0.01000"/><inertia ixx="7.5112e-07" ixy="0" ixz="0" iyy="7.5112e-07" iyz="0" izz="7.5112e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012997" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005827" length="0.025994"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012997" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005827" length="0.025994"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012997"/><mass value="0.01000"/><inertia ixx="2.7027e-06" ixy="0" ixz="0" iyy="2.7027e-06" iyz="0" izz="2.7027e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012824" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005320" length="0.025649"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012824" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005320" length="0.025649"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012824"/><mass value="0.01000"/><inertia ixx="2.6315e-06" ixy="0" ixz="0" iyy="2.6315e-06" iyz="0" izz="2.6315e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.009879" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.009628 0.009628 0.019758"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009879" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.009628 0.009628 0.019758"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009879"/><mass value="0.01000"/><inertia ixx="3.9040e-07" ixy="0" ixz="0" iyy="3.9040e-07" iyz="0" izz="3.9040e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.035231" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006334" length="0.070462"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035231" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006334" length="0.070462"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035231"/><mass value="0.01000"/><inertia ixx="1.9859e-05" ixy="0" ixz="0" iyy="1.9859e-05" iyz="0" izz="1.9859e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.005368 -0.008762 0.007886" rpy="-0.825601 0.455912 -2.206062"/><geometry><cylinder radius="0.005827" length="0.025905"/></geometry></visual>
    <collision><origin xyz="0.005368 -0.008762 0.007886" rpy="-0.825601 0.455912 -2.206062"/><geometry><cylinder radius="0.005827" length="0.025905"/></geometry></collision>
    <inertial><origin xyz="0.005368 -0.008762 0.007886"/><mass value="0.01000"/><inertia ixx="2.6843e-06" ixy="0" ixz="0" iyy="2.6843e-06" iyz="0" izz="2.6843e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.012161" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006334" length="0.024321"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012161" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006334" length="0.024321"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012161"/><mass value="0.01000"/><inertia ixx="2.3661e-06" ixy="0" ixz="0" iyy="2.3661e-06" iyz="0" izz="2.3661e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000872 0.007693 0.001499" rpy="-0.986242 -1.219066 -0.668670"/><geometry><box size="0.011654 0.011654 0.015771"/></geometry></visual>
    <collision><origin xyz="0.000872 0.007693 0.001499" rpy="-0.986242 -1.219066 -0.668670"/><geometry><box size="0.011654 0.011654 0.015771"/></geometry></collision>
    <inertial><origin xyz="0.000872 0.007693 0.001499"/><mass value="0.01000"/><inertia ixx="2.4873e-07" ixy="0" ixz="0" iyy="2.4873e-07" iyz="0" izz="2.4873e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005412" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010641 0.010641 0.010823"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005412" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010641 0.010641 0.010823"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005412"/><mass value="0.01000"/><inertia ixx="1.1714e-07" ixy="0" ixz="0" iyy="1.1714e-07" iyz="0" izz="1.1714e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 0.000000 0.004630" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.004814" length="0.009260"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004630" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.004814" length="0.009260"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004630"/><mass value="0.01000"/><inertia ixx="3.4297e-07" ixy="0" ixz="0" iyy="3.4297e-07" iyz="0" izz="3.4297e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.044302 -0.041070 -0.016013" rpy="-0.088964 -0.117462 -2.514122"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.012197 0.025605" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.033042 -0.027643 0.014699" rpy="-1.570796 -0.000000 2.275599"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02455" upper="1.29619" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.050464" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.11497" upper="0.98206" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.60323" offset="0.15016"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.039367" rpy="1.158994 -0.330282 1.637501"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.024382 0.001065 0.093685" rpy="-0.308139 0.541977 -0.812173"/>
    <axis xyz="-0.543854 -0.560051 -0.624952"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.026937 -0.014723 0.036636" rpy="-0.190882 -0.675070 0.800069"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.026933" rpy="-1.914177 0.834206 -0.015401"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.008127 0.000004 0.093685" rpy="-2.386636 -0.116276 -0.779156"/>
    <axis xyz="0.709789 -0.474880 0.520278"/>
    <limit lower="-0.12833" upper="0.54135" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.002613 -0.018281 -0.020251" rpy="2.616377 -0.547176 -0.589646"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66321" upper="0.19990" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.025994" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04440" upper="0.68324" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.025649" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61685" upper="-0.01685" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.008127 -0.000148 0.093685" rpy="0.000000 -0.118621 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.070462" rpy="-0.837929 -0.427297 2.196192"/>
    <axis xyz="0.532783 0.722700 0.440281"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.010735 -0.017523 0.015772" rpy="0.108478 1.158516 2.415321"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.024382 -0.005159 0.093685" rpy="0.000000 0.097325 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92134" upper="0.08775" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.024321" rpy="1.378321 -0.110751 1.295330"/>
    <axis xyz="-0.270329 0.213585 -0.938778"/>
    <limit lower="-0.84905" upper="-0.04929" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.001743 0.015385 0.002998" rpy="-0.986242 -1.219066 -0.668670"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81222" upper="-0.00947" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.010823" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00936" upper="0.70587" effort="2" velocity="4"/>
  </joint>
</robot>
