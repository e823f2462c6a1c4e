<?xml version="1.0"?>
<robot name="proc_circle_9000519">
  <link name="post">
    <visual><origin xyz="-0.051280 -0.110419 0.021337" rpy="-1.341582 0.707862 2.857371"/><geometry><cylinder radius="0.021052" length="0.247203"/></geometry></visual>
    <collision><origin xyz="-0.051280 -0.110419 0.021337" rpy="-1.341582 0.707862 2.857371"/><geometry><cylinder radius="0.021052" length="0.247203"/></geometry></collision>
    <inertial><origin xyz="-0.051280 -0.110419 0.021337"/><mass value="0.50000"/><inertia ixx="1.2222e-02" ixy="0" ixz="0" iyy="1.2222e-02" iyz="0" izz="1.2222e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.016660" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.111691 0.111691 0.033320"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016660" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.111691 0.111691 0.033320"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016660"/><mass value="0.30000"/><inertia ixx="3.7425e-04" ixy="0" ixz="0" iyy="3.7425e-04" iyz="0" izz="3.7425e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007625"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007625"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1627e-07" ixy="0" ixz="0" iyy="1.1627e-07" iyz="0" izz="1.1627e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.014859" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015249 0.015249 0.029719"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014859" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015249 0.015249 0.029719"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014859"/><mass value="0.01000"/><inertia ixx="8.8322e-07" ixy="0" ixz="0" iyy="8.8322e-07" iyz="0" izz="8.8322e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.014270" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007015" length="0.028539"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014270" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007015" length="0.028539"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014270"/><mass value="0.01000"/><inertia ixx="3.2579e-06" ixy="0" ixz="0" iyy="3.2579e-06" iyz="0" izz="3.2579e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.005008" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.012809 0.012809 0.010016"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005008" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.012809 0.012809 0.010016"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005008"/><mass value="0.01000"/><inertia ixx="1.6408e-07" ixy="0" ixz="0" iyy="1.6408e-07" iyz="0" izz="1.6408e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000133 -0.000806 0.004307" rpy="0.152098 0.110124 -0.458302"/><geometry><sphere radius="0.005795"/></geometry></visual>
    <collision><origin xyz="0.000133 -0.000806 0.004307" rpy="0.152098 0.110124 -0.458302"/><geometry><sphere radius="0.005795"/></geometry></collision>
    <inertial><origin xyz="0.000133 -0.000806 0.004307"/><mass value="0.01000"/><inertia ixx="1.3431e-07" ixy="0" ixz="0" iyy="1.3431e-07" iyz="0" izz="1.3431e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007625"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007625"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1627e-07" ixy="0" ixz="0" iyy="1.1627e-07" iyz="0" izz="1.1627e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.025641" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015249 0.015249 0.051283"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025641" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015249 0.015249 0.051283"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025641"/><mass value="0.01000"/><inertia ixx="2.6299e-06" ixy="0" ixz="0" iyy="2.6299e-06" iyz="0" izz="2.6299e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.003926 -0.008864 0.008842" rpy="0.413964 -0.743573 0.578125"/><geometry><sphere radius="0.013121"/></geometry></visual>
    <collision><origin xyz="-0.003926 -0.008864 0.008842" rpy="0.413964 -0.743573 0.578125"/><geometry><sphere radius="0.013121"/></geometry></collision>
    <inertial><origin xyz="-0.003926 -0.008864 0.008842"/><mass value="0.01000"/><inertia ixx="6.8866e-07" ixy="0" ixz="0" iyy="6.8866e-07" iyz="0" izz="6.8866e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007625"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007625"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1627e-07" ixy="0" ixz="0" iyy="1.1627e-07" iyz="0" izz="1.1627e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.028603" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015249 0.015249 0.057206"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.028603" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015249 0.015249 0.057206"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.028603"/><mass value="0.01000"/><inertia ixx="3.2725e-06" ixy="0" ixz="0" iyy="3.2725e-06" iyz="0" izz="3.2725e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.013958" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014029 0.014029 0.027916"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013958" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014029 0.014029 0.027916"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013958"/><mass value="0.01000"/><inertia ixx="7.7931e-07" ixy="0" ixz="0" iyy="7.7931e-07" iyz="0" izz="7.7931e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007625"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007625"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1627e-07" ixy="0" ixz="0" iyy="1.1627e-07" iyz="0" izz="1.1627e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022341" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007625" length="0.044682"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022341" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007625" length="0.044682"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022341"/><mass value="0.01000"/><inertia ixx="7.9860e-06" ixy="0" ixz="0" iyy="7.9860e-06" iyz="0" izz="7.9860e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.010894" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007015" length="0.021788"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010894" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007015" length="0.021788"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010894"/><mass value="0.01000"/><inertia ixx="1.8988e-06" ixy="0" ixz="0" iyy="1.8988e-06" iyz="0" izz="1.8988e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.004707" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006405"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004707" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006405"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004707"/><mass value="0.01000"/><inertia ixx="1.6408e-07" ixy="0" ixz="0" iyy="1.6408e-07" iyz="0" izz="1.6408e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.341582 0.707862 2.857371"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.041811 -0.005867 0.042945" rpy="-0.072675 -0.000000 1.710219"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.24188" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16963" upper="0.50958" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.029719" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78928" upper="0.03891" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.028539" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02884" upper="0.71390" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.010016" rpy="-0.185079 -0.030394 0.469522"/>
    <axis xyz="0.891373 -0.439746 -0.109902"/>
    <limit lower="0.06570" upper="0.70618" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.72769" offset="0.13669"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000266 -0.001613 0.008614" rpy="-3.056734 0.373746 -3.005798"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.014846 -0.039525 0.042945" rpy="-0.267259 -0.000000 -2.782277"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.31266" upper="0.31266" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.30463" upper="0.48909" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.051283" rpy="-0.786623 0.303878 -0.868416"/>
    <axis xyz="0.616437 0.402220 0.676922"/>
    <limit lower="-0.45437" upper="1.72539" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.15947" offset="0.16272"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.007852 -0.017728 0.017684" rpy="-1.923407 -0.277288 0.414524"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.040702 0.011224 0.042945" rpy="-0.251077 -0.000000 -1.301732"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.34876" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.16460" upper="0.15106" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.057206" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.04423" upper="1.19769" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.80070" offset="0.21519"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.027916" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.013741 0.039922 0.042945" rpy="-0.014718 -0.000000 0.331493"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.47106" upper="0.47106" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.35972" upper="0.38870" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 -0.000000 0.044682" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.19818" upper="0.98453" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.021788" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.14886" upper="1.02973" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="0.91196" offset="0.08188"/>
  </joint>
</robot>
