<?xml version="1.0"?>
<robot name="proc_opposed_9000197">
  <link name="palm">
    <visual><origin xyz="0.001903 -0.007572 0.011933" rpy="0.487570 0.326539 -0.297805"/><geometry><box size="0.052267 0.071729 0.028520"/></geometry></visual>
    <collision><origin xyz="0.001903 -0.007572 0.011933" rpy="0.487570 0.326539 -0.297805"/><geometry><box size="0.052267 0.071729 0.028520"/></geometry></collision>
    <inertial><origin xyz="0.001903 -0.007572 0.011933"/><mass value="0.30000"/><inertia ixx="1.5435e-04" ixy="0" ixz="0" iyy="1.5435e-04" iyz="0" izz="1.5435e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009265"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009265"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7169e-07" ixy="0" ixz="0" iyy="1.7169e-07" iyz="0" izz="1.7169e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.026394" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009265" length="0.052788"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026394" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009265" length="0.052788"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026394"/><mass value="0.01000"/><inertia ixx="1.1146e-05" ixy="0" ixz="0" iyy="1.1146e-05" iyz="0" izz="1.1146e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.007902 0.013128 0.015501" rpy="0.156629 -0.767003 -2.336356"/><geometry><box size="0.017048 0.017048 0.043593"/></geometry></visual>
    <collision><origin xyz="0.007902 0.013128 0.015501" rpy="0.156629 -0.767003 -2.336356"/><geometry><box size="0.017048 0.017048 0.043593"/></geometry></collision>
    <inertial><origin xyz="0.007902 0.013128 0.015501"/><mass value="0.01000"/><inertia ixx="1.9003e-06" ixy="0" ixz="0" iyy="1.9003e-06" iyz="0" izz="1.9003e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="3.008693 0.188193 -1.976367"/><geometry><sphere radius="0.009265"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="3.008693 0.188193 -1.976367"/><geometry><sphere radius="0.009265"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7169e-07" ixy="0" ixz="0" iyy="1.7169e-07" iyz="0" izz="1.7169e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.024416" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018530 0.018530 0.048832"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024416" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018530 0.018530 0.048832"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024416"/><mass value="0.01000"/><inertia ixx="2.3846e-06" ixy="0" ixz="0" iyy="2.3846e-06" iyz="0" izz="2.3846e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.007466 -0.005296 -0.003484" rpy="-1.942331 0.201800 -2.265736"/><geometry><box size="0.017048 0.017048 0.019589"/></geometry></visual>
    <collision><origin xyz="0.007466 -0.005296 -0.003484" rpy="-1.942331 0.201800 -2.265736"/><geometry><box size="0.017048 0.017048 0.019589"/></geometry></collision>
    <inertial><origin xyz="0.007466 -0.005296 -0.003484"/><mass value="0.01000"/><inertia ixx="3.8373e-07" ixy="0" ixz="0" iyy="3.8373e-07" iyz="0" izz="3.8373e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.312644 0.907490 0.819530"/><geometry><sphere radius="0.009265"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.312644 0.907490 0.819530"/><geometry><sphere radius="0.009265"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7169e-07" ixy="0" ixz="0" iyy="1.7169e-07" iyz="0" izz="1.7169e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.046345 -0.026874 0.003218" rpy="1.373395 -1.260065 -0.857136"/><geometry><cylinder radius="0.009265" length="0.107340"/></geometry></visual>
    <collision><origin xyz="-0.046345 -0.026874 0.003218" rpy="1.373395 -1.260065 -0.857136"/><geometry><cylinder radius="0.009265" length="0.107340"/></geometry></collision>
    <inertial><origin xyz="-0.046345 -0.026874 0.003218"/><mass value="0.01000"/><inertia ixx="4.6087e-05" ixy="0" ixz="0" iyy="4.6087e-05" iyz="0" izz="4.6087e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.002763 0.000540 0.047448" rpy="0.483433 0.326539 -0.297805"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.27621" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.95034" upper="0.22021" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.052788" rpy="0.702711 -0.370985 2.135696"/>
    <axis xyz="0.498913 0.519112 -0.693980"/>
    <limit lower="-1.31868" upper="0.12120" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.015804 0.026257 0.031002" rpy="3.072385 -1.142902 0.042258"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.026066 -0.006613 0.039192" rpy="2.428170 0.287810 -2.423676"/>
    <axis xyz="0.048598 -0.222672 0.973681"/>
    <limit lower="-0.36859" upper="0.36859" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.008693 0.188193 -1.976367"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.048832" rpy="-2.152594 -0.866831 -2.892974"/>
    <axis xyz="-0.627345 -0.752506 -0.200433"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.003795 -0.039217 0.023264" rpy="1.350962 -0.133175 1.687034"/>
    <axis xyz="0.569302 -0.806961 -0.157192"/>
    <limit lower="-0.36056" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.737435 0.017880 -0.444236"/>
    <axis xyz="-0.200149 0.231142 -0.952110"/>
    <limit lower="-1.48879" upper="0.45067" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.092690 -0.053748 0.006437" rpy="1.373395 -1.260065 -0.857136"/>
  </joint>
</robot>
