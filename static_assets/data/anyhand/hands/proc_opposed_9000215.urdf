<?xml version="1.0"?>
<robot name="proc_opposed_9000215">
  <link name="palm">
    <visual><origin xyz="0.002500 0.007334 -0.021821" rpy="-2.802322 -0.036793 -0.224631"/><geometry><box size="0.065644 0.070732 0.046311"/></geometry></visual>
    <collision><origin xyz="0.002500 0.007334 -0.021821" rpy="-2.802322 -0.036793 -0.224631"/><geometry><box size="0.065644 0.070732 0.046311"/></geometry></collision>
    <inertial><origin xyz="0.002500 0.007334 -0.021821"/><mass value="0.30000"/><inertia ixx="1.5009e-04" ixy="0" ixz="0" iyy="1.5009e-04" iyz="0" izz="1.5009e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017987" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009543" length="0.035974"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017987" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009543" length="0.035974"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017987"/><mass value="0.01000"/><inertia ixx="5.1766e-06" ixy="0" ixz="0" iyy="5.1766e-06" iyz="0" izz="5.1766e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008877" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017559 0.017559 0.017754"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008877" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017559 0.017559 0.017754"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008877"/><mass value="0.01000"/><inertia ixx="3.1522e-07" ixy="0" ixz="0" iyy="3.1522e-07" iyz="0" izz="3.1522e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000915 0.006790 0.005148" rpy="-0.469293 0.831877 0.835547"/><geometry><box size="0.016032 0.016032 0.017140"/></geometry></visual>
    <collision><origin xyz="0.000915 0.006790 0.005148" rpy="-0.469293 0.831877 0.835547"/><geometry><box size="0.016032 0.016032 0.017140"/></geometry></collision>
    <inertial><origin xyz="0.000915 0.006790 0.005148"/><mass value="0.01000"/><inertia ixx="2.9377e-07" ixy="0" ixz="0" iyy="2.9377e-07" iyz="0" izz="2.9377e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000143 -0.005595 -0.003774" rpy="2.501436 0.799445 0.740754"/><geometry><cylinder radius="0.007253" length="0.013501"/></geometry></visual>
    <collision><origin xyz="-0.000143 -0.005595 -0.003774" rpy="2.501436 0.799445 0.740754"/><geometry><cylinder radius="0.007253" length="0.013501"/></geometry></collision>
    <inertial><origin xyz="-0.000143 -0.005595 -0.003774"/><mass value="0.01000"/><inertia ixx="7.2910e-07" ixy="0" ixz="0" iyy="7.2910e-07" iyz="0" izz="7.2910e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.020234" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019086 0.019086 0.040468"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020234" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019086 0.019086 0.040468"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020234"/><mass value="0.01000"/><inertia ixx="1.6377e-06" ixy="0" ixz="0" iyy="1.6377e-06" iyz="0" izz="1.6377e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.005787" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008780" length="0.011574"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005787" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008780" length="0.011574"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005787"/><mass value="0.01000"/><inertia ixx="5.3583e-07" ixy="0" ixz="0" iyy="5.3583e-07" iyz="0" izz="5.3583e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.004837 0.000683 0.001585" rpy="1.051778 -0.899504 2.131696"/><geometry><box size="0.016032 0.016032 0.010271"/></geometry></visual>
    <collision><origin xyz="0.004837 0.000683 0.001585" rpy="1.051778 -0.899504 2.131696"/><geometry><box size="0.016032 0.016032 0.010271"/></geometry></collision>
    <inertial><origin xyz="0.004837 0.000683 0.001585"/><mass value="0.01000"/><inertia ixx="2.5704e-07" ixy="0" ixz="0" iyy="2.5704e-07" iyz="0" izz="2.5704e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.001939" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007253" length="0.003878"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.001939" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007253" length="0.003878"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.001939"/><mass value="0.01000"/><inertia ixx="2.1041e-07" ixy="0" ixz="0" iyy="2.1041e-07" iyz="0" izz="2.1041e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.004056" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008112"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004056" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008112"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004056"/><mass value="0.00400"/><inertia ixx="1.0528e-07" ixy="0" ixz="0" iyy="1.0528e-07" iyz="0" izz="1.0528e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.039015 -0.339032 1.359147"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.001922 -0.001798 -0.061777" rpy="-2.927108 -0.036793 -0.224631"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32891" upper="0.70172" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.035974" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.54370" upper="0.06361" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.017754" rpy="0.922119 -0.107010 -1.099146"/>
    <axis xyz="0.451758 0.499503 -0.739197"/>
    <limit lower="-0.08168" upper="0.71245" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.001831 0.013580 0.010295" rpy="-1.481668 0.713045 2.345653"/>
    <axis xyz="0.514436 0.470437 -0.716969"/>
    <limit lower="0.07130" upper="0.67130" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000287 -0.011190 -0.007548" rpy="-2.484368 -0.208786 1.436970"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.010569 0.038445 -0.047262" rpy="2.673800 0.036793 2.916962"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80704" upper="0.38719" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.040468" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.60151" upper="0.36646" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.72680" offset="0.03505"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.011574" rpy="0.407027 -1.228154 -2.967026"/>
    <axis xyz="0.330871 -0.526694 -0.783019"/>
    <limit lower="-0.91630" upper="0.15819" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.81600" offset="-0.20775"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.009674 0.001366 0.003169" rpy="1.051778 -0.899504 2.131696"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89743" upper="0.49955" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.08603" offset="0.02905"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.003878" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
