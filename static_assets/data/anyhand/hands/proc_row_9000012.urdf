<?xml version="1.0"?>
<robot name="proc_row_9000012">
  <link name="post">
    <visual><origin xyz="-0.008394 0.036717 0.036267" rpy="-0.505347 -0.655572 -0.609058"/><geometry><cylinder radius="0.017996" length="0.104573"/></geometry></visual>
    <collision><origin xyz="-0.008394 0.036717 0.036267" rpy="-0.505347 -0.655572 -0.609058"/><geometry><cylinder radius="0.017996" length="0.104573"/></geometry></collision>
    <inertial><origin xyz="-0.008394 0.036717 0.036267"/><mass value="0.50000"/><inertia ixx="2.1871e-03" ixy="0" ixz="0" iyy="2.1871e-03" iyz="0" izz="2.1871e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.050615" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.082279 0.024261 0.101231"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050615" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.082279 0.024261 0.101231"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050615"/><mass value="0.30000"/><inertia ixx="3.0743e-04" ixy="0" ixz="0" iyy="3.0743e-04" iyz="0" izz="3.0743e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007090"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007090"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0054e-07" ixy="0" ixz="0" iyy="1.0054e-07" iyz="0" izz="1.0054e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.017295" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007090" length="0.034589"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017295" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007090" length="0.034589"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017295"/><mass value="0.01000"/><inertia ixx="4.7857e-06" ixy="0" ixz="0" iyy="4.7857e-06" iyz="0" izz="4.7857e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012512" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006523" length="0.025024"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012512" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006523" length="0.025024"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012512"/><mass value="0.01000"/><inertia ixx="2.5047e-06" ixy="0" ixz="0" iyy="2.5047e-06" iyz="0" izz="2.5047e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007588" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011912 0.011912 0.015176"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007588" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011912 0.011912 0.015176"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007588"/><mass value="0.01000"/><inertia ixx="2.3031e-07" ixy="0" ixz="0" iyy="2.3031e-07" iyz="0" izz="2.3031e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.003013" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006027"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003013" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006027"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003013"/><mass value="0.00400"/><inertia ixx="5.8113e-08" ixy="0" ixz="0" iyy="5.8113e-08" iyz="0" izz="5.8113e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.011574 0.002240 0.013770" rpy="0.663322 -0.268888 2.089697"/><geometry><box size="0.012891 0.012891 0.036253"/></geometry></visual>
    <collision><origin xyz="0.011574 0.002240 0.013770" rpy="0.663322 -0.268888 2.089697"/><geometry><box size="0.012891 0.012891 0.036253"/></geometry></collision>
    <inertial><origin xyz="0.011574 0.002240 0.013770"/><mass value="0.01000"/><inertia ixx="1.3143e-06" ixy="0" ixz="0" iyy="1.3143e-06" iyz="0" izz="1.3143e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.009006 -0.012361 0.005453" rpy="-1.217330 -0.244876 2.422739"/><geometry><cylinder radius="0.005930" length="0.032474"/></geometry></visual>
    <collision><origin xyz="-0.009006 -0.012361 0.005453" rpy="-1.217330 -0.244876 2.422739"/><geometry><cylinder radius="0.005930" length="0.032474"/></geometry></collision>
    <inertial><origin xyz="-0.009006 -0.012361 0.005453"/><mass value="0.01000"/><inertia ixx="4.2183e-06" ixy="0" ixz="0" iyy="4.2183e-06" iyz="0" izz="4.2183e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009189" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010829 0.010829 0.018377"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009189" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010829 0.010829 0.018377"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009189"/><mass value="0.01000"/><inertia ixx="3.3773e-07" ixy="0" ixz="0" iyy="3.3773e-07" iyz="0" izz="3.3773e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.031518" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012891 0.012891 0.063036"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031518" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012891 0.012891 0.063036"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031518"/><mass value="0.01000"/><inertia ixx="3.9736e-06" ixy="0" ixz="0" iyy="3.9736e-06" iyz="0" izz="3.9736e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.010754 0.003120 -0.002737" rpy="-2.782160 1.314335 0.088184"/><geometry><box size="0.011860 0.011860 0.023055"/></geometry></visual>
    <collision><origin xyz="-0.010754 0.003120 -0.002737" rpy="-2.782160 1.314335 0.088184"/><geometry><box size="0.011860 0.011860 0.023055"/></geometry></collision>
    <inertial><origin xyz="-0.010754 0.003120 -0.002737"/><mass value="0.01000"/><inertia ixx="5.3151e-07" ixy="0" ixz="0" iyy="5.3151e-07" iyz="0" izz="5.3151e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.024134" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012891 0.012891 0.048268"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024134" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012891 0.012891 0.048268"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024134"/><mass value="0.01000"/><inertia ixx="2.3298e-06" ixy="0" ixz="0" iyy="2.3298e-06" iyz="0" izz="2.3298e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.020438" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005930" length="0.040876"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020438" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005930" length="0.040876"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020438"/><mass value="0.01000"/><inertia ixx="6.6835e-06" ixy="0" ixz="0" iyy="6.6835e-06" iyz="0" izz="6.6835e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.029469" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006446" length="0.058938"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029469" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006446" length="0.058938"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029469"/><mass value="0.01000"/><inertia ixx="1.3895e-05" ixy="0" ixz="0" iyy="1.3895e-05" iyz="0" izz="1.3895e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.022112" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011860 0.011860 0.044225"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022112" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011860 0.011860 0.044225"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022112"/><mass value="0.01000"/><inertia ixx="1.9558e-06" ixy="0" ixz="0" iyy="1.9558e-06" iyz="0" izz="1.9558e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.024822 0.006745 -0.021455" rpy="1.065449 -0.655572 -0.609058"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.033829 -0.030053 0.026134" rpy="-1.570796 -0.000000 2.653536"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.91025" upper="0.91025" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00889" upper="0.99735" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.034589" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85554" upper="0.18816" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.025024" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.17317" upper="-0.03289" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.000000 0.000000 0.015176" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.027625 -0.000864 0.109676" rpy="0.072618 -0.742436 -2.182758"/>
    <axis xyz="-0.478106 0.837162 0.265660"/>
    <limit lower="-0.09451" upper="1.01785" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.023148 0.004481 0.027539" rpy="-2.006461 1.020214 -1.103600"/>
    <axis xyz="0.730110 -0.638877 -0.242436"/>
    <limit lower="-1.17474" upper="0.03743" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.018012 -0.024723 0.010906" rpy="-1.217330 -0.244876 2.422739"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.18147" upper="1.22801" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-0.78087" offset="0.26070"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.018377" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.009208 -0.000213 0.109676" rpy="0.000000 -0.081888 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.063036" rpy="2.290980 1.202494 -0.792864"/>
    <axis xyz="-0.252674 -0.022340 0.967294"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.009208 -0.005388 0.109676" rpy="0.000000 0.045868 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.048268" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.027625 -0.001218 0.109676" rpy="0.000000 -0.030938 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.31299" upper="0.09543" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.058938" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.10744" upper="0.19675" effort="2" velocity="4"/>
  </joint>
</robot>
