<?xml version="1.0"?>
<robot name="proc_row_9000405">
  <link name="post">
    <visual><origin xyz="-0.035951 0.041090 -0.104037" rpy="-2.999722 0.463574 -0.542826"/><geometry><cylinder radius="0.016058" length="0.234985"/></geometry></visual>
    <collision><origin xyz="-0.035951 0.041090 -0.104037" rpy="-2.999722 0.463574 -0.542826"/><geometry><cylinder radius="0.016058" length="0.234985"/></geometry></collision>
    <inertial><origin xyz="-0.035951 0.041090 -0.104037"/><mass value="0.50000"/><inertia ixx="1.1044e-02" ixy="0" ixz="0" iyy="1.1044e-02" iyz="0" izz="1.1044e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.021686 -0.018430 -0.019795" rpy="2.193976 -0.208279 0.718846"/><geometry><box size="0.085326 0.033419 0.069333"/></geometry></visual>
    <collision><origin xyz="0.021686 -0.018430 -0.019795" rpy="2.193976 -0.208279 0.718846"/><geometry><box size="0.085326 0.033419 0.069333"/></geometry></collision>
    <inertial><origin xyz="0.021686 -0.018430 -0.019795"/><mass value="0.30000"/><inertia ixx="2.1841e-04" ixy="0" ixz="0" iyy="2.1841e-04" iyz="0" izz="2.1841e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006662"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006662"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.8758e-08" ixy="0" ixz="0" iyy="8.8758e-08" iyz="0" izz="8.8758e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.018724" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013324 0.013324 0.037447"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018724" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013324 0.013324 0.037447"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018724"/><mass value="0.01000"/><inertia ixx="1.4023e-06" ixy="0" ixz="0" iyy="1.4023e-06" iyz="0" izz="1.4023e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011598" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012258 0.012258 0.023195"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011598" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012258 0.012258 0.023195"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011598"/><mass value="0.01000"/><inertia ixx="5.3801e-07" ixy="0" ixz="0" iyy="5.3801e-07" iyz="0" izz="5.3801e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.010450" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010450"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010450" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010450"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010450"/><mass value="0.01000"/><inertia ixx="4.3677e-07" ixy="0" ixz="0" iyy="4.3677e-07" iyz="0" izz="4.3677e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006056"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006056"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.3354e-08" ixy="0" ixz="0" iyy="7.3354e-08" iyz="0" izz="7.3354e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.026365" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012112 0.012112 0.052731"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026365" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012112 0.012112 0.052731"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026365"/><mass value="0.01000"/><inertia ixx="2.7805e-06" ixy="0" ixz="0" iyy="2.7805e-06" iyz="0" izz="2.7805e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.014842 -0.013389 0.005694" rpy="-1.157749 0.819533 -1.994805"/><geometry><cylinder radius="0.005572" length="0.041567"/></geometry></visual>
    <collision><origin xyz="0.014842 -0.013389 0.005694" rpy="-1.157749 0.819533 -1.994805"/><geometry><cylinder radius="0.005572" length="0.041567"/></geometry></collision>
    <inertial><origin xyz="0.014842 -0.013389 0.005694"/><mass value="0.01000"/><inertia ixx="6.9114e-06" ixy="0" ixz="0" iyy="6.9114e-06" iyz="0" izz="6.9114e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006056"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006056"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.3354e-08" ixy="0" ixz="0" iyy="7.3354e-08" iyz="0" izz="7.3354e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.028078" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012112 0.012112 0.056155"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028078" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012112 0.012112 0.056155"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028078"/><mass value="0.01000"/><inertia ixx="3.1534e-06" ixy="0" ixz="0" iyy="3.1534e-06" iyz="0" izz="3.1534e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.003098" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005572"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003098" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005572"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003098"/><mass value="0.01000"/><inertia ixx="1.2417e-07" ixy="0" ixz="0" iyy="1.2417e-07" iyz="0" izz="1.2417e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="1.422373 0.235673 1.237955"/><geometry><sphere radius="0.006056"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="1.422373 0.235673 1.237955"/><geometry><sphere radius="0.006056"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.3354e-08" ixy="0" ixz="0" iyy="7.3354e-08" iyz="0" izz="7.3354e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.046585" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012112 0.012112 0.093170"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.046585" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012112 0.012112 0.093170"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.046585"/><mass value="0.01000"/><inertia ixx="8.6806e-06" ixy="0" ixz="0" iyy="8.6806e-06" iyz="0" izz="8.6806e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.006038 -0.023495 0.013936" rpy="2.991277 0.498989 0.300414"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.023894 -0.021294 -0.042825" rpy="2.231190 -0.762630 -1.548287"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.26110" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10677" upper="0.99134" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.037447" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.15127" upper="1.46547" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.10571" offset="0.31933"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.023195" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11962" upper="0.85852" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.79968" offset="0.01576"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.027450 -0.061427 -0.048268" rpy="2.197641 -0.195356 0.700564"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.28671" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02050" upper="1.60029" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.052731" rpy="-1.168664 -0.795344 1.983564"/>
    <axis xyz="0.280818 0.622120 0.730827"/>
    <limit lower="-1.59340" upper="0.09007" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.029683 -0.026777 0.011389" rpy="-3.042465 0.183465 2.056776"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.047050 -0.038243 -0.048381" rpy="2.180187 -0.250136 0.779502"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.44161" upper="0.44161" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.056155" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.006195" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.069659 -0.021470 -0.039228" rpy="0.720882 0.561981 -0.334815"/>
    <axis xyz="-0.064311 0.266573 0.961667"/>
    <limit lower="-0.31176" upper="0.31176" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.422373 0.235673 1.237955"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.38996" upper="0.10005" effort="2" velocity="4"/>
  </joint>
</robot>
