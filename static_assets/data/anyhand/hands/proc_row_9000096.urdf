<?xml version="1.0"?>
<robot name="proc_row_9000096">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.031970" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.095702 0.018932 0.063940"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031970" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.095702 0.018932 0.063940"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031970"/><mass value="0.30000"/><inertia ixx="2.7476e-04" ixy="0" ixz="0" iyy="2.7476e-04" iyz="0" izz="2.7476e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006622"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006622"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.7693e-08" ixy="0" ixz="0" iyy="8.7693e-08" iyz="0" izz="8.7693e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.001990 -0.003158 -0.018527" rpy="-2.945945 0.035657 2.401438"/><geometry><box size="0.013243 0.013243 0.037798"/></geometry></visual>
    <collision><origin xyz="-0.001990 -0.003158 -0.018527" rpy="-2.945945 0.035657 2.401438"/><geometry><box size="0.013243 0.013243 0.037798"/></geometry></collision>
    <inertial><origin xyz="-0.001990 -0.003158 -0.018527"/><mass value="0.01000"/><inertia ixx="1.4287e-06" ixy="0" ixz="0" iyy="1.4287e-06" iyz="0" izz="1.4287e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015841" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006092" length="0.031682"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015841" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006092" length="0.031682"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015841"/><mass value="0.01000"/><inertia ixx="4.0149e-06" ixy="0" ixz="0" iyy="4.0149e-06" iyz="0" izz="4.0149e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.009528" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009528"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009528" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009528"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009528"/><mass value="0.01000"/><inertia ixx="3.6315e-07" ixy="0" ixz="0" iyy="3.6315e-07" iyz="0" izz="3.6315e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.002814" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005628"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002814" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005628"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002814"/><mass value="0.00400"/><inertia ixx="5.0686e-08" ixy="0" ixz="0" iyy="5.0686e-08" iyz="0" izz="5.0686e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.019872 0.025635 -0.037049" rpy="-2.425192 -0.068541 0.737917"/><geometry><cylinder radius="0.006020" length="0.098481"/></geometry></visual>
    <collision><origin xyz="-0.019872 0.025635 -0.037049" rpy="-2.425192 -0.068541 0.737917"/><geometry><cylinder radius="0.006020" length="0.098481"/></geometry></collision>
    <inertial><origin xyz="-0.019872 0.025635 -0.037049"/><mass value="0.01000"/><inertia ixx="3.8794e-05" ixy="0" ixz="0" iyy="3.8794e-05" iyz="0" izz="3.8794e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.004397 -0.002672 0.008600" rpy="-0.495280 -0.222496 1.729045"/><geometry><box size="0.012039 0.012039 0.020044"/></geometry></visual>
    <collision><origin xyz="-0.004397 -0.002672 0.008600" rpy="-0.495280 -0.222496 1.729045"/><geometry><box size="0.012039 0.012039 0.020044"/></geometry></collision>
    <inertial><origin xyz="-0.004397 -0.002672 0.008600"/><mass value="0.01000"/><inertia ixx="4.0176e-07" ixy="0" ixz="0" iyy="4.0176e-07" iyz="0" izz="4.0176e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.009326" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005538" length="0.018651"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009326" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005538" length="0.018651"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009326"/><mass value="0.01000"/><inertia ixx="1.3915e-06" ixy="0" ixz="0" iyy="1.3915e-06" iyz="0" izz="1.3915e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007087" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010113 0.010113 0.014175"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007087" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010113 0.010113 0.014175"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007087"/><mass value="0.01000"/><inertia ixx="2.0092e-07" ixy="0" ixz="0" iyy="2.0092e-07" iyz="0" izz="2.0092e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.003702" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.004575"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003702" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.004575"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003702"/><mass value="0.01000"/><inertia ixx="8.3721e-08" ixy="0" ixz="0" iyy="8.3721e-08" iyz="0" izz="8.3721e-08"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.002558" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005117"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002558" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005117"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002558"/><mass value="0.00400"/><inertia ixx="4.1890e-08" ixy="0" ixz="0" iyy="4.1890e-08" iyz="0" izz="4.1890e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.028205 -0.086052 0.024167" rpy="-1.959833 -0.441005 0.576630"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.043344 -0.024710 0.021583" rpy="-1.570796 -0.000000 2.294579"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.74888" upper="0.74888" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.972734 0.105481 2.406873"/>
    <axis xyz="-0.737895 0.673974 -0.035649"/>
    <limit lower="-0.17611" upper="1.11228" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.003980 -0.006317 -0.037054" rpy="-2.945945 0.035657 2.401438"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82152" upper="-0.00347" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.031682" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93053" upper="0.07962" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="-0.000000 0.000000 0.019056" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.034048 -0.001282 0.071960" rpy="2.468171 0.326351 0.607443"/>
    <axis xyz="-0.738134 -0.671168 -0.068487"/>
    <limit lower="-1.62098" upper="0.19577" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.039743 0.051270 -0.074098" rpy="-1.094861 -0.109270 -2.003773"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.034048 -0.004466 0.071960" rpy="-0.169485 0.471135 -1.683811"/>
    <axis xyz="0.153705 -0.963163 -0.220664"/>
    <limit lower="-0.66912" upper="0.00061" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.008794 -0.005344 0.017201" rpy="-0.495280 -0.222496 1.729045"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07517" upper="0.52483" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.018651" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83625" upper="-0.07074" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.014175" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04915" upper="0.81058" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.007404" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
