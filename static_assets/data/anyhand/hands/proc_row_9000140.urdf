<?xml version="1.0"?>
<robot name="proc_row_9000140">
  <link name="post">
    <visual><origin xyz="-0.047244 -0.059533 -0.039540" rpy="-2.175354 0.623230 2.087501"/><geometry><cylinder radius="0.012817" length="0.171342"/></geometry></visual>
    <collision><origin xyz="-0.047244 -0.059533 -0.039540" rpy="-2.175354 0.623230 2.087501"/><geometry><cylinder radius="0.012817" length="0.171342"/></geometry></collision>
    <inertial><origin xyz="-0.047244 -0.059533 -0.039540"/><mass value="0.50000"/><inertia ixx="5.8716e-03" ixy="0" ixz="0" iyy="5.8716e-03" iyz="0" izz="5.8716e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.030530 0.012820 0.013418" rpy="1.003405 -0.797108 2.396088"/><geometry><cylinder radius="0.037082" length="0.071456"/></geometry></visual>
    <collision><origin xyz="0.030530 0.012820 0.013418" rpy="1.003405 -0.797108 2.396088"/><geometry><cylinder radius="0.037082" length="0.071456"/></geometry></collision>
    <inertial><origin xyz="0.030530 0.012820 0.013418"/><mass value="0.30000"/><inertia ixx="6.1272e-04" ixy="0" ixz="0" iyy="6.1272e-04" iyz="0" izz="6.1272e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008091"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008091"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3094e-07" ixy="0" ixz="0" iyy="1.3094e-07" iyz="0" izz="1.3094e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.026028" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016183 0.016183 0.052056"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026028" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016183 0.016183 0.052056"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026028"/><mass value="0.01000"/><inertia ixx="2.7098e-06" ixy="0" ixz="0" iyy="2.7098e-06" iyz="0" izz="2.7098e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.015342 -0.000046 0.000153" rpy="1.556315 -0.811580 1.578303"/><geometry><cylinder radius="0.007444" length="0.030685"/></geometry></visual>
    <collision><origin xyz="0.015342 -0.000046 0.000153" rpy="1.556315 -0.811580 1.578303"/><geometry><cylinder radius="0.007444" length="0.030685"/></geometry></collision>
    <inertial><origin xyz="0.015342 -0.000046 0.000153"/><mass value="0.01000"/><inertia ixx="3.7663e-06" ixy="0" ixz="0" iyy="3.7663e-06" iyz="0" izz="3.7663e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007356"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007356"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0822e-07" ixy="0" ixz="0" iyy="1.0822e-07" iyz="0" izz="1.0822e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.024866 0.007748 0.001344" rpy="-1.504160 0.686220 -1.226497"/><geometry><box size="0.014712 0.014712 0.052160"/></geometry></visual>
    <collision><origin xyz="0.024866 0.007748 0.001344" rpy="-1.504160 0.686220 -1.226497"/><geometry><box size="0.014712 0.014712 0.052160"/></geometry></collision>
    <inertial><origin xyz="0.024866 0.007748 0.001344"/><mass value="0.01000"/><inertia ixx="2.7207e-06" ixy="0" ixz="0" iyy="2.7207e-06" iyz="0" izz="2.7207e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.002927 0.001286 0.019816" rpy="-0.156305 -0.034052 0.943967"/><geometry><cylinder radius="0.006767" length="0.040145"/></geometry></visual>
    <collision><origin xyz="-0.002927 0.001286 0.019816" rpy="-0.156305 -0.034052 0.943967"/><geometry><cylinder radius="0.006767" length="0.040145"/></geometry></collision>
    <inertial><origin xyz="-0.002927 0.001286 0.019816"/><mass value="0.01000"/><inertia ixx="6.4464e-06" ixy="0" ixz="0" iyy="6.4464e-06" iyz="0" izz="6.4464e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003126" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006253"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003126" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006253"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003126"/><mass value="0.00400"/><inertia ixx="6.2550e-08" ixy="0" ixz="0" iyy="6.2550e-08" iyz="0" izz="6.2550e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.078904 -0.483980 0.663594"/><geometry><sphere radius="0.007356"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.078904 -0.483980 0.663594"/><geometry><sphere radius="0.007356"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0822e-07" ixy="0" ixz="0" iyy="1.0822e-07" iyz="0" izz="1.0822e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.017064" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007356" length="0.034127"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017064" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007356" length="0.034127"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017064"/><mass value="0.01000"/><inertia ixx="4.6587e-06" ixy="0" ixz="0" iyy="4.6587e-06" iyz="0" izz="4.6587e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.005449 -0.009930 -0.011082" rpy="2.444357 -0.422119 -0.956815"/><geometry><cylinder radius="0.006767" length="0.031693"/></geometry></visual>
    <collision><origin xyz="-0.005449 -0.009930 -0.011082" rpy="2.444357 -0.422119 -0.956815"/><geometry><cylinder radius="0.006767" length="0.031693"/></geometry></collision>
    <inertial><origin xyz="-0.005449 -0.009930 -0.011082"/><mass value="0.01000"/><inertia ixx="4.0177e-06" ixy="0" ixz="0" iyy="4.0177e-06" iyz="0" izz="4.0177e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008644" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012358 0.012358 0.017287"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008644" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012358 0.012358 0.017287"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008644"/><mass value="0.01000"/><inertia ixx="2.9885e-07" ixy="0" ixz="0" iyy="2.9885e-07" iyz="0" izz="2.9885e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.002617 -0.001875 -0.000337" rpy="-1.676664 0.165984 2.174911"/><geometry><cylinder radius="0.005590" length="0.006473"/></geometry></visual>
    <collision><origin xyz="-0.002617 -0.001875 -0.000337" rpy="-1.676664 0.165984 2.174911"/><geometry><cylinder radius="0.005590" length="0.006473"/></geometry></collision>
    <inertial><origin xyz="-0.002617 -0.001875 -0.000337"/><mass value="0.01000"/><inertia ixx="1.6762e-07" ixy="0" ixz="0" iyy="1.6762e-07" iyz="0" izz="1.6762e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.142281 0.220921 -0.714452"/><geometry><sphere radius="0.007356"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.142281 0.220921 -0.714452"/><geometry><sphere radius="0.007356"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0822e-07" ixy="0" ixz="0" iyy="1.0822e-07" iyz="0" izz="1.0822e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.004669 0.012644 -0.001669" rpy="1.694674 0.104307 2.800793"/><geometry><cylinder radius="0.007356" length="0.027163"/></geometry></visual>
    <collision><origin xyz="0.004669 0.012644 -0.001669" rpy="1.694674 0.104307 2.800793"/><geometry><cylinder radius="0.007356" length="0.027163"/></geometry></collision>
    <inertial><origin xyz="0.004669 0.012644 -0.001669"/><mass value="0.01000"/><inertia ixx="2.9513e-06" ixy="0" ixz="0" iyy="2.9513e-06" iyz="0" izz="2.9513e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.006523 -0.004890 0.009690" rpy="0.089191 0.694672 -0.504419"/><geometry><cylinder radius="0.006767" length="0.025327"/></geometry></visual>
    <collision><origin xyz="0.006523 -0.004890 0.009690" rpy="0.089191 0.694672 -0.504419"/><geometry><cylinder radius="0.006767" length="0.025327"/></geometry></collision>
    <inertial><origin xyz="0.006523 -0.004890 0.009690"/><mass value="0.01000"/><inertia ixx="2.5659e-06" ixy="0" ixz="0" iyy="2.5659e-06" iyz="0" izz="2.5659e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.005552" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006179"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005552" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006179"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005552"/><mass value="0.01000"/><inertia ixx="1.5272e-07" ixy="0" ixz="0" iyy="1.5272e-07" iyz="0" izz="1.5272e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007356"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007356"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0822e-07" ixy="0" ixz="0" iyy="1.0822e-07" iyz="0" izz="1.0822e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014657" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014712 0.014712 0.029313"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014657" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014712 0.014712 0.029313"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014657"/><mass value="0.01000"/><inertia ixx="8.5926e-07" ixy="0" ixz="0" iyy="8.5926e-07" iyz="0" izz="8.5926e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013376" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006767" length="0.026752"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013376" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006767" length="0.026752"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013376"/><mass value="0.01000"/><inertia ixx="2.8626e-06" ixy="0" ixz="0" iyy="2.8626e-06" iyz="0" izz="2.8626e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.010221 -0.003352 0.005834" rpy="1.028014 -0.394943 1.481943"/><geometry><box size="0.012358 0.012358 0.024473"/></geometry></visual>
    <collision><origin xyz="0.010221 -0.003352 0.005834" rpy="1.028014 -0.394943 1.481943"/><geometry><box size="0.012358 0.012358 0.024473"/></geometry></collision>
    <inertial><origin xyz="0.010221 -0.003352 0.005834"/><mass value="0.01000"/><inertia ixx="5.9895e-07" ixy="0" ixz="0" iyy="5.9895e-07" iyz="0" izz="5.9895e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 0.000000 0.005678" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011181 0.011181 0.011357"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005678" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011181 0.011181 0.011357"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005678"/><mass value="0.01000"/><inertia ixx="1.2897e-07" ixy="0" ixz="0" iyy="1.2897e-07" iyz="0" izz="1.2897e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.037232 0.024227 0.003717" rpy="2.490505 -0.986753 -2.565643"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.027958 0.030122 -0.048182" rpy="-2.733126 -0.331730 -1.313274"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.62946" upper="0.62946" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99605" upper="0.07779" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.052056" rpy="-0.292114 -1.560387 -2.090300"/>
    <axis xyz="-0.005167 0.688334 0.725376"/>
    <limit lower="0.01797" upper="1.44529" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.030683 -0.000092 0.000306" rpy="-1.330697 -0.507303 1.218538"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.078268 0.020806 0.017214" rpy="1.063752 -0.831056 2.313124"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.35734" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.399096 -1.264524 -0.523454"/>
    <axis xyz="0.261134 -0.728243 -0.633618"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.049733 0.015495 0.002687" rpy="-1.416453 -0.238449 -1.432270"/>
    <axis xyz="0.586240 0.809422 0.034045"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.005853 0.002572 0.039632" rpy="-0.156305 -0.034052 0.943967"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.072287 0.024630 0.027171" rpy="1.536504 -0.228978 3.109676"/>
    <axis xyz="-0.032190 -0.624692 0.780208"/>
    <limit lower="0.00000" upper="0.22382" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.078904 -0.483980 0.663594"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68481" upper="-0.08481" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.034127" rpy="-2.410953 0.351044 -0.976786"/>
    <axis xyz="-0.525556 0.745615 -0.409694"/>
    <limit lower="-0.78647" upper="-0.04085" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.010898 -0.019860 -0.022163" rpy="2.444357 -0.422119 -0.956815"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83049" upper="0.08271" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.017287" rpy="-1.748819 0.941565 2.830237"/>
    <axis xyz="-0.560226 0.811694 -0.165222"/>
    <limit lower="-0.01065" upper="0.61201" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.005234 -0.003750 -0.000675" rpy="-1.676664 0.165984 2.174911"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.065560 0.036067 0.031547" rpy="-2.807896 -0.424366 1.672254"/>
    <axis xyz="0.493624 0.287850 0.820657"/>
    <limit lower="-0.38725" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.380451 -0.070044 2.101104"/>
    <axis xyz="0.937365 -0.332424 0.104118"/>
    <limit lower="-0.89021" upper="0.19097" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.009339 0.025288 -0.003338" rpy="1.527159 -0.401746 2.123440"/>
    <axis xyz="0.672581 -0.371301 -0.640134"/>
    <limit lower="0.02305" upper="1.32575" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.11239" offset="0.28548"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.013047 -0.009779 0.019381" rpy="0.089191 0.694672 -0.504419"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11352" upper="-0.16950" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.78065" offset="-0.36857"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.011104" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.059619 0.039483 0.041803" rpy="1.095968 -0.846532 2.269819"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.24626" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00842" upper="0.59158" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.029313" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83361" upper="-0.20870" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.87486" offset="-0.26606"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.026752" rpy="-0.521514 -0.988609 -1.421281"/>
    <axis xyz="-0.081905 -0.919377 -0.384756"/>
    <limit lower="-0.56018" upper="0.14385" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.00671" offset="0.08538"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.020442 -0.006704 0.011668" rpy="1.028014 -0.394943 1.481943"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00976" upper="0.74029" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.05088" offset="0.06860"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.011357" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
