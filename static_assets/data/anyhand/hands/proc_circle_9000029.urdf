<?xml version="1.0"?>
<robot name="proc_circle_9000029">
  <link name="post">
    <visual><origin xyz="0.006240 0.021286 -0.027730" rpy="-2.566837 -0.375320 0.229866"/><geometry><cylinder radius="0.016054" length="0.071021"/></geometry></visual>
    <collision><origin xyz="0.006240 0.021286 -0.027730" rpy="-2.566837 -0.375320 0.229866"/><geometry><cylinder radius="0.016054" length="0.071021"/></geometry></collision>
    <inertial><origin xyz="0.006240 0.021286 -0.027730"/><mass value="0.50000"/><inertia ixx="1.0088e-03" ixy="0" ixz="0" iyy="1.0088e-03" iyz="0" izz="1.0088e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.002023 -0.010211 -0.003689" rpy="2.121438 0.878456 0.637087"/><geometry><box size="0.109200 0.109200 0.022088"/></geometry></visual>
    <collision><origin xyz="0.002023 -0.010211 -0.003689" rpy="2.121438 0.878456 0.637087"/><geometry><box size="0.109200 0.109200 0.022088"/></geometry></collision>
    <inertial><origin xyz="0.002023 -0.010211 -0.003689"/><mass value="0.30000"/><inertia ixx="3.5774e-04" ixy="0" ixz="0" iyy="3.5774e-04" iyz="0" izz="3.5774e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007603"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007603"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1560e-07" ixy="0" ixz="0" iyy="1.1560e-07" iyz="0" izz="1.1560e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022097" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015205 0.015205 0.044195"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022097" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015205 0.015205 0.044195"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022097"/><mass value="0.01000"/><inertia ixx="1.9532e-06" ixy="0" ixz="0" iyy="1.9532e-06" iyz="0" izz="1.9532e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017427" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006994" length="0.034855"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017427" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006994" length="0.034855"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017427"/><mass value="0.01000"/><inertia ixx="4.8594e-06" ixy="0" ixz="0" iyy="4.8594e-06" iyz="0" izz="4.8594e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007603"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007603"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1560e-07" ixy="0" ixz="0" iyy="1.1560e-07" iyz="0" izz="1.1560e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.029192 0.008628 0.017838" rpy="0.730764 -0.824476 -1.171877"/><geometry><cylinder radius="0.007603" length="0.070563"/></geometry></visual>
    <collision><origin xyz="-0.029192 0.008628 0.017838" rpy="0.730764 -0.824476 -1.171877"/><geometry><cylinder radius="0.007603" length="0.070563"/></geometry></collision>
    <inertial><origin xyz="-0.029192 0.008628 0.017838"/><mass value="0.01000"/><inertia ixx="1.9917e-05" ixy="0" ixz="0" iyy="1.9917e-05" iyz="0" izz="1.9917e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.335544 -0.402418 2.895513"/><geometry><sphere radius="0.007603"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.335544 -0.402418 2.895513"/><geometry><sphere radius="0.007603"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1560e-07" ixy="0" ixz="0" iyy="1.1560e-07" iyz="0" izz="1.1560e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.047507" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007603" length="0.095015"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.047507" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007603" length="0.095015"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.047507"/><mass value="0.01000"/><inertia ixx="3.6111e-05" ixy="0" ixz="0" iyy="3.6111e-05" iyz="0" izz="3.6111e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000351 -0.001199 0.001562" rpy="-2.593344 -0.095332 3.032397"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.006941 -0.015179 -0.049056" rpy="-2.154814 0.088836 -2.977578"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.22233" upper="0.22233" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.22476" upper="0.25103" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.044195" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.43982" upper="1.55124" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.28139" offset="-0.06816"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.037703 -0.032225 0.015003" rpy="1.962913 0.784292 0.556965"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.22233" upper="0.22233" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.450523 0.974450 1.082003"/>
    <axis xyz="0.263716 -0.625632 0.734192"/>
    <limit lower="-0.25103" upper="1.22476" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.058384 0.017256 0.035676" rpy="0.730764 -0.824476 -1.171877"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.033176 -0.039672 -0.003253" rpy="0.215201 0.756128 2.656175"/>
    <axis xyz="-0.087214 0.765875 -0.637047"/>
    <limit lower="-0.22233" upper="0.22233" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.335544 -0.402418 2.895513"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.25103" upper="1.22476" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.095015" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
</robot>
