<?xml version="1.0"?>
<robot name="proc_row_9000529">
  <link name="palm">
    <visual><origin xyz="0.007337 -0.010638 0.035096" rpy="0.052691 0.349017 -0.814033"/><geometry><box size="0.093186 0.015625 0.074799"/></geometry></visual>
    <collision><origin xyz="0.007337 -0.010638 0.035096" rpy="0.052691 0.349017 -0.814033"/><geometry><box size="0.093186 0.015625 0.074799"/></geometry></collision>
    <inertial><origin xyz="0.007337 -0.010638 0.035096"/><mass value="0.30000"/><inertia ixx="2.6051e-04" ixy="0" ixz="0" iyy="2.6051e-04" iyz="0" izz="2.6051e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.219364 -0.469051 2.869258"/><geometry><sphere radius="0.010902"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.219364 -0.469051 2.869258"/><geometry><sphere radius="0.010902"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3769e-07" ixy="0" ixz="0" iyy="2.3769e-07" iyz="0" izz="2.3769e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.014692" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010902" length="0.029383"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014692" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010902" length="0.029383"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014692"/><mass value="0.01000"/><inertia ixx="3.4535e-06" ixy="0" ixz="0" iyy="3.4535e-06" iyz="0" izz="3.4535e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.005507 0.005044 0.008402" rpy="0.723759 0.071044 -2.392436"/><geometry><box size="0.020059 0.020059 0.022483"/></geometry></visual>
    <collision><origin xyz="-0.005507 0.005044 0.008402" rpy="0.723759 0.071044 -2.392436"/><geometry><box size="0.020059 0.020059 0.022483"/></geometry></collision>
    <inertial><origin xyz="-0.005507 0.005044 0.008402"/><mass value="0.01000"/><inertia ixx="5.0548e-07" ixy="0" ixz="0" iyy="5.0548e-07" iyz="0" izz="5.0548e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.007133" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009157"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007133" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009157"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007133"/><mass value="0.01000"/><inertia ixx="3.3543e-07" ixy="0" ixz="0" iyy="3.3543e-07" iyz="0" izz="3.3543e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.035013" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009911" length="0.070026"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.035013" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009911" length="0.070026"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.035013"/><mass value="0.01000"/><inertia ixx="1.9615e-05" ixy="0" ixz="0" iyy="1.9615e-05" iyz="0" izz="1.9615e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.006322 -0.016277 -0.008672" rpy="2.080939 0.425264 -0.143620"/><geometry><cylinder radius="0.009118" length="0.038993"/></geometry></visual>
    <collision><origin xyz="-0.006322 -0.016277 -0.008672" rpy="2.080939 0.425264 -0.143620"/><geometry><cylinder radius="0.009118" length="0.038993"/></geometry></collision>
    <inertial><origin xyz="-0.006322 -0.016277 -0.008672"/><mass value="0.01000"/><inertia ixx="6.0817e-06" ixy="0" ixz="0" iyy="6.0817e-06" iyz="0" izz="6.0817e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.015704" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019821 0.019821 0.031408"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015704" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019821 0.019821 0.031408"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015704"/><mass value="0.01000"/><inertia ixx="9.8649e-07" ixy="0" ixz="0" iyy="9.8649e-07" iyz="0" izz="9.8649e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.009425 0.006672 0.003386" rpy="1.264453 0.368158 -2.300138"/><geometry><cylinder radius="0.009118" length="0.024067"/></geometry></visual>
    <collision><origin xyz="-0.009425 0.006672 0.003386" rpy="1.264453 0.368158 -2.300138"/><geometry><cylinder radius="0.009118" length="0.024067"/></geometry></collision>
    <inertial><origin xyz="-0.009425 0.006672 0.003386"/><mass value="0.01000"/><inertia ixx="2.3169e-06" ixy="0" ixz="0" iyy="2.3169e-06" iyz="0" izz="2.3169e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007022" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008325" length="0.014044"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007022" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008325" length="0.014044"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007022"/><mass value="0.01000"/><inertia ixx="7.8888e-07" ixy="0" ixz="0" iyy="7.8888e-07" iyz="0" izz="7.8888e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.014288 -0.016159 0.008603" rpy="1.170962 -0.312160 -0.594966"/><geometry><cylinder radius="0.009911" length="0.046445"/></geometry></visual>
    <collision><origin xyz="-0.014288 -0.016159 0.008603" rpy="1.170962 -0.312160 -0.594966"/><geometry><cylinder radius="0.009911" length="0.046445"/></geometry></collision>
    <inertial><origin xyz="-0.014288 -0.016159 0.008603"/><mass value="0.01000"/><inertia ixx="8.6287e-06" ixy="0" ixz="0" iyy="8.6287e-06" iyz="0" izz="8.6287e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005710 -0.017860 -0.001190" rpy="1.637688 0.324443 -0.288080"/><geometry><box size="0.018235 0.018235 0.037576"/></geometry></visual>
    <collision><origin xyz="-0.005710 -0.017860 -0.001190" rpy="1.637688 0.324443 -0.288080"/><geometry><box size="0.018235 0.018235 0.037576"/></geometry></collision>
    <inertial><origin xyz="-0.005710 -0.017860 -0.001190"/><mass value="0.01000"/><inertia ixx="1.4119e-06" ixy="0" ixz="0" iyy="1.4119e-06" iyz="0" izz="1.4119e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000778 0.003851 0.001518" rpy="-1.176833 -0.351715 -0.341597"/><geometry><sphere radius="0.008424"/></geometry></visual>
    <collision><origin xyz="0.000778 0.003851 0.001518" rpy="-1.176833 -0.351715 -0.341597"/><geometry><sphere radius="0.008424"/></geometry></collision>
    <inertial><origin xyz="0.000778 0.003851 0.001518"/><mass value="0.00400"/><inertia ixx="1.1354e-07" ixy="0" ixz="0" iyy="1.1354e-07" iyz="0" izz="1.1354e-07"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.043319 0.007134 0.030562" rpy="1.418262 -0.106589 -2.338736"/>
    <axis xyz="0.167792 0.966524 -0.194107"/>
    <limit lower="-0.63976" upper="0.63976" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.219364 -0.469051 2.869258"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08990" upper="0.79725" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.029383" rpy="0.540642 0.512005 2.564147"/>
    <axis xyz="0.730416 0.679304 0.070985"/>
    <limit lower="-0.71629" upper="-0.01318" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.011015 0.010088 0.016804" rpy="0.723759 0.071044 -2.392436"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05679" upper="0.75073" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.004410 -0.006793 0.091264" rpy="0.053564 0.391339 -0.811619"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13537" upper="1.08923" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.070026" rpy="-2.060336 0.330254 0.307629"/>
    <axis xyz="-0.901551 0.130378 0.412562"/>
    <limit lower="-1.14418" upper="0.00277" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.012645 -0.032553 -0.017344" rpy="2.080939 0.425264 -0.143620"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.016102 -0.025492 0.081308" rpy="0.052417 0.334367 -0.814851"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10539" upper="0.69692" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.031408" rpy="1.101175 0.899837 -3.135474"/>
    <axis xyz="0.621726 0.695651 0.359897"/>
    <limit lower="-0.86089" upper="0.17412" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.018850 0.013343 0.006772" rpy="1.264453 0.368158 -2.300138"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13474" upper="0.80614" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.036017 -0.044735 0.071312" rpy="-1.006481 0.948830 -0.790609"/>
    <axis xyz="-0.788144 0.533394 -0.307115"/>
    <limit lower="-1.37508" upper="0.17741" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.028577 -0.032319 0.017206" rpy="-0.678292 -0.430360 -0.149908"/>
    <axis xyz="-0.908770 0.269289 0.318781"/>
    <limit lower="-1.60810" upper="-0.08973" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="-0.011420 -0.035719 -0.002381" rpy="2.852215 -0.111622 -0.504035"/>
  </joint>
</robot>
