<?xml version="1.0"?>
<robot name="proc_opposed_9000293">
  <link name="post">
    <visual><origin xyz="0.069321 0.008306 0.013710" rpy="-1.323695 -0.663603 -1.605698"/><geometry><cylinder radius="0.018245" length="0.142301"/></geometry></visual>
    <collision><origin xyz="0.069321 0.008306 0.013710" rpy="-1.323695 -0.663603 -1.605698"/><geometry><cylinder radius="0.018245" length="0.142301"/></geometry></collision>
    <inertial><origin xyz="0.069321 0.008306 0.013710"/><mass value="0.50000"/><inertia ixx="4.0499e-03" ixy="0" ixz="0" iyy="4.0499e-03" iyz="0" izz="4.0499e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015353" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.075979 0.092971 0.030706"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015353" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.075979 0.092971 0.030706"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015353"/><mass value="0.30000"/><inertia ixx="2.5931e-04" ixy="0" ixz="0" iyy="2.5931e-04" iyz="0" izz="2.5931e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010464"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010464"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1900e-07" ixy="0" ixz="0" iyy="2.1900e-07" iyz="0" izz="2.1900e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.002330 -0.010620 0.011798" rpy="0.232091 0.714152 -1.440440"/><geometry><box size="0.020929 0.020929 0.032088"/></geometry></visual>
    <collision><origin xyz="-0.002330 -0.010620 0.011798" rpy="0.232091 0.714152 -1.440440"/><geometry><box size="0.020929 0.020929 0.032088"/></geometry></collision>
    <inertial><origin xyz="-0.002330 -0.010620 0.011798"/><mass value="0.01000"/><inertia ixx="1.0296e-06" ixy="0" ixz="0" iyy="1.0296e-06" iyz="0" izz="1.0296e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.010524" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019254 0.019254 0.021048"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010524" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019254 0.019254 0.021048"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010524"/><mass value="0.01000"/><inertia ixx="4.4301e-07" ixy="0" ixz="0" iyy="4.4301e-07" iyz="0" izz="4.4301e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.003737" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017580 0.017580 0.007474"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003737" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017580 0.017580 0.007474"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003737"/><mass value="0.01000"/><inertia ixx="3.0906e-07" ixy="0" ixz="0" iyy="3.0906e-07" iyz="0" izz="3.0906e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000054 0.001216 -0.002302" rpy="-3.121575 -0.486027 1.483680"/><geometry><cylinder radius="0.007953" length="0.005208"/></geometry></visual>
    <collision><origin xyz="0.000054 0.001216 -0.002302" rpy="-3.121575 -0.486027 1.483680"/><geometry><cylinder radius="0.007953" length="0.005208"/></geometry></collision>
    <inertial><origin xyz="0.000054 0.001216 -0.002302"/><mass value="0.01000"/><inertia ixx="2.5299e-07" ixy="0" ixz="0" iyy="2.5299e-07" iyz="0" izz="2.5299e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010464"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010464"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1900e-07" ixy="0" ixz="0" iyy="2.1900e-07" iyz="0" izz="2.1900e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016894" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020929 0.020929 0.033787"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016894" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020929 0.020929 0.033787"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016894"/><mass value="0.01000"/><inertia ixx="1.1416e-06" ixy="0" ixz="0" iyy="1.1416e-06" iyz="0" izz="1.1416e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012733" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019254 0.019254 0.025466"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012733" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019254 0.019254 0.025466"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012733"/><mass value="0.01000"/><inertia ixx="6.4851e-07" ixy="0" ixz="0" iyy="6.4851e-07" iyz="0" izz="6.4851e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.005114 -0.000725 0.000720" rpy="1.424264 0.330328 -1.477712"/><geometry><sphere radius="0.008790"/></geometry></visual>
    <collision><origin xyz="-0.005114 -0.000725 0.000720" rpy="1.424264 0.330328 -1.477712"/><geometry><sphere radius="0.008790"/></geometry></collision>
    <inertial><origin xyz="-0.005114 -0.000725 0.000720"/><mass value="0.01000"/><inertia ixx="3.0906e-07" ixy="0" ixz="0" iyy="3.0906e-07" iyz="0" izz="3.0906e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010464"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010464"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1900e-07" ixy="0" ixz="0" iyy="2.1900e-07" iyz="0" izz="2.1900e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.014424 0.006049 0.018079" rpy="0.683468 -0.222596 2.232591"/><geometry><box size="0.020929 0.020929 0.047812"/></geometry></visual>
    <collision><origin xyz="0.014424 0.006049 0.018079" rpy="0.683468 -0.222596 2.232591"/><geometry><box size="0.020929 0.020929 0.047812"/></geometry></collision>
    <inertial><origin xyz="0.014424 0.006049 0.018079"/><mass value="0.01000"/><inertia ixx="2.2860e-06" ixy="0" ixz="0" iyy="2.2860e-06" iyz="0" izz="2.2860e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.002989 -0.012631 0.009807" rpy="-0.478082 -0.824418 1.953006"/><geometry><sphere radius="0.016268"/></geometry></visual>
    <collision><origin xyz="-0.002989 -0.012631 0.009807" rpy="-0.478082 -0.824418 1.953006"/><geometry><sphere radius="0.016268"/></geometry></collision>
    <inertial><origin xyz="-0.002989 -0.012631 0.009807"/><mass value="0.01000"/><inertia ixx="1.0586e-06" ixy="0" ixz="0" iyy="1.0586e-06" iyz="0" izz="1.0586e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.004447" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008895"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004447" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008895"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004447"/><mass value="0.00400"/><inertia ixx="1.2658e-07" ixy="0" ixz="0" iyy="1.2658e-07" iyz="0" izz="1.2658e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.323695 -0.663603 -1.605698"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.685354 -0.490916 -0.387292"/>
    <axis xyz="-0.333079 -0.282726 0.899513"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.000943 0.001752 0.000202" rpy="-1.337961 1.118655 0.703812"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.023525 0.032021 0.043170" rpy="-0.010116 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.41665" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.732857 0.145720 1.471356"/>
    <axis xyz="0.098225 -0.749238 -0.654977"/>
    <limit lower="-0.15497" upper="0.78353" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.004659 -0.021239 0.023597" rpy="0.232091 0.714152 -1.440440"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01911" upper="0.61911" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.021048" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09628" upper="0.76053" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.007474" rpy="2.655592 -0.020695 1.493773"/>
    <axis xyz="-0.076930 -0.880843 -0.467117"/>
    <limit lower="-0.60150" upper="0.02781" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000108 0.002432 -0.004604" rpy="-3.121575 -0.486027 1.483680"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.023525 0.032021 0.043170" rpy="-0.008550 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.41665" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15497" upper="0.78353" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.033787" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00584" upper="1.13934" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.025466" rpy="-0.788978 1.373492 1.105672"/>
    <axis xyz="0.087924 -0.941841 -0.324353"/>
    <limit lower="-0.05724" upper="1.29121" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.10140" offset="-0.01367"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.010227 -0.001451 0.001441" rpy="2.694237 0.139256 3.027373"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.000000 -0.032021 0.043170" rpy="-0.071053 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.41665" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.322874 -0.647717 -2.421276"/>
    <axis xyz="-0.599371 0.769427 0.220762"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.028848 0.012098 0.036158" rpy="-0.823171 0.894439 0.528596"/>
    <axis xyz="0.253242 -0.629991 -0.734153"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="-0.005979 -0.025261 0.019615" rpy="-0.478082 -0.824418 1.953006"/>
  </joint>
</robot>
