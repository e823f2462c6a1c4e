<?xml version="1.0"?>
<robot name="proc_opposed_9000057">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.124759" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020438" length="0.249518"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.124759" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020438" length="0.249518"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.124759"/><mass value="0.50000"/><inertia ixx="1.2452e-02" ixy="0" ixz="0" iyy="1.2452e-02" iyz="0" izz="1.2452e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.002455 -0.015242 -0.010468" rpy="2.540848 0.822611 0.659311"/><geometry><box size="0.081564 0.087275 0.037305"/></geometry></visual>
    <collision><origin xyz="-0.002455 -0.015242 -0.010468" rpy="2.540848 0.822611 0.659311"/><geometry><box size="0.081564 0.087275 0.037305"/></geometry></collision>
    <inertial><origin xyz="-0.002455 -0.015242 -0.010468"/><mass value="0.30000"/><inertia ixx="2.2851e-04" ixy="0" ixz="0" iyy="2.2851e-04" iyz="0" izz="2.2851e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.478027 -1.135109 -2.699157"/><geometry><sphere radius="0.008306"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.478027 -1.135109 -2.699157"/><geometry><sphere radius="0.008306"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3797e-07" ixy="0" ixz="0" iyy="1.3797e-07" iyz="0" izz="1.3797e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005298 0.024845 -0.010255" rpy="-2.059544 0.647967 -0.520673"/><geometry><box size="0.016611 0.016611 0.054790"/></geometry></visual>
    <collision><origin xyz="0.005298 0.024845 -0.010255" rpy="-2.059544 0.647967 -0.520673"/><geometry><box size="0.016611 0.016611 0.054790"/></geometry></collision>
    <inertial><origin xyz="0.005298 0.024845 -0.010255"/><mass value="0.01000"/><inertia ixx="3.0020e-06" ixy="0" ixz="0" iyy="3.0020e-06" iyz="0" izz="3.0020e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.009361" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007641" length="0.018722"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009361" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007641" length="0.018722"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009361"/><mass value="0.01000"/><inertia ixx="1.4020e-06" ixy="0" ixz="0" iyy="1.4020e-06" iyz="0" izz="1.4020e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.002828" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006977"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002828" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006977"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002828"/><mass value="0.01000"/><inertia ixx="1.9470e-07" ixy="0" ixz="0" iyy="1.9470e-07" iyz="0" izz="1.9470e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008306"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008306"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3797e-07" ixy="0" ixz="0" iyy="1.3797e-07" iyz="0" izz="1.3797e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.013707 0.016297 -0.003906" rpy="-1.920945 -1.017057 -0.398106"/><geometry><cylinder radius="0.008306" length="0.043300"/></geometry></visual>
    <collision><origin xyz="0.013707 0.016297 -0.003906" rpy="-1.920945 -1.017057 -0.398106"/><geometry><cylinder radius="0.008306" length="0.043300"/></geometry></collision>
    <inertial><origin xyz="0.013707 0.016297 -0.003906"/><mass value="0.01000"/><inertia ixx="7.4997e-06" ixy="0" ixz="0" iyy="7.4997e-06" iyz="0" izz="7.4997e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.009002" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007641" length="0.018003"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009002" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007641" length="0.018003"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009002"/><mass value="0.01000"/><inertia ixx="1.2964e-06" ixy="0" ixz="0" iyy="1.2964e-06" iyz="0" izz="1.2964e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007834" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006977" length="0.015667"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007834" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006977" length="0.015667"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007834"/><mass value="0.01000"/><inertia ixx="9.8183e-07" ixy="0" ixz="0" iyy="9.8183e-07" iyz="0" izz="9.8183e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.003987" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006312"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003987" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006312"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003987"/><mass value="0.01000"/><inertia ixx="1.5938e-07" ixy="0" ixz="0" iyy="1.5938e-07" iyz="0" izz="1.5938e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008306"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008306"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3797e-07" ixy="0" ixz="0" iyy="1.3797e-07" iyz="0" izz="1.3797e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.050245" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008306" length="0.100490"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050245" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008306" length="0.100490"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050245"/><mass value="0.01000"/><inertia ixx="4.0393e-05" ixy="0" ixz="0" iyy="4.0393e-05" iyz="0" izz="4.0393e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.534402 -1.068957 1.819040"/>
    <axis xyz="-0.118192 -0.943905 -0.308340"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.001753 0.000490 -0.000828" rpy="2.021276 -0.881699 1.628886"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.004514 -0.063250 0.006201" rpy="-2.523167 -0.405106 -1.060036"/>
    <axis xyz="0.530491 0.760369 0.374725"/>
    <limit lower="-0.34318" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.084199 -0.599719 2.556095"/>
    <axis xyz="0.691656 -0.396634 -0.603567"/>
    <limit lower="-0.35887" upper="1.16469" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.010596 0.049689 -0.020511" rpy="-2.059544 0.647967 -0.520673"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04274" upper="0.19631" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.018722" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08001" upper="0.06165" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.005656" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.035139 -0.039515 -0.035541" rpy="2.500875 0.822611 0.659311"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.48552" upper="0.48552" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.806007 -0.685562 0.894081"/>
    <axis xyz="-0.484746 0.203866 -0.850564"/>
    <limit lower="-0.61559" upper="0.18499" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.027414 0.032594 -0.007811" rpy="-1.920945 -1.017057 -0.398106"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18787" upper="0.59701" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.85547" offset="0.02039"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.018003" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03969" upper="-0.01421" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.15601" offset="-0.27807"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.015667" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.23651" upper="0.76621" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.12758" offset="0.02209"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.007974" rpy="2.855958 -0.184161 -0.384404"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.032359 -0.026427 -0.038768" rpy="-2.681969 -0.822611 -2.482282"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.48889" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02609" upper="0.46708" effort="2" velocity="4"/>
  </joint>
</robot>
