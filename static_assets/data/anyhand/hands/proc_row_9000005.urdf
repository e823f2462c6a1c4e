<?xml version="1.0"?>
<robot name="proc_row_9000005">
  <link name="post">
    <visual><origin xyz="-0.074391 -0.036622 -0.009045" rpy="-3.045624 -1.461641 -2.780675"/><geometry><cylinder radius="0.021957" length="0.166817"/></geometry></visual>
    <collision><origin xyz="-0.074391 -0.036622 -0.009045" rpy="-3.045624 -1.461641 -2.780675"/><geometry><cylinder radius="0.021957" length="0.166817"/></geometry></collision>
    <inertial><origin xyz="-0.074391 -0.036622 -0.009045"/><mass value="0.50000"/><inertia ixx="5.5656e-03" ixy="0" ixz="0" iyy="5.5656e-03" iyz="0" izz="5.5656e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.038741" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.077891 0.015012 0.077482"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038741" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.077891 0.015012 0.077482"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038741"/><mass value="0.30000"/><inertia ixx="1.8201e-04" ixy="0" ixz="0" iyy="1.8201e-04" iyz="0" izz="1.8201e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-2.505181 -0.804812 1.008951"/><geometry><sphere radius="0.010310"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-2.505181 -0.804812 1.008951"/><geometry><sphere radius="0.010310"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1261e-07" ixy="0" ixz="0" iyy="2.1261e-07" iyz="0" izz="2.1261e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.026177" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020621 0.020621 0.052353"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026177" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020621 0.020621 0.052353"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026177"/><mass value="0.01000"/><inertia ixx="2.7409e-06" ixy="0" ixz="0" iyy="2.7409e-06" iyz="0" izz="2.7409e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012620" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009486" length="0.025239"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012620" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009486" length="0.025239"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012620"/><mass value="0.01000"/><inertia ixx="2.5480e-06" ixy="0" ixz="0" iyy="2.5480e-06" iyz="0" izz="2.5480e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.885164 0.336797 1.593063"/><geometry><sphere radius="0.009373"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.885164 0.336797 1.593063"/><geometry><sphere radius="0.009373"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7571e-07" ixy="0" ixz="0" iyy="1.7571e-07" iyz="0" izz="1.7571e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.024189" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018746 0.018746 0.048378"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024189" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018746 0.018746 0.048378"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024189"/><mass value="0.01000"/><inertia ixx="2.3404e-06" ixy="0" ixz="0" iyy="2.3404e-06" iyz="0" izz="2.3404e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.005256 0.002004 -0.006758" rpy="-2.809224 0.621301 0.170968"/><geometry><box size="0.017246 0.017246 0.017585"/></geometry></visual>
    <collision><origin xyz="-0.005256 0.002004 -0.006758" rpy="-2.809224 0.621301 0.170968"/><geometry><box size="0.017246 0.017246 0.017585"/></geometry></collision>
    <inertial><origin xyz="-0.005256 0.002004 -0.006758"/><mass value="0.01000"/><inertia ixx="3.0923e-07" ixy="0" ixz="0" iyy="3.0923e-07" iyz="0" izz="3.0923e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.006981" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007873"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006981" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007873"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006981"/><mass value="0.01000"/><inertia ixx="2.4796e-07" ixy="0" ixz="0" iyy="2.4796e-07" iyz="0" izz="2.4796e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.421322 0.203422 0.322145"/><geometry><sphere radius="0.009373"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.421322 0.203422 0.322145"/><geometry><sphere radius="0.009373"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7571e-07" ixy="0" ixz="0" iyy="1.7571e-07" iyz="0" izz="1.7571e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.011397 -0.018584 0.013839" rpy="-0.617854 0.853320 -2.877076"/><geometry><cylinder radius="0.009373" length="0.051644"/></geometry></visual>
    <collision><origin xyz="-0.011397 -0.018584 0.013839" rpy="-0.617854 0.853320 -2.877076"/><geometry><cylinder radius="0.009373" length="0.051644"/></geometry></collision>
    <inertial><origin xyz="-0.011397 -0.018584 0.013839"/><mass value="0.01000"/><inertia ixx="1.0668e-05" ixy="0" ixz="0" iyy="1.0668e-05" iyz="0" izz="1.0668e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.025688" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008623" length="0.051376"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025688" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008623" length="0.051376"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025688"/><mass value="0.01000"/><inertia ixx="1.0558e-05" ixy="0" ixz="0" iyy="1.0558e-05" iyz="0" izz="1.0558e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009373"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009373"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7571e-07" ixy="0" ixz="0" iyy="1.7571e-07" iyz="0" izz="1.7571e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.031162" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018746 0.018746 0.062323"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031162" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018746 0.018746 0.062323"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031162"/><mass value="0.01000"/><inertia ixx="3.8842e-06" ixy="0" ixz="0" iyy="3.8842e-06" iyz="0" izz="3.8842e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-3.045624 -1.461641 -2.780675"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.023245 -0.009506" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.031013 -0.028952 0.024910" rpy="0.158789 1.140374 2.238654"/>
    <axis xyz="-0.908789 0.065978 0.412006"/>
    <limit lower="-1.29877" upper="1.29877" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-2.505181 -0.804812 1.008951"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.052353" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.025239" rpy="0.055106 -0.604630 1.971023"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.023015 -0.000806 0.088855" rpy="0.402884 0.892113 -1.532582"/>
    <axis xyz="-0.627311 -0.269821 -0.730533"/>
    <limit lower="-0.35346" upper="0.35346" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.885164 0.336797 1.593063"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02794" upper="0.63843" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.048378" rpy="2.853334 0.640663 -0.032851"/>
    <axis xyz="0.801267 0.138342 -0.582093"/>
    <limit lower="-0.08938" upper="0.76674" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.010511 0.004008 -0.013516" rpy="-2.809224 0.621301 0.170968"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17006" upper="0.47104" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.63204" offset="-0.06357"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.013961" rpy="1.389077 0.219286 1.364835"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.004386 0.088855" rpy="0.420408 0.062678 -0.376865"/>
    <axis xyz="0.367285 -0.839449 0.400535"/>
    <limit lower="-0.21083" upper="0.21083" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.408320 0.547259 2.978339"/>
    <axis xyz="0.634617 0.171895 0.753467"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.022793 -0.037168 0.027678" rpy="-0.617854 0.853320 -2.877076"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.051376" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.023015 -0.001473 0.088855" rpy="0.000000 0.096630 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.43652" upper="0.43652" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.28789" upper="0.07014" effort="2" velocity="4"/>
  </joint>
</robot>
