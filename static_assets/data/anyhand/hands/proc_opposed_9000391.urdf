<?xml version="1.0"?>
<robot name="proc_opposed_9000391">
  <link name="post">
    <visual><origin xyz="-0.092505 0.024640 -0.054183" rpy="2.116516 -0.320685 -2.020243"/><geometry><cylinder radius="0.021909" length="0.220001"/></geometry></visual>
    <collision><origin xyz="-0.092505 0.024640 -0.054183" rpy="2.116516 -0.320685 -2.020243"/><geometry><cylinder radius="0.021909" length="0.220001"/></geometry></collision>
    <inertial><origin xyz="-0.092505 0.024640 -0.054183"/><mass value="0.50000"/><inertia ixx="9.6801e-03" ixy="0" ixz="0" iyy="9.6801e-03" iyz="0" izz="9.6801e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.005485 -0.015018 -0.007570" rpy="2.169227 -0.708102 -0.767545"/><geometry><box size="0.068627 0.081700 0.035380"/></geometry></visual>
    <collision><origin xyz="-0.005485 -0.015018 -0.007570" rpy="2.169227 -0.708102 -0.767545"/><geometry><box size="0.068627 0.081700 0.035380"/></geometry></collision>
    <inertial><origin xyz="-0.005485 -0.015018 -0.007570"/><mass value="0.30000"/><inertia ixx="2.0025e-04" ixy="0" ixz="0" iyy="2.0025e-04" iyz="0" izz="2.0025e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010440"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010440"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1798e-07" ixy="0" ixz="0" iyy="2.1798e-07" iyz="0" izz="2.1798e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.019272 -0.014752 0.006732" rpy="0.955928 -1.088993 -0.358301"/><geometry><cylinder radius="0.010440" length="0.050374"/></geometry></visual>
    <collision><origin xyz="-0.019272 -0.014752 0.006732" rpy="0.955928 -1.088993 -0.358301"/><geometry><cylinder radius="0.010440" length="0.050374"/></geometry></collision>
    <inertial><origin xyz="-0.019272 -0.014752 0.006732"/><mass value="0.01000"/><inertia ixx="1.0150e-05" ixy="0" ixz="0" iyy="1.0150e-05" iyz="0" izz="1.0150e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.006140 -0.018454 0.011391" rpy="1.035534 0.135508 0.241231"/><geometry><box size="0.019209 0.019209 0.045078"/></geometry></visual>
    <collision><origin xyz="0.006140 -0.018454 0.011391" rpy="1.035534 0.135508 0.241231"/><geometry><box size="0.019209 0.019209 0.045078"/></geometry></collision>
    <inertial><origin xyz="0.006140 -0.018454 0.011391"/><mass value="0.01000"/><inertia ixx="2.0320e-06" ixy="0" ixz="0" iyy="2.0320e-06" iyz="0" izz="2.0320e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-3.071932 0.465685 -0.070028"/><geometry><sphere radius="0.010440"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-3.071932 0.465685 -0.070028"/><geometry><sphere radius="0.010440"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1798e-07" ixy="0" ixz="0" iyy="2.1798e-07" iyz="0" izz="2.1798e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.018910 0.016313 0.016305" rpy="0.991240 0.059917 2.243434"/><geometry><box size="0.020879 0.020879 0.059651"/></geometry></visual>
    <collision><origin xyz="0.018910 0.016313 0.016305" rpy="0.991240 0.059917 2.243434"/><geometry><box size="0.020879 0.020879 0.059651"/></geometry></collision>
    <inertial><origin xyz="0.018910 0.016313 0.016305"/><mass value="0.01000"/><inertia ixx="3.5582e-06" ixy="0" ixz="0" iyy="3.5582e-06" iyz="0" izz="3.5582e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.023055" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009605" length="0.046110"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023055" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009605" length="0.046110"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023055"/><mass value="0.01000"/><inertia ixx="8.5046e-06" ixy="0" ixz="0" iyy="8.5046e-06" iyz="0" izz="8.5046e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010440"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010440"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1798e-07" ixy="0" ixz="0" iyy="2.1798e-07" iyz="0" izz="2.1798e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.015516" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020879 0.020879 0.031032"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015516" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020879 0.020879 0.031032"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015516"/><mass value="0.01000"/><inertia ixx="9.6297e-07" ixy="0" ixz="0" iyy="9.6297e-07" iyz="0" izz="9.6297e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.014439" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019209 0.019209 0.028878"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014439" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019209 0.019209 0.028878"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014439"/><mass value="0.01000"/><inertia ixx="8.3396e-07" ixy="0" ixz="0" iyy="8.3396e-07" iyz="0" izz="8.3396e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.012053" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017539 0.017539 0.024106"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012053" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017539 0.017539 0.024106"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012053"/><mass value="0.01000"/><inertia ixx="5.8110e-07" ixy="0" ixz="0" iyy="5.8110e-07" iyz="0" izz="5.8110e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.747157 -0.310581 -1.896428"/><geometry><sphere radius="0.010440"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.747157 -0.310581 -1.896428"/><geometry><sphere radius="0.010440"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1798e-07" ixy="0" ixz="0" iyy="2.1798e-07" iyz="0" izz="2.1798e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.021823" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010440" length="0.043646"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021823" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010440" length="0.043646"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021823"/><mass value="0.01000"/><inertia ixx="7.6197e-06" ixy="0" ixz="0" iyy="7.6197e-06" iyz="0" izz="7.6197e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.012782" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019209 0.019209 0.025565"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012782" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019209 0.019209 0.025565"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012782"/><mass value="0.01000"/><inertia ixx="6.5356e-07" ixy="0" ixz="0" iyy="6.5356e-07" iyz="0" izz="6.5356e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.007781 0.007090 -0.004428" rpy="-2.901214 1.160172 -0.477741"/><geometry><box size="0.017539 0.017539 0.022841"/></geometry></visual>
    <collision><origin xyz="-0.007781 0.007090 -0.004428" rpy="-2.901214 1.160172 -0.477741"/><geometry><box size="0.017539 0.017539 0.022841"/></geometry></collision>
    <inertial><origin xyz="-0.007781 0.007090 -0.004428"/><mass value="0.01000"/><inertia ixx="5.2171e-07" ixy="0" ixz="0" iyy="5.2171e-07" iyz="0" izz="5.2171e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000919 -0.006376 -0.005442" rpy="2.479711 0.612826 0.779126"/><geometry><sphere radius="0.008433"/></geometry></visual>
    <collision><origin xyz="0.000919 -0.006376 -0.005442" rpy="2.479711 0.612826 0.779126"/><geometry><sphere radius="0.008433"/></geometry></collision>
    <inertial><origin xyz="0.000919 -0.006376 -0.005442"/><mass value="0.01000"/><inertia ixx="2.8445e-07" ixy="0" ixz="0" iyy="2.8445e-07" iyz="0" izz="2.8445e-07"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010440"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010440"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1798e-07" ixy="0" ixz="0" iyy="2.1798e-07" iyz="0" izz="2.1798e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.039380" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020879 0.020879 0.078760"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039380" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020879 0.020879 0.078760"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039380"/><mass value="0.01000"/><inertia ixx="6.2031e-06" ixy="0" ixz="0" iyy="6.2031e-06" iyz="0" izz="6.2031e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="1.873019 -0.186584 0.624290"/>
    <axis xyz="-0.761225 0.578130 0.293772"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.001266 0.001130 0.001058" rpy="-1.447041 -0.523122 -3.086989"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.046233 -0.030967 -0.016814" rpy="2.044811 -0.708102 -0.767545"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.23181" upper="0.23181" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.142659 0.871314 -0.831155"/>
    <axis xyz="-0.433951 0.162499 -0.886161"/>
    <limit lower="-1.00643" upper="0.42916" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.038545 -0.029504 0.013465" rpy="0.509651 -1.173243 -0.987067"/>
    <axis xyz="-0.962143 -0.236708 0.135094"/>
    <limit lower="-1.57989" upper="-0.02272" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.035370 -0.041450 -0.003888" rpy="-1.502556 -0.781584 -0.129800"/>
    <axis xyz="-0.441978 0.100777 -0.891347"/>
    <limit lower="-0.41460" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.129604 0.260209 2.524591"/>
    <axis xyz="0.621933 -0.780778 0.059881"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.037820 0.032627 0.032609" rpy="0.991240 0.059917 2.243434"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.046110" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.024506 -0.051932 0.009038" rpy="2.136062 -0.708102 -0.767545"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.26699" upper="0.26699" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13093" upper="0.44912" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.031032" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01626" upper="-0.00860" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.028878" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86815" upper="-0.02973" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="0.73280" offset="-0.07343"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.024106" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.005146 -0.029263 -0.049964" rpy="2.745277 -0.071812 0.455860"/>
    <axis xyz="-0.572120 0.429817 0.698524"/>
    <limit lower="0.00000" upper="0.33599" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.747157 -0.310581 -1.896428"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75173" upper="0.27194" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.043646" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.21126" upper="1.04853" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.13297" offset="0.14684"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 -0.000000 0.025565" rpy="2.129017 0.749600 -1.065236"/>
    <axis xyz="-0.354488 0.183533 0.916872"/>
    <limit lower="-0.79310" upper="0.17302" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.84610" offset="-0.10707"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.015563 0.014181 -0.008856" rpy="-0.272742 0.710891 -2.102182"/>
    <axis xyz="-0.582048 -0.574792 0.575181"/>
    <limit lower="-1.26479" upper="-0.00948" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.12860" offset="-0.36639"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="0.016581 -0.050228 -0.024112" rpy="-2.363917 0.708102 2.374048"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.25653" upper="0.25653" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16447" upper="1.04258" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.078760" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
