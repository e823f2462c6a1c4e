<?xml version="1.0"?>
<robot name="proc_row_9000370">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.101681" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020266" length="0.203361"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.101681" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020266" length="0.203361"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.101681"/><mass value="0.50000"/><inertia ixx="8.2712e-03" ixy="0" ixz="0" iyy="8.2712e-03" iyz="0" izz="8.2712e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000898 0.018754 -0.050087" rpy="2.783315 -0.016444 3.049878"/><geometry><box size="0.082596 0.030459 0.106981"/></geometry></visual>
    <collision><origin xyz="0.000898 0.018754 -0.050087" rpy="2.783315 -0.016444 3.049878"/><geometry><box size="0.082596 0.030459 0.106981"/></geometry></collision>
    <inertial><origin xyz="0.000898 0.018754 -0.050087"/><mass value="0.30000"/><inertia ixx="3.4335e-04" ixy="0" ixz="0" iyy="3.4335e-04" iyz="0" izz="3.4335e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.016103 -0.003240 -0.000383" rpy="-1.602798 0.755977 -1.791292"/><geometry><box size="0.019740 0.019740 0.032861"/></geometry></visual>
    <collision><origin xyz="0.016103 -0.003240 -0.000383" rpy="-1.602798 0.755977 -1.791292"/><geometry><box size="0.019740 0.019740 0.032861"/></geometry></collision>
    <inertial><origin xyz="0.016103 -0.003240 -0.000383"/><mass value="0.01000"/><inertia ixx="1.0798e-06" ixy="0" ixz="0" iyy="1.0798e-06" iyz="0" izz="1.0798e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.010569" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009081" length="0.021137"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010569" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009081" length="0.021137"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010569"/><mass value="0.01000"/><inertia ixx="1.7871e-06" ixy="0" ixz="0" iyy="1.7871e-06" iyz="0" izz="1.7871e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.006466" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008291" length="0.012932"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006466" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008291" length="0.012932"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006466"/><mass value="0.01000"/><inertia ixx="6.6896e-07" ixy="0" ixz="0" iyy="6.6896e-07" iyz="0" izz="6.6896e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.035377" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008973" length="0.070754"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035377" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008973" length="0.070754"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035377"/><mass value="0.01000"/><inertia ixx="2.0024e-05" ixy="0" ixz="0" iyy="2.0024e-05" iyz="0" izz="2.0024e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005673 0.000509 -0.010061" rpy="-2.674291 0.225375 -1.898163"/><geometry><box size="0.016510 0.016510 0.023122"/></geometry></visual>
    <collision><origin xyz="0.005673 0.000509 -0.010061" rpy="-2.674291 0.225375 -1.898163"/><geometry><box size="0.016510 0.016510 0.023122"/></geometry></collision>
    <inertial><origin xyz="0.005673 0.000509 -0.010061"/><mass value="0.01000"/><inertia ixx="5.3463e-07" ixy="0" ixz="0" iyy="5.3463e-07" iyz="0" izz="5.3463e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.013046" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008973" length="0.026091"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013046" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008973" length="0.026091"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013046"/><mass value="0.01000"/><inertia ixx="2.7230e-06" ixy="0" ixz="0" iyy="2.7230e-06" iyz="0" izz="2.7230e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012942" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016510 0.016510 0.025883"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012942" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016510 0.016510 0.025883"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012942"/><mass value="0.01000"/><inertia ixx="6.6994e-07" ixy="0" ixz="0" iyy="6.6994e-07" iyz="0" izz="6.6994e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.010961" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007537" length="0.021922"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010961" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007537" length="0.021922"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010961"/><mass value="0.01000"/><inertia ixx="1.9223e-06" ixy="0" ixz="0" iyy="1.9223e-06" iyz="0" izz="1.9223e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.008140" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013639 0.013639 0.016280"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008140" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013639 0.013639 0.016280"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008140"/><mass value="0.01000"/><inertia ixx="2.6505e-07" ixy="0" ixz="0" iyy="2.6505e-07" iyz="0" izz="2.6505e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.015985" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017946 0.017946 0.031969"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015985" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017946 0.017946 0.031969"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015985"/><mass value="0.01000"/><inertia ixx="1.0220e-06" ixy="0" ixz="0" iyy="1.0220e-06" iyz="0" izz="1.0220e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012863" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016510 0.016510 0.025727"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012863" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016510 0.016510 0.025727"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012863"/><mass value="0.01000"/><inertia ixx="6.6187e-07" ixy="0" ixz="0" iyy="6.6187e-07" iyz="0" izz="6.6187e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.010455 0.001766 0.006188" rpy="1.017218 -0.288450 1.912176"/><geometry><sphere radius="0.012276"/></geometry></visual>
    <collision><origin xyz="0.010455 0.001766 0.006188" rpy="1.017218 -0.288450 1.912176"/><geometry><sphere radius="0.012276"/></geometry></collision>
    <inertial><origin xyz="0.010455 0.001766 0.006188"/><mass value="0.01000"/><inertia ixx="6.0285e-07" ixy="0" ixz="0" iyy="6.0285e-07" iyz="0" izz="6.0285e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.034585" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017946 0.017946 0.069170"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034585" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017946 0.017946 0.069170"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034585"/><mass value="0.01000"/><inertia ixx="4.7845e-06" ixy="0" ixz="0" iyy="4.7845e-06" iyz="0" izz="4.7845e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.018206" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016510 0.016510 0.036412"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018206" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016510 0.016510 0.036412"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018206"/><mass value="0.01000"/><inertia ixx="1.3258e-06" ixy="0" ixz="0" iyy="1.3258e-06" iyz="0" izz="1.3258e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.032094 -0.017229" rpy="1.210991 -0.091641 -3.124740"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.036169 -0.025649 -0.027343" rpy="2.702561 0.062420 -0.578003"/>
    <axis xyz="-0.159137 -0.709986 -0.686000"/>
    <limit lower="-0.19064" upper="1.00966" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.032206 -0.006480 -0.000765" rpy="-1.602798 0.755977 -1.791292"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.22632" upper="0.15751" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.06959" offset="-0.09640"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.021137" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19541" upper="0.89384" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.82417" offset="0.01171"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.012932" rpy="2.489342 0.054936 -0.439109"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.027594 0.041385 -0.109979" rpy="2.780602 -0.121099 3.089297"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18084" upper="1.11238" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.070754" rpy="3.090998 -0.512902 -1.938747"/>
    <axis xyz="-0.313419 -0.922946 -0.223472"/>
    <limit lower="0.07380" upper="1.01821" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.011346 0.001019 -0.020121" rpy="-2.674291 0.225375 -1.898163"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.010322 0.039373 -0.111041" rpy="2.783011 0.043502 3.027423"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79608" upper="-0.00372" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.026091" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04379" upper="0.66009" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.025883" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82098" upper="-0.09988" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.021922" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79955" upper="-0.09739" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.016280" rpy="-2.851634 -0.473173 -2.581481"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.006545 0.041486 -0.110552" rpy="2.782534 -0.066566 3.068682"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19457" upper="0.68756" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.031969" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03689" upper="1.04854" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.025727" rpy="0.278040 -1.019087 -2.229817"/>
    <axis xyz="0.320956 -0.903364 -0.284467"/>
    <limit lower="-0.73209" upper="0.13705" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.020910 0.003532 0.012375" rpy="1.017218 -0.288450 1.912176"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.023234 0.045402 -0.109385" rpy="2.783339 -0.011763 3.048125"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05766" upper="1.10047" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.069170" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.26667" upper="0.12050" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.036412" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
