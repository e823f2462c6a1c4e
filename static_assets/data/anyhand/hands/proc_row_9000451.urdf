<?xml version="1.0"?>
<robot name="proc_row_9000451">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.022486 -0.014550 -0.041559" rpy="-2.980991 0.551915 2.866942"/><geometry><box size="0.076394 0.023043 0.098883"/></geometry></visual>
    <collision><origin xyz="0.022486 -0.014550 -0.041559" rpy="-2.980991 0.551915 2.866942"/><geometry><box size="0.076394 0.023043 0.098883"/></geometry></collision>
    <inertial><origin xyz="0.022486 -0.014550 -0.041559"/><mass value="0.30000"/><inertia ixx="2.9333e-04" ixy="0" ixz="0" iyy="2.9333e-04" iyz="0" izz="2.9333e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.004097 -0.005676 -0.000053" rpy="1.578789 -0.297018 -0.627520"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.004097 -0.005676 -0.000053" rpy="1.578789 -0.297018 -0.627520"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.004097 -0.005676 -0.000053"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010529"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010529"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.2173e-07" ixy="0" ixz="0" iyy="2.2173e-07" iyz="0" izz="2.2173e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.030553" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021059 0.021059 0.061106"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030553" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021059 0.021059 0.061106"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030553"/><mass value="0.01000"/><inertia ixx="3.7339e-06" ixy="0" ixz="0" iyy="3.7339e-06" iyz="0" izz="3.7339e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.012008 -0.005401 0.002832" rpy="1.354119 0.209666 1.102366"/><geometry><sphere radius="0.013467"/></geometry></visual>
    <collision><origin xyz="0.012008 -0.005401 0.002832" rpy="1.354119 0.209666 1.102366"/><geometry><sphere radius="0.013467"/></geometry></collision>
    <inertial><origin xyz="0.012008 -0.005401 0.002832"/><mass value="0.01000"/><inertia ixx="7.2549e-07" ixy="0" ixz="0" iyy="7.2549e-07" iyz="0" izz="7.2549e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.012516 -0.006343 0.007968" rpy="1.038969 -0.229686 -0.968607"/><geometry><cylinder radius="0.009572" length="0.032272"/></geometry></visual>
    <collision><origin xyz="-0.012516 -0.006343 0.007968" rpy="1.038969 -0.229686 -0.968607"/><geometry><cylinder radius="0.009572" length="0.032272"/></geometry></collision>
    <inertial><origin xyz="-0.012516 -0.006343 0.007968"/><mass value="0.01000"/><inertia ixx="4.1660e-06" ixy="0" ixz="0" iyy="4.1660e-06" iyz="0" izz="4.1660e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013238" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017613 0.017613 0.026475"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013238" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017613 0.017613 0.026475"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013238"/><mass value="0.01000"/><inertia ixx="7.0093e-07" ixy="0" ixz="0" iyy="7.0093e-07" iyz="0" izz="7.0093e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008105" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008041" length="0.016211"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008105" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008041" length="0.016211"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008105"/><mass value="0.01000"/><inertia ixx="1.0511e-06" ixy="0" ixz="0" iyy="1.0511e-06" iyz="0" izz="1.0511e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004068" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008136"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004068" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008136"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004068"/><mass value="0.00400"/><inertia ixx="1.0592e-07" ixy="0" ixz="0" iyy="1.0592e-07" iyz="0" izz="1.0592e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.079294 -0.043090 -0.032463" rpy="-2.179411 -1.077715 -1.398879"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.017506 0.001955 -0.026504" rpy="0.695652 0.557696 -2.603181"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="0.003369 0.052883 -0.010366" rpy="1.682936 0.275729 2.933583"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.64906" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00054" upper="1.31510" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.061106" rpy="-1.087837 -1.100902 -0.222812"/>
    <axis xyz="-0.441599 -0.872738 0.208134"/>
    <limit lower="-1.20693" upper="-0.04103" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.027404 -0.002435 -0.077147" rpy="2.970796 -1.173465 -1.570986"/>
    <axis xyz="0.551572 -0.802455 0.227671"/>
    <limit lower="-0.08427" upper="1.07064" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.025033 -0.012685 0.015936" rpy="1.038969 -0.229686 -0.968607"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15838" upper="0.87215" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.026475" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.27602" upper="0.72371" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.87307" offset="-0.08774"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.016211" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
