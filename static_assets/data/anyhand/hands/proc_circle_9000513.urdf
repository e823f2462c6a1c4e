<?xml version="1.0"?>
<robot name="proc_circle_9000513">
  <link name="palm">
    <visual><origin xyz="-0.020658 0.000737 -0.008842" rpy="2.568614 1.083752 -0.666289"/><geometry><box size="0.127524 0.127524 0.044965"/></geometry></visual>
    <collision><origin xyz="-0.020658 0.000737 -0.008842" rpy="2.568614 1.083752 -0.666289"/><geometry><box size="0.127524 0.127524 0.044965"/></geometry></collision>
    <inertial><origin xyz="-0.020658 0.000737 -0.008842"/><mass value="0.30000"/><inertia ixx="4.8787e-04" ixy="0" ixz="0" iyy="4.8787e-04" iyz="0" izz="4.8787e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000542 -0.003678 -0.001477" rpy="-1.953558 -0.151779 -2.934468"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000542 -0.003678 -0.001477" rpy="-1.953558 -0.151779 -2.934468"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000542 -0.003678 -0.001477"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008886"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008886"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5791e-07" ixy="0" ixz="0" iyy="1.5791e-07" iyz="0" izz="1.5791e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.041571" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008886" length="0.083142"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041571" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008886" length="0.083142"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041571"/><mass value="0.01000"/><inertia ixx="2.7651e-05" ixy="0" ixz="0" iyy="2.7651e-05" iyz="0" izz="2.7651e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008886"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008886"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5791e-07" ixy="0" ixz="0" iyy="1.5791e-07" iyz="0" izz="1.5791e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.003398 0.009095 -0.004995" rpy="2.084907 -0.375452 -2.988283"/><geometry><box size="0.017771 0.017771 0.021837"/></geometry></visual>
    <collision><origin xyz="-0.003398 0.009095 -0.004995" rpy="2.084907 -0.375452 -2.988283"/><geometry><box size="0.017771 0.017771 0.021837"/></geometry></collision>
    <inertial><origin xyz="-0.003398 0.009095 -0.004995"/><mass value="0.01000"/><inertia ixx="4.7684e-07" ixy="0" ixz="0" iyy="4.7684e-07" iyz="0" izz="4.7684e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.007935" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.016350 0.016350 0.015871"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007935" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.016350 0.016350 0.015871"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007935"/><mass value="0.01000"/><inertia ixx="2.6731e-07" ixy="0" ixz="0" iyy="2.6731e-07" iyz="0" izz="2.6731e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.006850" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007464" length="0.013701"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006850" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007464" length="0.013701"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006850"/><mass value="0.01000"/><inertia ixx="7.5085e-07" ixy="0" ixz="0" iyy="7.5085e-07" iyz="0" izz="7.5085e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.006340" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.013506 0.013506 0.012680"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006340" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.013506 0.013506 0.012680"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006340"/><mass value="0.01000"/><inertia ixx="1.8242e-07" ixy="0" ixz="0" iyy="1.8242e-07" iyz="0" izz="1.8242e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.028250 0.832252 -1.356198"/><geometry><sphere radius="0.008886"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.028250 0.832252 -1.356198"/><geometry><sphere radius="0.008886"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.5791e-07" ixy="0" ixz="0" iyy="1.5791e-07" iyz="0" izz="1.5791e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.021291 0.019324 0.012077" rpy="0.801057 0.980688 -2.985735"/><geometry><cylinder radius="0.008886" length="0.062373"/></geometry></visual>
    <collision><origin xyz="-0.021291 0.019324 0.012077" rpy="0.801057 0.980688 -2.985735"/><geometry><cylinder radius="0.008886" length="0.062373"/></geometry></collision>
    <inertial><origin xyz="-0.021291 0.019324 0.012077"/><mass value="0.01000"/><inertia ixx="1.5561e-05" ixy="0" ixz="0" iyy="1.5561e-05" iyz="0" izz="1.5561e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017060" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016350 0.016350 0.034120"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017060" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016350 0.016350 0.034120"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017060"/><mass value="0.01000"/><inertia ixx="1.1642e-06" ixy="0" ixz="0" iyy="1.1642e-06" iyz="0" izz="1.1642e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.390631 1.134451 -2.286385"/><geometry><sphere radius="0.008886"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.390631 1.134451 -2.286385"/><geometry><sphere radius="0.008886"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5791e-07" ixy="0" ixz="0" iyy="1.5791e-07" iyz="0" izz="1.5791e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.010565 0.001305 0.006111" rpy="1.040142 0.180333 1.588857"/><geometry><box size="0.017771 0.017771 0.024549"/></geometry></visual>
    <collision><origin xyz="0.010565 0.001305 0.006111" rpy="1.040142 0.180333 1.588857"/><geometry><box size="0.017771 0.017771 0.024549"/></geometry></collision>
    <inertial><origin xyz="0.010565 0.001305 0.006111"/><mass value="0.01000"/><inertia ixx="6.0265e-07" ixy="0" ixz="0" iyy="6.0265e-07" iyz="0" izz="6.0265e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011663" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008175" length="0.023325"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011663" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008175" length="0.023325"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011663"/><mass value="0.01000"/><inertia ixx="2.1763e-06" ixy="0" ixz="0" iyy="2.1763e-06" iyz="0" izz="2.1763e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.006707 -0.000058 -0.003362" rpy="2.068670 0.352852 1.747778"/><geometry><cylinder radius="0.007464" length="0.015006"/></geometry></visual>
    <collision><origin xyz="0.006707 -0.000058 -0.003362" rpy="2.068670 0.352852 1.747778"/><geometry><cylinder radius="0.007464" length="0.015006"/></geometry></collision>
    <inertial><origin xyz="0.006707 -0.000058 -0.003362"/><mass value="0.01000"/><inertia ixx="9.0075e-07" ixy="0" ixz="0" iyy="9.0075e-07" iyz="0" izz="9.0075e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 0.000000 0.004966" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006753"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004966" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006753"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004966"/><mass value="0.01000"/><inertia ixx="1.8242e-07" ixy="0" ixz="0" iyy="1.8242e-07" iyz="0" izz="1.8242e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.129026 -0.109788 -1.505167"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.038013 -0.030860 -0.055775" rpy="-2.106721 0.650575 1.203534"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.49093" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.39633" upper="1.03689" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.083142" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.066950 -0.029727 0.011927" rpy="2.022993 0.648200 -1.276557"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.22169" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.073055 0.316433 2.885802"/>
    <axis xyz="0.919430 0.142072 -0.366693"/>
    <limit lower="-0.59613" upper="0.26967" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.006795 0.018190 -0.009990" rpy="2.084907 -0.375452 -2.988283"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.56460" upper="0.04880" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.015871" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.14873" upper="0.65673" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.013701" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78624" upper="0.08573" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.012680" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.065310 0.032651 0.013295" rpy="3.125653 -0.890316 2.186245"/>
    <axis xyz="-0.185005 0.716185 -0.672943"/>
    <limit lower="-0.46897" upper="0.46897" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.519166 0.043804 2.310101"/>
    <axis xyz="-0.549706 -0.086376 -0.830880"/>
    <limit lower="-0.33392" upper="0.99688" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.042582 0.038648 0.024155" rpy="0.801057 0.980688 -2.985735"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.97636" upper="0.24045" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.83920" offset="-0.08977"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.034120" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.039254 0.042167 -0.046790" rpy="2.850755 -0.035695 0.005467"/>
    <axis xyz="-0.837170 -0.382657 0.390793"/>
    <limit lower="0.00000" upper="0.24159" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.032358 -0.273991 3.019238"/>
    <axis xyz="0.017767 -0.983624 0.179357"/>
    <limit lower="-0.61787" upper="0.31283" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.021129 0.002610 0.012223" rpy="1.040142 0.180333 1.588857"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.57870" upper="0.06509" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.023325" rpy="-3.124257 -1.106041 1.948309"/>
    <axis xyz="0.165212 -0.923733 0.345576"/>
    <limit lower="-0.59066" upper="0.12367" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.013415 -0.000117 -0.006725" rpy="2.068670 0.352852 1.747778"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.60965" upper="0.08003" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.009933" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
