<?xml version="1.0"?>
<robot name="proc_opposed_9000296">
  <link name="post">
    <visual><origin xyz="0.041030 0.067560 0.028694" rpy="-1.222250 -0.042247 -0.561130"/><geometry><cylinder radius="0.024908" length="0.168181"/></geometry></visual>
    <collision><origin xyz="0.041030 0.067560 0.028694" rpy="-1.222250 -0.042247 -0.561130"/><geometry><cylinder radius="0.024908" length="0.168181"/></geometry></collision>
    <inertial><origin xyz="0.041030 0.067560 0.028694"/><mass value="0.50000"/><inertia ixx="5.6570e-03" ixy="0" ixz="0" iyy="5.6570e-03" iyz="0" izz="5.6570e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.021499 0.005992 -0.009717" rpy="2.466777 1.034144 -1.021471"/><geometry><box size="0.080037 0.074745 0.048684"/></geometry></visual>
    <collision><origin xyz="-0.021499 0.005992 -0.009717" rpy="2.466777 1.034144 -1.021471"/><geometry><box size="0.080037 0.074745 0.048684"/></geometry></collision>
    <inertial><origin xyz="-0.021499 0.005992 -0.009717"/><mass value="0.30000"/><inertia ixx="1.9218e-04" ixy="0" ixz="0" iyy="1.9218e-04" iyz="0" izz="1.9218e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.014067 0.000712 -0.044043" rpy="2.899847 0.195219 2.287951"/><geometry><cylinder radius="0.010452" length="0.092482"/></geometry></visual>
    <collision><origin xyz="0.014067 0.000712 -0.044043" rpy="2.899847 0.195219 2.287951"/><geometry><cylinder radius="0.010452" length="0.092482"/></geometry></collision>
    <inertial><origin xyz="0.014067 0.000712 -0.044043"/><mass value="0.01000"/><inertia ixx="3.4211e-05" ixy="0" ixz="0" iyy="3.4211e-05" iyz="0" izz="3.4211e-05"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.014355" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020904 0.020904 0.028710"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014355" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020904 0.020904 0.028710"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014355"/><mass value="0.01000"/><inertia ixx="8.2428e-07" ixy="0" ixz="0" iyy="8.2428e-07" iyz="0" izz="8.2428e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.010729" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019232 0.019232 0.021457"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010729" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019232 0.019232 0.021457"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010729"/><mass value="0.01000"/><inertia ixx="4.6041e-07" ixy="0" ixz="0" iyy="4.6041e-07" iyz="0" izz="4.6041e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.003104 0.009692 0.003223" rpy="-1.144134 -0.753268 0.008495"/><geometry><box size="0.017559 0.017559 0.021350"/></geometry></visual>
    <collision><origin xyz="-0.003104 0.009692 0.003223" rpy="-1.144134 -0.753268 0.008495"/><geometry><box size="0.017559 0.017559 0.021350"/></geometry></collision>
    <inertial><origin xyz="-0.003104 0.009692 0.003223"/><mass value="0.01000"/><inertia ixx="4.5583e-07" ixy="0" ixz="0" iyy="4.5583e-07" iyz="0" izz="4.5583e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.010496" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010496"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010496" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010496"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010496"/><mass value="0.01000"/><inertia ixx="4.4065e-07" ixy="0" ixz="0" iyy="4.4065e-07" iyz="0" izz="4.4065e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.025205" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020904 0.020904 0.050409"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025205" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020904 0.020904 0.050409"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025205"/><mass value="0.01000"/><inertia ixx="2.5411e-06" ixy="0" ixz="0" iyy="2.5411e-06" iyz="0" izz="2.5411e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.006568 -0.011064 -0.007992" rpy="2.379498 -0.753313 -1.157535"/><geometry><sphere radius="0.015147"/></geometry></visual>
    <collision><origin xyz="-0.006568 -0.011064 -0.007992" rpy="2.379498 -0.753313 -1.157535"/><geometry><sphere radius="0.015147"/></geometry></collision>
    <inertial><origin xyz="-0.006568 -0.011064 -0.007992"/><mass value="0.01000"/><inertia ixx="9.1772e-07" ixy="0" ixz="0" iyy="9.1772e-07" iyz="0" izz="9.1772e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.012979 -0.035260 0.039726" rpy="0.010156 -0.757496 1.203316"/><geometry><cylinder radius="0.010452" length="0.109358"/></geometry></visual>
    <collision><origin xyz="-0.012979 -0.035260 0.039726" rpy="0.010156 -0.757496 1.203316"/><geometry><cylinder radius="0.010452" length="0.109358"/></geometry></collision>
    <inertial><origin xyz="-0.012979 -0.035260 0.039726"/><mass value="0.01000"/><inertia ixx="4.7837e-05" ixy="0" ixz="0" iyy="4.7837e-05" iyz="0" izz="4.7837e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 -0.000000 0.004442" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008884"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004442" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008884"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004442"/><mass value="0.00400"/><inertia ixx="1.2629e-07" ixy="0" ixz="0" iyy="1.2629e-07" iyz="0" izz="1.2629e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000976 -0.001607 -0.000682" rpy="-2.552892 -0.604463 0.554212"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.069659 0.006356 0.004888" rpy="-0.583917 -0.804248 -2.664819"/>
    <axis xyz="-0.644759 0.739363 -0.193981"/>
    <limit lower="-0.36164" upper="1.32729" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.056009 -0.015940 -0.039057" rpy="2.331304 1.034144 -1.021471"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.26166" upper="0.86410" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.028710" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13530" upper="0.71721" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.021457" rpy="1.249802 0.295060 0.703818"/>
    <axis xyz="-0.729431 -0.006197 -0.684027"/>
    <limit lower="-0.64504" upper="0.10145" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.006209 0.019384 0.006445" rpy="-1.144134 -0.753268 0.008495"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07443" upper="0.54603" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.69720" offset="0.04630"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.020992" rpy="-0.647693 1.493752 -0.067639"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.051982 0.046036 -0.009754" rpy="-2.581434 -1.034144 2.120122"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.63225" upper="0.49583" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.050409" rpy="-2.196375 0.448469 -1.239697"/>
    <axis xyz="-0.292936 0.668020 -0.684059"/>
    <limit lower="-1.82316" upper="0.31392" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.95724" offset="-0.21071"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.038333 0.023740 -0.053699" rpy="1.241794 -0.602898 -2.024966"/>
    <axis xyz="-0.261027 -0.678050 -0.687104"/>
    <limit lower="-1.04198" upper="0.41927" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="-0.025958 -0.070519 0.079451" rpy="0.010156 -0.757496 1.203316"/>
  </joint>
</robot>
