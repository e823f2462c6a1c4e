<?xml version="1.0"?>
<robot name="proc_circle_9000287">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.027287" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.089758 0.089758 0.054574"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027287" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.089758 0.089758 0.054574"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027287"/><mass value="0.30000"/><inertia ixx="2.4169e-04" ixy="0" ixz="0" iyy="2.4169e-04" iyz="0" izz="2.4169e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.858933 -0.021848 2.873835"/><geometry><sphere radius="0.010357"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.858933 -0.021848 2.873835"/><geometry><sphere radius="0.010357"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1454e-07" ixy="0" ixz="0" iyy="2.1454e-07" iyz="0" izz="2.1454e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.018445 0.011856 0.003285" rpy="0.187627 -1.419391 -2.760050"/><geometry><cylinder radius="0.010357" length="0.044342"/></geometry></visual>
    <collision><origin xyz="0.018445 0.011856 0.003285" rpy="0.187627 -1.419391 -2.760050"/><geometry><cylinder radius="0.010357" length="0.044342"/></geometry></collision>
    <inertial><origin xyz="0.018445 0.011856 0.003285"/><mass value="0.01000"/><inertia ixx="7.8650e-06" ixy="0" ixz="0" iyy="7.8650e-06" iyz="0" izz="7.8650e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000852 0.002502 0.007572" rpy="-0.271823 -0.199787 -0.290605"/><geometry><sphere radius="0.009529"/></geometry></visual>
    <collision><origin xyz="-0.000852 0.002502 0.007572" rpy="-0.271823 -0.199787 -0.290605"/><geometry><sphere radius="0.009529"/></geometry></collision>
    <inertial><origin xyz="-0.000852 0.002502 0.007572"/><mass value="0.01000"/><inertia ixx="3.6318e-07" ixy="0" ixz="0" iyy="3.6318e-07" iyz="0" izz="3.6318e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 -0.000000 0.004402" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008804"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004402" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008804"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004402"/><mass value="0.00400"/><inertia ixx="1.2400e-07" ixy="0" ixz="0" iyy="1.2400e-07" iyz="0" izz="1.2400e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.554484 0.912525 1.870791"/><geometry><sphere radius="0.010357"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.554484 0.912525 1.870791"/><geometry><sphere radius="0.010357"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1454e-07" ixy="0" ixz="0" iyy="2.1454e-07" iyz="0" izz="2.1454e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.018228 -0.008990 0.003455" rpy="1.400553 -0.148029 -1.087245"/><geometry><box size="0.020714 0.020714 0.041232"/></geometry></visual>
    <collision><origin xyz="-0.018228 -0.008990 0.003455" rpy="1.400553 -0.148029 -1.087245"/><geometry><box size="0.020714 0.020714 0.041232"/></geometry></collision>
    <inertial><origin xyz="-0.018228 -0.008990 0.003455"/><mass value="0.01000"/><inertia ixx="1.7001e-06" ixy="0" ixz="0" iyy="1.7001e-06" iyz="0" izz="1.7001e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.007645 -0.005864 0.007080" rpy="0.384744 0.877792 -2.002801"/><geometry><cylinder radius="0.009529" length="0.023912"/></geometry></visual>
    <collision><origin xyz="-0.007645 -0.005864 0.007080" rpy="0.384744 0.877792 -2.002801"/><geometry><cylinder radius="0.009529" length="0.023912"/></geometry></collision>
    <inertial><origin xyz="-0.007645 -0.005864 0.007080"/><mass value="0.01000"/><inertia ixx="2.2872e-06" ixy="0" ixz="0" iyy="2.2872e-06" iyz="0" izz="2.2872e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.007666 -0.027472 0.066931" rpy="-2.823289 0.106969 -0.519003"/>
    <axis xyz="-0.094024 -0.263422 -0.960088"/>
    <limit lower="-0.27694" upper="0.27694" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.001737 1.258071 0.905093"/>
    <axis xyz="-0.139982 -0.056161 0.988560"/>
    <limit lower="-0.24584" upper="1.38717" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.036889 0.023712 0.006571" rpy="-0.559522 -1.172523 -1.685016"/>
    <axis xyz="-0.939014 0.280832 -0.198460"/>
    <limit lower="-0.79694" upper="0.29553" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.60775" offset="0.09612"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.001704 0.005005 0.015144" rpy="-0.271823 -0.199787 -0.290605"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.010169 0.026647 0.066931" rpy="-2.083428 0.591038 1.425703"/>
    <axis xyz="-0.334594 -0.792875 -0.509310"/>
    <limit lower="-0.27542" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.133251 -0.058661 1.277166"/>
    <axis xyz="-0.459842 0.875667 -0.147489"/>
    <limit lower="-1.34196" upper="0.37474" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.036456 -0.017981 0.006909" rpy="-1.303554 -0.589635 0.922677"/>
    <axis xyz="0.267482 0.580159 0.769330"/>
    <limit lower="-1.31030" upper="0.03802" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.015290 -0.011727 0.014160" rpy="3.040669 0.206860 2.264795"/>
  </joint>
</robot>
