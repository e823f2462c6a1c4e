<?xml version="1.0"?>
<robot name="proc_row_9000396">
  <link name="palm">
    <visual><origin xyz="-0.026011 -0.026482 -0.032674" rpy="-2.361194 0.377034 2.009147"/><geometry><box size="0.081995 0.016950 0.098904"/></geometry></visual>
    <collision><origin xyz="-0.026011 -0.026482 -0.032674" rpy="-2.361194 0.377034 2.009147"/><geometry><box size="0.081995 0.016950 0.098904"/></geometry></collision>
    <inertial><origin xyz="-0.026011 -0.026482 -0.032674"/><mass value="0.30000"/><inertia ixx="2.9346e-04" ixy="0" ixz="0" iyy="2.9346e-04" iyz="0" izz="2.9346e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.009009 0.015549 -0.007393" rpy="2.043679 0.582056 -2.342296"/><geometry><cylinder radius="0.010968" length="0.038864"/></geometry></visual>
    <collision><origin xyz="-0.009009 0.015549 -0.007393" rpy="2.043679 0.582056 -2.342296"/><geometry><cylinder radius="0.010968" length="0.038864"/></geometry></collision>
    <inertial><origin xyz="-0.009009 0.015549 -0.007393"/><mass value="0.01000"/><inertia ixx="6.0415e-06" ixy="0" ixz="0" iyy="6.0415e-06" iyz="0" izz="6.0415e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012400" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020181 0.020181 0.024799"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012400" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020181 0.020181 0.024799"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012400"/><mass value="0.01000"/><inertia ixx="6.1500e-07" ixy="0" ixz="0" iyy="6.1500e-07" iyz="0" izz="6.1500e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.010203 -0.004923 0.003019" rpy="-0.222815 1.303563 -2.922776"/><geometry><box size="0.018426 0.018426 0.023448"/></geometry></visual>
    <collision><origin xyz="-0.010203 -0.004923 0.003019" rpy="-0.222815 1.303563 -2.922776"/><geometry><box size="0.018426 0.018426 0.023448"/></geometry></collision>
    <inertial><origin xyz="-0.010203 -0.004923 0.003019"/><mass value="0.01000"/><inertia ixx="5.4983e-07" ixy="0" ixz="0" iyy="5.4983e-07" iyz="0" izz="5.4983e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009971"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009971"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9883e-07" ixy="0" ixz="0" iyy="1.9883e-07" iyz="0" izz="1.9883e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.006963 0.000599 -0.007117" rpy="3.115895 -0.775955 3.092425"/><geometry><box size="0.019942 0.019942 0.019949"/></geometry></visual>
    <collision><origin xyz="-0.006963 0.000599 -0.007117" rpy="3.115895 -0.775955 3.092425"/><geometry><box size="0.019942 0.019942 0.019949"/></geometry></collision>
    <inertial><origin xyz="-0.006963 0.000599 -0.007117"/><mass value="0.01000"/><inertia ixx="3.9796e-07" ixy="0" ixz="0" iyy="3.9796e-07" iyz="0" izz="3.9796e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.007523" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009173" length="0.015046"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007523" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009173" length="0.015046"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007523"/><mass value="0.01000"/><inertia ixx="9.0554e-07" ixy="0" ixz="0" iyy="9.0554e-07" iyz="0" izz="9.0554e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.006757" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008375" length="0.013514"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006757" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008375" length="0.013514"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006757"/><mass value="0.01000"/><inertia ixx="7.3049e-07" ixy="0" ixz="0" iyy="7.3049e-07" iyz="0" izz="7.3049e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.006450" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007578"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006450" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007578"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006450"/><mass value="0.01000"/><inertia ixx="2.2969e-07" ixy="0" ixz="0" iyy="2.2969e-07" iyz="0" izz="2.2969e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009971"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009971"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9883e-07" ixy="0" ixz="0" iyy="1.9883e-07" iyz="0" izz="1.9883e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.023944" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019942 0.019942 0.047888"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023944" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019942 0.019942 0.047888"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023944"/><mass value="0.01000"/><inertia ixx="2.2932e-06" ixy="0" ixz="0" iyy="2.2932e-06" iyz="0" izz="2.2932e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.021411" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018346 0.018346 0.042821"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021411" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018346 0.018346 0.042821"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021411"/><mass value="0.01000"/><inertia ixx="1.8337e-06" ixy="0" ixz="0" iyy="1.8337e-06" iyz="0" izz="1.8337e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.020538 -0.042587 0.017740" rpy="1.212150 0.878495 2.703684"/>
    <axis xyz="-0.582405 -0.598823 -0.549742"/>
    <limit lower="0.08619" upper="0.84903" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.018018 0.031098 -0.014786" rpy="2.043679 0.582056 -2.342296"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94176" upper="0.19042" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.024799" rpy="-1.020636 1.055737 2.121508"/>
    <axis xyz="0.257767 0.057322 0.964505"/>
    <limit lower="-1.03778" upper="0.02164" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.020406 -0.009846 0.006039" rpy="-0.222815 1.303563 -2.922776"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.047559 -0.079749 -0.065310" rpy="-2.368032 0.358999 1.990141"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.23949" upper="0.23949" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.057594 0.772682 3.047736"/>
    <axis xyz="0.712890 -0.035080 -0.700398"/>
    <limit lower="-0.65401" upper="0.12626" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.013926 0.001198 -0.014234" rpy="3.115895 -0.775955 3.092425"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67909" upper="-0.07909" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.015046" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87636" upper="0.02448" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.013514" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86054" upper="0.13423" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.012901" rpy="-0.915927 0.584818 -0.773363"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.069638 -0.039051 -0.080719" rpy="-2.348147 0.408431 2.043230"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.22684" upper="0.22684" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14025" upper="0.02419" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.047888" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99710" upper="-0.07802" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.70342" offset="-0.14503"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.042821" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
