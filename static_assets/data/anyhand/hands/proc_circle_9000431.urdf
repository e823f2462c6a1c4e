<?xml version="1.0"?>
<robot name="proc_circle_9000431">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.023543" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.060480" length="0.047086"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023543" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.060480" length="0.047086"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023543"/><mass value="0.30000"/><inertia ixx="4.3893e-04" ixy="0" ixz="0" iyy="4.3893e-04" iyz="0" izz="4.3893e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.032329" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010828" length="0.064658"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.032329" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010828" length="0.064658"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.032329"/><mass value="0.01000"/><inertia ixx="1.6723e-05" ixy="0" ixz="0" iyy="1.6723e-05" iyz="0" izz="1.6723e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.021294" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009962" length="0.042588"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021294" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009962" length="0.042588"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021294"/><mass value="0.01000"/><inertia ixx="7.2549e-06" ixy="0" ixz="0" iyy="7.2549e-06" iyz="0" izz="7.2549e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.004602" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009204"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004602" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009204"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004602"/><mass value="0.00400"/><inertia ixx="1.3554e-07" ixy="0" ixz="0" iyy="1.3554e-07" iyz="0" izz="1.3554e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019901" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010828" length="0.039802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019901" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010828" length="0.039802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019901"/><mass value="0.01000"/><inertia ixx="6.3366e-06" ixy="0" ixz="0" iyy="6.3366e-06" iyz="0" izz="6.3366e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012638" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019924 0.019924 0.025275"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012638" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019924 0.019924 0.025275"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012638"/><mass value="0.01000"/><inertia ixx="6.3884e-07" ixy="0" ixz="0" iyy="6.3884e-07" iyz="0" izz="6.3884e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.010022 -0.000830 -0.004636" rpy="-2.610792 1.063950 0.673863"/><geometry><box size="0.018191 0.018191 0.022147"/></geometry></visual>
    <collision><origin xyz="-0.010022 -0.000830 -0.004636" rpy="-2.610792 1.063950 0.673863"/><geometry><box size="0.018191 0.018191 0.022147"/></geometry></collision>
    <inertial><origin xyz="-0.010022 -0.000830 -0.004636"/><mass value="0.01000"/><inertia ixx="4.9048e-07" ixy="0" ixz="0" iyy="4.9048e-07" iyz="0" izz="4.9048e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.001005 0.005659 -0.006022" rpy="-2.754885 -0.674489 0.817148"/><geometry><sphere radius="0.008324"/></geometry></visual>
    <collision><origin xyz="0.001005 0.005659 -0.006022" rpy="-2.754885 -0.674489 0.817148"/><geometry><sphere radius="0.008324"/></geometry></collision>
    <inertial><origin xyz="0.001005 0.005659 -0.006022"/><mass value="0.01000"/><inertia ixx="2.7719e-07" ixy="0" ixz="0" iyy="2.7719e-07" iyz="0" izz="2.7719e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.051085" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021656 0.021656 0.102171"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.051085" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021656 0.021656 0.102171"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.051085"/><mass value="0.01000"/><inertia ixx="1.0439e-05" ixy="0" ixz="0" iyy="1.0439e-05" iyz="0" izz="1.0439e-05"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.031135" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010828" length="0.062271"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031135" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010828" length="0.062271"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031135"/><mass value="0.01000"/><inertia ixx="1.5511e-05" ixy="0" ixz="0" iyy="1.5511e-05" iyz="0" izz="1.5511e-05"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.022813" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021656 0.021656 0.045626"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022813" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021656 0.021656 0.045626"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022813"/><mass value="0.01000"/><inertia ixx="2.0817e-06" ixy="0" ixz="0" iyy="2.0817e-06" iyz="0" izz="2.0817e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.003280 0.015263 -0.003707" rpy="-1.805476 -0.113806 0.238799"/><geometry><box size="0.019924 0.019924 0.032090"/></geometry></visual>
    <collision><origin xyz="-0.003280 0.015263 -0.003707" rpy="-1.805476 -0.113806 0.238799"/><geometry><box size="0.019924 0.019924 0.032090"/></geometry></collision>
    <inertial><origin xyz="-0.003280 0.015263 -0.003707"/><mass value="0.01000"/><inertia ixx="1.0298e-06" ixy="0" ixz="0" iyy="1.0298e-06" iyz="0" izz="1.0298e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008285" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009096" length="0.016570"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008285" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009096" length="0.016570"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008285"/><mass value="0.01000"/><inertia ixx="1.0983e-06" ixy="0" ixz="0" iyy="1.0983e-06" iyz="0" izz="1.0983e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.031282 -0.030445 0.059914" rpy="-0.131749 -0.000000 2.342621"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.34322" upper="1.31532" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.064658" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.30390" upper="0.17959" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.042588" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.014791 -0.041069 0.059914" rpy="-0.224067 -0.000000 -2.795917"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.34322" upper="1.31532" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.039802" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09436" upper="0.72357" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.025275" rpy="-2.964505 1.131524 0.469216"/>
    <axis xyz="0.379318 0.302908 -0.874279"/>
    <limit lower="0.02115" upper="0.62115" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.020044 -0.001659 -0.009271" rpy="-1.820750 0.808698 -1.193622"/>
    <axis xyz="-0.534459 -0.569522 -0.624498"/>
    <limit lower="-0.81316" upper="-0.21156" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.83600" offset="-0.24388"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.043397 -0.004710 0.059914" rpy="-0.039721 -0.000000 -1.678915"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.31532" upper="0.34322" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.019693 0.038957 0.059914" rpy="-0.241634 -0.000000 -0.468051"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.31532" upper="0.34322" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.036031 0.024642 0.059914" rpy="-0.215213 -0.000000 0.970946"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.34322" upper="1.31532" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.045626" rpy="1.809054 0.205846 0.166586"/>
    <axis xyz="-0.965337 -0.235006 -0.113561"/>
    <limit lower="-0.86045" upper="0.06942" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.006559 0.030526 -0.007414" rpy="-1.805476 -0.113806 0.238799"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.73486" upper="0.01520" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_tip"/>
    <origin xyz="0.000000 -0.000000 0.016570" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
