<?xml version="1.0"?>
<robot name="proc_circle_9000270">
  <link name="palm">
    <visual><origin xyz="-0.015690 -0.000533 0.006700" rpy="-1.106548 -0.501995 1.368323"/><geometry><cylinder radius="0.047293" length="0.034137"/></geometry></visual>
    <collision><origin xyz="-0.015690 -0.000533 0.006700" rpy="-1.106548 -0.501995 1.368323"/><geometry><cylinder radius="0.047293" length="0.034137"/></geometry></collision>
    <inertial><origin xyz="-0.015690 -0.000533 0.006700"/><mass value="0.30000"/><inertia ixx="2.6839e-04" ixy="0" ixz="0" iyy="2.6839e-04" iyz="0" izz="2.6839e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.884629 -1.277985 2.899696"/><geometry><sphere radius="0.007985"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.884629 -1.277985 2.899696"/><geometry><sphere radius="0.007985"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2753e-07" ixy="0" ixz="0" iyy="1.2753e-07" iyz="0" izz="1.2753e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022032" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007985" length="0.044063"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022032" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007985" length="0.044063"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022032"/><mass value="0.01000"/><inertia ixx="7.7663e-06" ixy="0" ixz="0" iyy="7.7663e-06" iyz="0" izz="7.7663e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.018796" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014693 0.014693 0.037592"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.018796" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014693 0.014693 0.037592"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.018796"/><mass value="0.01000"/><inertia ixx="1.4131e-06" ixy="0" ixz="0" iyy="1.4131e-06" iyz="0" izz="1.4131e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007985"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007985"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2753e-07" ixy="0" ixz="0" iyy="1.2753e-07" iyz="0" izz="1.2753e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.020939" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007985" length="0.041878"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020939" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007985" length="0.041878"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020939"/><mass value="0.01000"/><inertia ixx="7.0150e-06" ixy="0" ixz="0" iyy="7.0150e-06" iyz="0" izz="7.0150e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.020055" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014693 0.014693 0.040110"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.020055" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014693 0.014693 0.040110"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.020055"/><mass value="0.01000"/><inertia ixx="1.6088e-06" ixy="0" ixz="0" iyy="1.6088e-06" iyz="0" izz="1.6088e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.003692" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013415 0.013415 0.007384"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003692" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013415 0.013415 0.007384"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003692"/><mass value="0.01000"/><inertia ixx="1.7997e-07" ixy="0" ixz="0" iyy="1.7997e-07" iyz="0" izz="1.7997e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.255056 -0.900827 -0.967938"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.047142 0.028556 0.004281" rpy="0.498483 0.745404 1.707640"/>
    <axis xyz="-0.059116 0.994266 -0.089106"/>
    <limit lower="-0.23500" upper="0.23500" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.884629 -1.277985 2.899696"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.35690" upper="0.41384" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.044063" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00347" upper="1.29601" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.037592" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.034206 -0.031603 0.029788" rpy="0.560498 0.997479 -2.258931"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.36820" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.10655" upper="0.45294" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.041878" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.99985" upper="0.07836" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.040110" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04402" upper="1.49599" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-1.25391" offset="0.19227"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.007384" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
