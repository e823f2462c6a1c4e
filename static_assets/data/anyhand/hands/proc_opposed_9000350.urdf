<?xml version="1.0"?>
<robot name="proc_opposed_9000350">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.117447" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015268" length="0.234895"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.117447" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015268" length="0.234895"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.117447"/><mass value="0.50000"/><inertia ixx="1.1035e-02" ixy="0" ixz="0" iyy="1.1035e-02" iyz="0" izz="1.1035e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.006508 -0.005375 0.010423" rpy="-0.109525 0.673226 -2.625853"/><geometry><box size="0.051928 0.100706 0.026824"/></geometry></visual>
    <collision><origin xyz="-0.006508 -0.005375 0.010423" rpy="-0.109525 0.673226 -2.625853"/><geometry><box size="0.051928 0.100706 0.026824"/></geometry></collision>
    <inertial><origin xyz="-0.006508 -0.005375 0.010423"/><mass value="0.30000"/><inertia ixx="3.0425e-04" ixy="0" ixz="0" iyy="3.0425e-04" iyz="0" izz="3.0425e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.035506" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009729" length="0.071013"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035506" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009729" length="0.071013"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035506"/><mass value="0.01000"/><inertia ixx="2.0171e-05" ixy="0" ixz="0" iyy="2.0171e-05" iyz="0" izz="2.0171e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.016782" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008951" length="0.033563"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016782" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008951" length="0.033563"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016782"/><mass value="0.01000"/><inertia ixx="4.5059e-06" ixy="0" ixz="0" iyy="4.5059e-06" iyz="0" izz="4.5059e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.003343 -0.000125 0.002430" rpy="-0.926561 -0.208326 -1.762344"/><geometry><sphere radius="0.008270"/></geometry></visual>
    <collision><origin xyz="0.003343 -0.000125 0.002430" rpy="-0.926561 -0.208326 -1.762344"/><geometry><sphere radius="0.008270"/></geometry></collision>
    <inertial><origin xyz="0.003343 -0.000125 0.002430"/><mass value="0.00400"/><inertia ixx="1.0942e-07" ixy="0" ixz="0" iyy="1.0942e-07" iyz="0" izz="1.0942e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.010448 -0.026692 0.010765" rpy="-1.159717 -0.495234 -2.972775"/><geometry><cylinder radius="0.009729" length="0.061237"/></geometry></visual>
    <collision><origin xyz="0.010448 -0.026692 0.010765" rpy="-1.159717 -0.495234 -2.972775"/><geometry><cylinder radius="0.009729" length="0.061237"/></geometry></collision>
    <inertial><origin xyz="0.010448 -0.026692 0.010765"/><mass value="0.01000"/><inertia ixx="1.5000e-05" ixy="0" ixz="0" iyy="1.5000e-05" iyz="0" izz="1.5000e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.008960 0.006662 -0.011024" rpy="2.618243 -0.624626 -3.002236"/><geometry><cylinder radius="0.008951" length="0.031381"/></geometry></visual>
    <collision><origin xyz="-0.008960 0.006662 -0.011024" rpy="2.618243 -0.624626 -3.002236"/><geometry><cylinder radius="0.008951" length="0.031381"/></geometry></collision>
    <inertial><origin xyz="-0.008960 0.006662 -0.011024"/><mass value="0.01000"/><inertia ixx="3.9392e-06" ixy="0" ixz="0" iyy="3.9392e-06" iyz="0" izz="3.9392e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.004135" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008270"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004135" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008270"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004135"/><mass value="0.00400"/><inertia ixx="1.0942e-07" ixy="0" ixz="0" iyy="1.0942e-07" iyz="0" izz="1.0942e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.002966 0.016642 0.003434" rpy="-1.216424 0.959770 0.470628"/><geometry><box size="0.019458 0.019458 0.034498"/></geometry></visual>
    <collision><origin xyz="-0.002966 0.016642 0.003434" rpy="-1.216424 0.959770 0.470628"/><geometry><box size="0.019458 0.019458 0.034498"/></geometry></collision>
    <inertial><origin xyz="-0.002966 0.016642 0.003434"/><mass value="0.01000"/><inertia ixx="1.1901e-06" ixy="0" ixz="0" iyy="1.1901e-06" iyz="0" izz="1.1901e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.011149 -0.010799 -0.001360" rpy="1.950831 -1.333219 0.431021"/><geometry><cylinder radius="0.008951" length="0.031163"/></geometry></visual>
    <collision><origin xyz="0.011149 -0.010799 -0.001360" rpy="1.950831 -1.333219 0.431021"/><geometry><cylinder radius="0.008951" length="0.031163"/></geometry></collision>
    <inertial><origin xyz="0.011149 -0.010799 -0.001360"/><mass value="0.01000"/><inertia ixx="3.8845e-06" ixy="0" ixz="0" iyy="3.8845e-06" iyz="0" izz="3.8845e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.045124" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009729" length="0.090248"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.045124" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009729" length="0.090248"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.045124"/><mass value="0.01000"/><inertia ixx="3.2579e-05" ixy="0" ixz="0" iyy="3.2579e-05" iyz="0" izz="3.2579e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.005430 0.004603 -0.000142" rpy="-1.632642 -1.242634 0.926212"/><geometry><cylinder radius="0.008951" length="0.014239"/></geometry></visual>
    <collision><origin xyz="-0.005430 0.004603 -0.000142" rpy="-1.632642 -1.242634 0.926212"/><geometry><cylinder radius="0.008951" length="0.014239"/></geometry></collision>
    <inertial><origin xyz="-0.005430 0.004603 -0.000142"/><mass value="0.01000"/><inertia ixx="8.1105e-07" ixy="0" ixz="0" iyy="8.1105e-07" iyz="0" izz="8.1105e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.004135" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008270"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004135" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008270"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004135"/><mass value="0.00400"/><inertia ixx="1.0942e-07" ixy="0" ixz="0" iyy="1.0942e-07" iyz="0" izz="1.0942e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.576815 -0.855616 0.821215"/>
    <axis xyz="0.479995 -0.556713 -0.677994"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.001510 -0.001311 0.000008" rpy="2.368885 1.049063 0.456752"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.465435 -0.085561 2.154993"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.009739 -0.041171 0.034460" rpy="-0.243932 0.673226 -2.625853"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.39769" upper="0.42510" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.071013" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.23251" upper="1.84562" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.08522" offset="0.27881"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.033563" rpy="-0.051480 -0.941741 1.892905"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.006904 -0.050606 0.019202" rpy="-1.382948 -1.030603 1.112373"/>
    <axis xyz="0.867349 0.147831 -0.475238"/>
    <limit lower="-1.39769" upper="0.42510" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.020895 -0.053383 0.021530" rpy="-2.010871 0.802282 0.884158"/>
    <axis xyz="-0.803318 -0.112678 0.584794"/>
    <limit lower="0.03331" upper="1.15383" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="-0.017920 0.013324 -0.022049" rpy="2.618243 -0.624626 -3.002236"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.030512 0.019706 0.040719" rpy="1.960921 -0.152859 -0.485940"/>
    <axis xyz="-0.511337 -0.260146 0.819060"/>
    <limit lower="-1.39769" upper="0.42510" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.005932 0.033283 0.006868" rpy="2.965438 -0.331164 0.954961"/>
    <axis xyz="-0.213824 -0.098329 -0.971911"/>
    <limit lower="-1.35940" upper="-0.07886" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.022298 -0.021598 -0.002721" rpy="1.950831 -1.333219 0.431021"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.047155 0.010271 0.025462" rpy="-0.085641 -0.673226 0.515740"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.24895" upper="0.39588" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.090248" rpy="1.601600 0.867425 1.266714"/>
    <axis xyz="-0.193661 -0.257633 -0.946636"/>
    <limit lower="-1.68144" upper="0.16414" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.06125" offset="-0.30598"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="-0.010860 0.009206 -0.000284" rpy="-1.632642 -1.242634 0.926212"/>
  </joint>
</robot>
