<?xml version="1.0"?>
<robot name="proc_circle_9000324">
  <link name="post">
    <visual><origin xyz="0.023413 -0.012616 0.003968" rpy="1.390600 -0.603387 1.179578"/><geometry><cylinder radius="0.013585" length="0.053781"/></geometry></visual>
    <collision><origin xyz="0.023413 -0.012616 0.003968" rpy="1.390600 -0.603387 1.179578"/><geometry><cylinder radius="0.013585" length="0.053781"/></geometry></collision>
    <inertial><origin xyz="0.023413 -0.012616 0.003968"/><mass value="0.50000"/><inertia ixx="5.7847e-04" ixy="0" ixz="0" iyy="5.7847e-04" iyz="0" izz="5.7847e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.020678 0.011388 -0.006664" rpy="1.911605 -0.621825 -2.277947"/><geometry><box size="0.121581 0.121581 0.049058"/></geometry></visual>
    <collision><origin xyz="-0.020678 0.011388 -0.006664" rpy="1.911605 -0.621825 -2.277947"/><geometry><box size="0.121581 0.121581 0.049058"/></geometry></collision>
    <inertial><origin xyz="-0.020678 0.011388 -0.006664"/><mass value="0.30000"/><inertia ixx="4.4346e-04" ixy="0" ixz="0" iyy="4.4346e-04" iyz="0" izz="4.4346e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.976451 1.187470 -1.536877"/><geometry><sphere radius="0.010917"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.976451 1.187470 -1.536877"/><geometry><sphere radius="0.010917"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3836e-07" ixy="0" ixz="0" iyy="2.3836e-07" iyz="0" izz="2.3836e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.030351" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010917" length="0.060703"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.030351" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010917" length="0.060703"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.030351"/><mass value="0.01000"/><inertia ixx="1.4739e-05" ixy="0" ixz="0" iyy="1.4739e-05" iyz="0" izz="1.4739e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.012160 -0.000939 0.007224" rpy="-0.828445 -0.716860 1.105383"/><geometry><sphere radius="0.014175"/></geometry></visual>
    <collision><origin xyz="-0.012160 -0.000939 0.007224" rpy="-0.828445 -0.716860 1.105383"/><geometry><sphere radius="0.014175"/></geometry></collision>
    <inertial><origin xyz="-0.012160 -0.000939 0.007224"/><mass value="0.01000"/><inertia ixx="8.0370e-07" ixy="0" ixz="0" iyy="8.0370e-07" iyz="0" izz="8.0370e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010917"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010917"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3836e-07" ixy="0" ixz="0" iyy="2.3836e-07" iyz="0" izz="2.3836e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.027668" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010917" length="0.055336"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.027668" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010917" length="0.055336"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.027668"/><mass value="0.01000"/><inertia ixx="1.2248e-05" ixy="0" ixz="0" iyy="1.2248e-05" iyz="0" izz="1.2248e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.008713 0.013176 -0.009172" rpy="-2.655760 0.966896 -1.584670"/><geometry><cylinder radius="0.010044" length="0.036533"/></geometry></visual>
    <collision><origin xyz="0.008713 0.013176 -0.009172" rpy="-2.655760 0.966896 -1.584670"/><geometry><cylinder radius="0.010044" length="0.036533"/></geometry></collision>
    <inertial><origin xyz="0.008713 0.013176 -0.009172"/><mass value="0.01000"/><inertia ixx="5.3386e-06" ixy="0" ixz="0" iyy="5.3386e-06" iyz="0" izz="5.3386e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.005222" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018341 0.018341 0.010444"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005222" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018341 0.018341 0.010444"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005222"/><mass value="0.01000"/><inertia ixx="3.3638e-07" ixy="0" ixz="0" iyy="3.3638e-07" iyz="0" izz="3.3638e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000201 -0.002220 -0.002675" rpy="2.530400 -0.353690 -0.549548"/><geometry><sphere radius="0.008297"/></geometry></visual>
    <collision><origin xyz="-0.000201 -0.002220 -0.002675" rpy="2.530400 -0.353690 -0.549548"/><geometry><sphere radius="0.008297"/></geometry></collision>
    <inertial><origin xyz="-0.000201 -0.002220 -0.002675"/><mass value="0.01000"/><inertia ixx="2.7536e-07" ixy="0" ixz="0" iyy="2.7536e-07" iyz="0" izz="2.7536e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.160230 0.955455 -1.635181"/><geometry><sphere radius="0.010917"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.160230 0.955455 -1.635181"/><geometry><sphere radius="0.010917"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.3836e-07" ixy="0" ixz="0" iyy="2.3836e-07" iyz="0" izz="2.3836e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.033422" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010917" length="0.066844"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033422" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010917" length="0.066844"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033422"/><mass value="0.01000"/><inertia ixx="1.7872e-05" ixy="0" ixz="0" iyy="1.7872e-05" iyz="0" izz="1.7872e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.470242 0.658027 2.209461"/>
    <axis xyz="-0.011555 0.633815 0.773399"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-2.869432 -0.516392 -0.037039"/>
    <axis xyz="-0.794997 -0.532269 0.290980"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000989 -0.000581 0.001638" rpy="1.586106 0.507697 3.089436"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.134393 0.872700 -1.731070"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.038286 0.065520 0.002650" rpy="3.141520 0.387751 2.926744"/>
    <axis xyz="-0.905904 -0.396931 0.147591"/>
    <limit lower="-0.43348" upper="0.43348" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.976451 1.187470 -1.536877"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.25024" upper="0.28692" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.060703" rpy="-0.129195 1.031051 -0.852185"/>
    <axis xyz="0.338332 0.673688 0.657021"/>
    <limit lower="0.05042" upper="1.21757" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.024319 -0.001877 0.014448" rpy="0.436783 0.008260 2.756619"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.043448 0.020109 -0.058938" rpy="-2.113785 0.073478 1.046587"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.37909" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.21695" upper="0.68049" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.055336" rpy="2.178928 -0.497236 -1.579760"/>
    <axis xyz="0.007878 0.567803 0.823127"/>
    <limit lower="-1.05849" upper="0.01306" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.08259" offset="-0.27181"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.017426 0.026352 -0.018345" rpy="-2.655760 0.966896 -1.584670"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.23476" upper="0.45224" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.65408" offset="-0.04286"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 -0.000000 0.010444" rpy="-2.448947 0.057860 -0.641304"/>
    <axis xyz="-0.799976 0.489972 -0.346362"/>
    <limit lower="-0.64178" upper="0.24231" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.87370" offset="0.00276"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000403 -0.004439 -0.005350" rpy="2.833652 0.170044 0.254195"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.074496 0.006062 0.013394" rpy="1.433638 -0.237538 3.065948"/>
    <axis xyz="-0.894025 0.384237 -0.230392"/>
    <limit lower="0.00000" upper="0.41357" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.160230 0.955455 -1.635181"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.17136" upper="1.37994" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.066844" rpy="-0.803791 -0.477568 2.505510"/>
  </joint>
</robot>
