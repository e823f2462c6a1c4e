<?xml version="1.0"?>
<robot name="proc_circle_9000413">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.029668" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.117837 0.117837 0.059336"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029668" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.117837 0.117837 0.059336"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029668"/><mass value="0.30000"/><inertia ixx="4.1656e-04" ixy="0" ixz="0" iyy="4.1656e-04" iyz="0" izz="4.1656e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010114"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010114"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0460e-07" ixy="0" ixz="0" iyy="2.0460e-07" iyz="0" izz="2.0460e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.013837 0.004354 0.020113" rpy="-0.436914 -0.461986 -2.028024"/><geometry><cylinder radius="0.010114" length="0.049597"/></geometry></visual>
    <collision><origin xyz="0.013837 0.004354 0.020113" rpy="-0.436914 -0.461986 -2.028024"/><geometry><cylinder radius="0.010114" length="0.049597"/></geometry></collision>
    <inertial><origin xyz="0.013837 0.004354 0.020113"/><mass value="0.01000"/><inertia ixx="9.8394e-06" ixy="0" ixz="0" iyy="9.8394e-06" iyz="0" izz="9.8394e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.016995" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009305" length="0.033991"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016995" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009305" length="0.033991"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016995"/><mass value="0.01000"/><inertia ixx="4.6215e-06" ixy="0" ixz="0" iyy="4.6215e-06" iyz="0" izz="4.6215e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010114"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010114"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0460e-07" ixy="0" ixz="0" iyy="2.0460e-07" iyz="0" izz="2.0460e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000519 -0.013995 0.007592" rpy="-0.338828 -1.041072 1.921418"/><geometry><cylinder radius="0.010114" length="0.031861"/></geometry></visual>
    <collision><origin xyz="-0.000519 -0.013995 0.007592" rpy="-0.338828 -1.041072 1.921418"/><geometry><cylinder radius="0.010114" length="0.031861"/></geometry></collision>
    <inertial><origin xyz="-0.000519 -0.013995 0.007592"/><mass value="0.01000"/><inertia ixx="4.0604e-06" ixy="0" ixz="0" iyy="4.0604e-06" iyz="0" izz="4.0604e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012046" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009305" length="0.024092"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012046" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009305" length="0.024092"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012046"/><mass value="0.01000"/><inertia ixx="2.3216e-06" ixy="0" ixz="0" iyy="2.3216e-06" iyz="0" izz="2.3216e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005861" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008496"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005861" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008496"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005861"/><mass value="0.01000"/><inertia ixx="2.8873e-07" ixy="0" ixz="0" iyy="2.8873e-07" iyz="0" izz="2.8873e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010114"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010114"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0460e-07" ixy="0" ixz="0" iyy="2.0460e-07" iyz="0" izz="2.0460e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.017816 0.008061 -0.006179" rpy="2.190359 -1.025252 1.448160"/><geometry><box size="0.020229 0.020229 0.041015"/></geometry></visual>
    <collision><origin xyz="0.017816 0.008061 -0.006179" rpy="2.190359 -1.025252 1.448160"/><geometry><box size="0.020229 0.020229 0.041015"/></geometry></collision>
    <inertial><origin xyz="0.017816 0.008061 -0.006179"/><mass value="0.01000"/><inertia ixx="1.6822e-06" ixy="0" ixz="0" iyy="1.6822e-06" iyz="0" izz="1.6822e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.016761 -0.006637 -0.004999" rpy="2.084579 -0.996007 -1.636098"/><geometry><box size="0.018610 0.018610 0.037416"/></geometry></visual>
    <collision><origin xyz="-0.016761 -0.006637 -0.004999" rpy="2.084579 -0.996007 -1.636098"/><geometry><box size="0.018610 0.018610 0.037416"/></geometry></collision>
    <inertial><origin xyz="-0.016761 -0.006637 -0.004999"/><mass value="0.01000"/><inertia ixx="1.4000e-06" ixy="0" ixz="0" iyy="1.4000e-06" iyz="0" izz="1.4000e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000137 -0.000142 -0.005201" rpy="-3.124360 0.033680 1.276765"/><geometry><box size="0.016992 0.016992 0.010409"/></geometry></visual>
    <collision><origin xyz="-0.000137 -0.000142 -0.005201" rpy="-3.124360 0.033680 1.276765"/><geometry><box size="0.016992 0.016992 0.010409"/></geometry></collision>
    <inertial><origin xyz="-0.000137 -0.000142 -0.005201"/><mass value="0.01000"/><inertia ixx="2.8873e-07" ixy="0" ixz="0" iyy="2.8873e-07" iyz="0" izz="2.8873e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010114"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010114"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0460e-07" ixy="0" ixz="0" iyy="2.0460e-07" iyz="0" izz="2.0460e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.010452 0.005309 -0.017788" rpy="-2.579720 -0.163459 1.353796"/><geometry><box size="0.020229 0.020229 0.042608"/></geometry></visual>
    <collision><origin xyz="-0.010452 0.005309 -0.017788" rpy="-2.579720 -0.163459 1.353796"/><geometry><box size="0.020229 0.020229 0.042608"/></geometry></collision>
    <inertial><origin xyz="-0.010452 0.005309 -0.017788"/><mass value="0.01000"/><inertia ixx="1.8154e-06" ixy="0" ixz="0" iyy="1.8154e-06" iyz="0" izz="1.8154e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.015496" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.018610 0.018610 0.030992"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.015496" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.018610 0.018610 0.030992"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.015496"/><mass value="0.01000"/><inertia ixx="9.6053e-07" ixy="0" ixz="0" iyy="9.6053e-07" iyz="0" izz="9.6053e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010114"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010114"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.0460e-07" ixy="0" ixz="0" iyy="2.0460e-07" iyz="0" izz="2.0460e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000691 0.032051 0.016587" rpy="-0.882648 0.761857 0.537791"/><geometry><cylinder radius="0.010114" length="0.072190"/></geometry></visual>
    <collision><origin xyz="-0.000691 0.032051 0.016587" rpy="-0.882648 0.761857 0.537791"/><geometry><cylinder radius="0.010114" length="0.072190"/></geometry></collision>
    <inertial><origin xyz="-0.000691 0.032051 0.016587"/><mass value="0.01000"/><inertia ixx="2.0846e-05" ixy="0" ixz="0" iyy="2.0846e-05" iyz="0" izz="2.0846e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.010580" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010580"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010580" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010580"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010580"/><mass value="0.01000"/><inertia ixx="4.4771e-07" ixy="0" ixz="0" iyy="4.4771e-07" iyz="0" izz="4.4771e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.008408 0.041970 0.071450" rpy="-0.036688 -0.000000 0.197724"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.22373" upper="0.22373" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.213174 -0.591934 2.067128"/>
    <axis xyz="0.395183 0.803217 -0.445727"/>
    <limit lower="-1.02712" upper="0.15670" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.027673 0.008708 0.040227" rpy="-0.436914 -0.461986 -2.028024"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.07213" upper="1.24917" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.040006 0.015221 0.071450" rpy="-0.295871 -0.000000 1.207233"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.22373" upper="0.22373" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.073763 0.032612 -1.745333"/>
    <axis xyz="-0.173559 0.474553 0.862947"/>
    <limit lower="-0.15670" upper="1.02712" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.001039 -0.027991 0.015184" rpy="-0.338828 -1.041072 1.921418"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.00455" upper="1.15376" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.024092" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.06142" upper="1.13582" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.025424 -0.034435 0.071450" rpy="-0.150451 -0.000000 2.505619"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.22373" upper="0.22373" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.224801 -1.052655 1.442280"/>
    <axis xyz="-0.063475 -0.514987 -0.854845"/>
    <limit lower="-1.02712" upper="0.15670" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.035631 0.016122 -0.012358" rpy="-0.035238 -0.052626 -3.108353"/>
    <axis xyz="0.035477 0.542499 -0.839307"/>
    <limit lower="-1.21044" upper="0.12146" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.033523 -0.013275 -0.009997" rpy="1.240546 -0.779774 2.185950"/>
    <axis xyz="-0.289649 -0.956540 0.033674"/>
    <limit lower="-1.50234" upper="0.11965" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="1.14272" offset="-0.06915"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.029499 -0.031016 0.071450" rpy="-0.158838 -0.000000 -2.381258"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.22373" upper="0.22373" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.851568 0.512809 1.324524"/>
    <axis xyz="-0.212432 -0.963530 -0.162732"/>
    <limit lower="-1.20871" upper="0.25494" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.020905 0.010618 -0.035577" rpy="-2.579720 -0.163459 1.353796"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.22199" upper="1.47392" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.09037" offset="0.10599"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.000000 -0.000000 0.030992" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="0.037106 0.021338 0.071450" rpy="-0.288308 -0.000000 -1.048909"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.22373" upper="0.22373" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.093229 0.019156 -0.900097"/>
    <axis xyz="-0.621420 -0.370634 0.690266"/>
    <limit lower="-1.27575" upper="0.37650" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.001383 0.064101 0.033174" rpy="-0.882648 0.761857 0.537791"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.15726" upper="0.40284" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="0.88371" offset="0.02013"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.021159" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
</robot>
