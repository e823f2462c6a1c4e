<?xml version="1.0"?>
<robot name="proc_opposed_9000454">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.003536 -0.004353 -0.023357" rpy="-2.941539 -0.125343 3.011895"/><geometry><box size="0.041683 0.080255 0.048042"/></geometry></visual>
    <collision><origin xyz="-0.003536 -0.004353 -0.023357" rpy="-2.941539 -0.125343 3.011895"/><geometry><box size="0.041683 0.080255 0.048042"/></geometry></collision>
    <inertial><origin xyz="-0.003536 -0.004353 -0.023357"/><mass value="0.30000"/><inertia ixx="1.9323e-04" ixy="0" ixz="0" iyy="1.9323e-04" iyz="0" izz="1.9323e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.005694 0.027880 0.010598" rpy="-0.922037 -0.954972 -0.352778"/><geometry><cylinder radius="0.007821" length="0.060730"/></geometry></visual>
    <collision><origin xyz="-0.005694 0.027880 0.010598" rpy="-0.922037 -0.954972 -0.352778"/><geometry><cylinder radius="0.007821" length="0.060730"/></geometry></collision>
    <inertial><origin xyz="-0.005694 0.027880 0.010598"/><mass value="0.01000"/><inertia ixx="1.4753e-05" ixy="0" ixz="0" iyy="1.4753e-05" iyz="0" izz="1.4753e-05"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016179" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015642 0.015642 0.032359"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016179" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015642 0.015642 0.032359"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016179"/><mass value="0.01000"/><inertia ixx="1.0471e-06" ixy="0" ixz="0" iyy="1.0471e-06" iyz="0" izz="1.0471e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.010320 0.006345 -0.006256" rpy="2.980967 1.087337 -0.732244"/><geometry><box size="0.014391 0.014391 0.027269"/></geometry></visual>
    <collision><origin xyz="-0.010320 0.006345 -0.006256" rpy="2.980967 1.087337 -0.732244"/><geometry><box size="0.014391 0.014391 0.027269"/></geometry></collision>
    <inertial><origin xyz="-0.010320 0.006345 -0.006256"/><mass value="0.01000"/><inertia ixx="7.4362e-07" ixy="0" ixz="0" iyy="7.4362e-07" iyz="0" izz="7.4362e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.003574 0.010145 -0.005359" rpy="-2.041196 -0.179811 -0.248043"/><geometry><box size="0.013139 0.013139 0.024035"/></geometry></visual>
    <collision><origin xyz="0.003574 0.010145 -0.005359" rpy="-2.041196 -0.179811 -0.248043"/><geometry><box size="0.013139 0.013139 0.024035"/></geometry></collision>
    <inertial><origin xyz="0.003574 0.010145 -0.005359"/><mass value="0.01000"/><inertia ixx="5.7768e-07" ixy="0" ixz="0" iyy="5.7768e-07" iyz="0" izz="5.7768e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.009231" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005944" length="0.018462"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009231" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005944" length="0.018462"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009231"/><mass value="0.01000"/><inertia ixx="1.3635e-06" ixy="0" ixz="0" iyy="1.3635e-06" iyz="0" izz="1.3635e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.004893 -0.009164 -0.023505" rpy="2.781424 -0.213147 -0.021360"/><geometry><cylinder radius="0.007821" length="0.051397"/></geometry></visual>
    <collision><origin xyz="0.004893 -0.009164 -0.023505" rpy="2.781424 -0.213147 -0.021360"/><geometry><cylinder radius="0.007821" length="0.051397"/></geometry></collision>
    <inertial><origin xyz="0.004893 -0.009164 -0.023505"/><mass value="0.01000"/><inertia ixx="1.0567e-05" ixy="0" ixz="0" iyy="1.0567e-05" iyz="0" izz="1.0567e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.005294 -0.003929 -0.015678" rpy="3.035701 -0.384425 -0.362336"/><geometry><box size="0.014391 0.014391 0.034016"/></geometry></visual>
    <collision><origin xyz="0.005294 -0.003929 -0.015678" rpy="3.035701 -0.384425 -0.362336"/><geometry><box size="0.014391 0.014391 0.034016"/></geometry></collision>
    <inertial><origin xyz="0.005294 -0.003929 -0.015678"/><mass value="0.01000"/><inertia ixx="1.1571e-06" ixy="0" ixz="0" iyy="1.1571e-06" iyz="0" izz="1.1571e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000219 0.047918 0.025180" rpy="0.993489 0.550408 2.817823"/><geometry><cylinder radius="0.007821" length="0.108263"/></geometry></visual>
    <collision><origin xyz="-0.000219 0.047918 0.025180" rpy="0.993489 0.550408 2.817823"/><geometry><cylinder radius="0.007821" length="0.108263"/></geometry></collision>
    <inertial><origin xyz="-0.000219 0.047918 0.025180"/><mass value="0.01000"/><inertia ixx="4.6884e-05" ixy="0" ixz="0" iyy="4.6884e-05" iyz="0" izz="4.6884e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.018595 -0.027186 -0.026105" rpy="-2.881876 0.946776 0.524545"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.127866 -0.198464 -1.675151"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.003248 0.015957 -0.062973" rpy="-1.773651 -0.175161 2.002692"/>
    <axis xyz="0.542059 -0.199575 0.816298"/>
    <limit lower="-0.27351" upper="1.49419" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.014501 0.018272 -0.060717" rpy="-3.028807 -0.125343 3.011895"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81519" upper="0.41958" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.032359" rpy="2.349163 0.858546 -1.013425"/>
    <axis xyz="0.345694 -0.310767 -0.885392"/>
    <limit lower="-0.19905" upper="1.36240" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.18358" offset="0.34755"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.020640 0.012690 -0.012513" rpy="-1.661073 1.359286 -1.176757"/>
    <axis xyz="0.953766 -0.241549 0.178844"/>
    <limit lower="-0.23771" upper="0.87396" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.81932" offset="0.15605"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.007148 0.020290 -0.010718" rpy="-2.041196 -0.179811 -0.248043"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99622" upper="0.55631" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.17636" offset="0.01274"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.002533 -0.039243 -0.051811" rpy="0.057779 0.337082 -0.096375"/>
    <axis xyz="-0.977147 0.020875 -0.211537"/>
    <limit lower="-1.53557" upper="0.25138" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.009786 -0.018327 -0.047011" rpy="-0.179644 0.237733 0.243969"/>
    <axis xyz="-0.866824 0.328589 -0.375026"/>
    <limit lower="-1.04728" upper="0.28513" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.68967" offset="0.06176"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.010587 -0.007858 -0.031357" rpy="3.035701 -0.384425 -0.362336"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.020282 -0.036927 -0.049555" rpy="-1.723149 0.078106 2.414438"/>
    <axis xyz="0.808028 -0.271156 0.523035"/>
    <limit lower="-1.00601" upper="0.21322" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="-0.000438 0.095836 0.050360" rpy="2.660190 -0.739459 -1.590891"/>
  </joint>
</robot>
