<?xml version="1.0"?>
<robot name="proc_row_9000000">
  <link name="palm">
    <visual><origin xyz="0.009253 0.023541 -0.043773" rpy="-3.130907 0.523875 -1.923932"/><geometry><box size="0.061983 0.034256 0.101112"/></geometry></visual>
    <collision><origin xyz="0.009253 0.023541 -0.043773" rpy="-3.130907 0.523875 -1.923932"/><geometry><box size="0.061983 0.034256 0.101112"/></geometry></collision>
    <inertial><origin xyz="0.009253 0.023541 -0.043773"/><mass value="0.30000"/><inertia ixx="3.0671e-04" ixy="0" ixz="0" iyy="3.0671e-04" iyz="0" izz="3.0671e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.000819 -0.003415 -0.001915" rpy="2.287628 -0.754229 -0.773520"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.000819 -0.003415 -0.001915" rpy="2.287628 -0.754229 -0.773520"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.000819 -0.003415 -0.001915"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.8551e-08" ixy="0" ixz="0" iyy="8.8551e-08" iyz="0" izz="8.8551e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.019266 0.016285 -0.009076" rpy="-2.033213 0.709265 -1.182972"/><geometry><cylinder radius="0.006654" length="0.053620"/></geometry></visual>
    <collision><origin xyz="0.019266 0.016285 -0.009076" rpy="-2.033213 0.709265 -1.182972"/><geometry><cylinder radius="0.006654" length="0.053620"/></geometry></collision>
    <inertial><origin xyz="0.019266 0.016285 -0.009076"/><mass value="0.01000"/><inertia ixx="1.1500e-05" ixy="0" ixz="0" iyy="1.1500e-05" iyz="0" izz="1.1500e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.010508 -0.009754 -0.011116" rpy="-2.819133 0.868428 2.805972"/><geometry><box size="0.012243 0.012243 0.036285"/></geometry></visual>
    <collision><origin xyz="0.010508 -0.009754 -0.011116" rpy="-2.819133 0.868428 2.805972"/><geometry><box size="0.012243 0.012243 0.036285"/></geometry></collision>
    <inertial><origin xyz="0.010508 -0.009754 -0.011116"/><mass value="0.01000"/><inertia ixx="1.3166e-06" ixy="0" ixz="0" iyy="1.3166e-06" iyz="0" izz="1.3166e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.002828" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005656"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002828" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005656"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002828"/><mass value="0.00400"/><inertia ixx="5.1183e-08" ixy="0" ixz="0" iyy="5.1183e-08" iyz="0" izz="5.1183e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.026887" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006049" length="0.053775"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026887" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006049" length="0.053775"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026887"/><mass value="0.01000"/><inertia ixx="1.1567e-05" ixy="0" ixz="0" iyy="1.1567e-05" iyz="0" izz="1.1567e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004877 -0.003225 0.006416" rpy="0.723133 0.168274 0.798983"/><geometry><cylinder radius="0.005565" length="0.017360"/></geometry></visual>
    <collision><origin xyz="0.004877 -0.003225 0.006416" rpy="0.723133 0.168274 0.798983"/><geometry><cylinder radius="0.005565" length="0.017360"/></geometry></collision>
    <inertial><origin xyz="0.004877 -0.003225 0.006416"/><mass value="0.01000"/><inertia ixx="1.2055e-06" ixy="0" ixz="0" iyy="1.2055e-06" iyz="0" izz="1.2055e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.038775" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012098 0.012098 0.077549"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038775" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012098 0.012098 0.077549"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038775"/><mass value="0.01000"/><inertia ixx="6.0139e-06" ixy="0" ixz="0" iyy="6.0139e-06" iyz="0" izz="6.0139e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.006305 0.016319 0.016817" rpy="0.682669 -0.466429 -3.005072"/><geometry><cylinder radius="0.006049" length="0.048532"/></geometry></visual>
    <collision><origin xyz="0.006305 0.016319 0.016817" rpy="0.682669 -0.466429 -3.005072"/><geometry><cylinder radius="0.006049" length="0.048532"/></geometry></collision>
    <inertial><origin xyz="0.006305 0.016319 0.016817"/><mass value="0.01000"/><inertia ixx="9.4216e-06" ixy="0" ixz="0" iyy="9.4216e-06" iyz="0" izz="9.4216e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.001257 0.014362 -0.004336" rpy="-1.886411 0.381942 -0.208433"/><geometry><cylinder radius="0.005565" length="0.030110"/></geometry></visual>
    <collision><origin xyz="0.001257 0.014362 -0.004336" rpy="-1.886411 0.381942 -0.208433"/><geometry><cylinder radius="0.005565" length="0.030110"/></geometry></collision>
    <inertial><origin xyz="0.001257 0.014362 -0.004336"/><mass value="0.01000"/><inertia ixx="3.6265e-06" ixy="0" ixz="0" iyy="3.6265e-06" iyz="0" izz="3.6265e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007203" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005081" length="0.014406"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007203" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005081" length="0.014406"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007203"/><mass value="0.01000"/><inertia ixx="8.3019e-07" ixy="0" ixz="0" iyy="8.3019e-07" iyz="0" izz="8.3019e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007000"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007000"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.9598e-07" ixy="0" ixz="0" iyy="1.9598e-07" iyz="0" izz="1.9598e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.013964" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006049" length="0.027929"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013964" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006049" length="0.027929"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013964"/><mass value="0.01000"/><inertia ixx="3.1200e-06" ixy="0" ixz="0" iyy="3.1200e-06" iyz="0" izz="3.1200e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011436" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011130 0.011130 0.022872"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011436" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011130 0.011130 0.022872"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011436"/><mass value="0.01000"/><inertia ixx="5.2311e-07" ixy="0" ixz="0" iyy="5.2311e-07" iyz="0" izz="5.2311e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.003357 0.008990 -0.000108" rpy="1.582523 0.288870 2.787585"/><geometry><box size="0.010162 0.010162 0.019194"/></geometry></visual>
    <collision><origin xyz="0.003357 0.008990 -0.000108" rpy="1.582523 0.288870 2.787585"/><geometry><box size="0.010162 0.010162 0.019194"/></geometry></collision>
    <inertial><origin xyz="0.003357 0.008990 -0.000108"/><mass value="0.01000"/><inertia ixx="3.6840e-07" ixy="0" ixz="0" iyy="3.6840e-07" iyz="0" izz="3.6840e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 0.000000 0.005836" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.009195 0.009195 0.011672"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005836" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.009195 0.009195 0.011672"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005836"/><mass value="0.01000"/><inertia ixx="1.3623e-07" ixy="0" ixz="0" iyy="1.3623e-07" iyz="0" izz="1.3623e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.010487 0.020134 -0.026422" rpy="0.884135 1.351966 -0.530224"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.042856 0.017475 -0.004559" rpy="1.241760 -0.415489 1.898427"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.12217" upper="1.12217" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.079241 -0.801837 -1.145398"/>
    <axis xyz="0.286975 -0.702485 -0.651276"/>
    <limit lower="-0.12155" upper="1.52655" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.038533 0.032570 -0.018152" rpy="-0.544331 0.166850 1.673753"/>
    <axis xyz="0.609983 -0.212773 0.763314"/>
    <limit lower="-1.73732" upper="0.14880" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.08375" offset="-0.03292"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="0.021016 -0.019509 -0.022233" rpy="-2.819133 0.868428 2.805972"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.030715 0.064236 -0.085037" rpy="-3.130188 0.624353 -1.922611"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07361" upper="1.39149" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.053775" rpy="-0.465766 -0.596568 -0.589622"/>
    <axis xyz="0.687585 0.706524 -0.167481"/>
    <limit lower="0.07861" upper="1.01205" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.009753 -0.006450 0.012832" rpy="0.723133 0.168274 0.798983"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.020448 0.056464 -0.091387" rpy="-3.130789 0.542502 -1.923699"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18989" upper="0.19754" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.015352 0.046755 -0.097686" rpy="-2.585663 -0.213620 1.621297"/>
    <axis xyz="0.884869 0.121559 -0.449700"/>
    <limit lower="-0.67602" upper="0.17633" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.012609 0.032637 0.033633" rpy="2.666148 -0.236831 2.885993"/>
    <axis xyz="-0.907859 0.192016 0.372723"/>
    <limit lower="-0.68272" upper="-0.08272" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.002515 0.028724 -0.008673" rpy="-1.886411 0.381942 -0.208433"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65022" upper="-0.05022" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 0.000000 0.014406" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50672" upper="0.15679" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.013999" rpy="-0.434107 -0.155374 1.356891"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.022234 0.032557 -0.103866" rpy="-3.131382 0.436592 -1.924960"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11347" upper="0.82880" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.027929" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69553" upper="-0.09553" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.022872" rpy="1.582795 -0.357325 -2.856901"/>
    <axis xyz="0.899127 -0.332296 0.284869"/>
    <limit lower="-0.78256" upper="-0.02319" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.006713 0.017980 -0.000216" rpy="1.582523 0.288870 2.787585"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72441" upper="0.11057" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.011672" rpy="0.937526 0.131258 2.089421"/>
  </joint>
</robot>
