<?xml version="1.0"?>
<robot name="proc_circle_9000534">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010538" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.103023 0.103023 0.021076"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010538" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.103023 0.103023 0.021076"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010538"/><mass value="0.30000"/><inertia ixx="3.1841e-04" ixy="0" ixz="0" iyy="3.1841e-04" iyz="0" izz="3.1841e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023063" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016148 0.016148 0.046126"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023063" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016148 0.016148 0.046126"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023063"/><mass value="0.01000"/><inertia ixx="2.1276e-06" ixy="0" ixz="0" iyy="2.1276e-06" iyz="0" izz="2.1276e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.017795" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014856 0.014856 0.035591"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.017795" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014856 0.014856 0.035591"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.017795"/><mass value="0.01000"/><inertia ixx="1.2667e-06" ixy="0" ixz="0" iyy="1.2667e-06" iyz="0" izz="1.2667e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.050474" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016148 0.016148 0.100947"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.050474" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016148 0.016148 0.100947"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.050474"/><mass value="0.01000"/><inertia ixx="1.0190e-05" ixy="0" ixz="0" iyy="1.0190e-05" iyz="0" izz="1.0190e-05"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.022160" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016148 0.016148 0.044319"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022160" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016148 0.016148 0.044319"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022160"/><mass value="0.01000"/><inertia ixx="1.9642e-06" ixy="0" ixz="0" iyy="1.9642e-06" iyz="0" izz="1.9642e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.013537 -0.016305 -0.003003" rpy="1.717194 0.277781 0.733320"/><geometry><box size="0.014856 0.014856 0.042809"/></geometry></visual>
    <collision><origin xyz="0.013537 -0.016305 -0.003003" rpy="1.717194 0.277781 0.733320"/><geometry><box size="0.014856 0.014856 0.042809"/></geometry></collision>
    <inertial><origin xyz="0.013537 -0.016305 -0.003003"/><mass value="0.01000"/><inertia ixx="1.8326e-06" ixy="0" ixz="0" iyy="1.8326e-06" iyz="0" izz="1.8326e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.002599 0.000681 -0.002135" rpy="2.623093 -0.772267 -2.712274"/><geometry><sphere radius="0.006863"/></geometry></visual>
    <collision><origin xyz="-0.002599 0.000681 -0.002135" rpy="2.623093 -0.772267 -2.712274"/><geometry><sphere radius="0.006863"/></geometry></collision>
    <inertial><origin xyz="-0.002599 0.000681 -0.002135"/><mass value="0.00400"/><inertia ixx="7.5355e-08" ixy="0" ixz="0" iyy="7.5355e-08" iyz="0" izz="7.5355e-08"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.017898 -0.032883 -0.031149" rpy="3.119212 0.000000 -0.498446"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.13740" upper="0.24609" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.046126" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04792" upper="1.31452" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 -0.000000 0.035591" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.014338 0.034584 -0.031149" rpy="2.964091 -0.000000 -2.748583"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04940" upper="0.43324" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.037408 0.001494 -0.031149" rpy="3.033065 -0.000000 1.610700"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.23110" upper="1.36291" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.044319" rpy="-1.752908 -0.684725 0.396576"/>
    <axis xyz="0.714476 0.643682 -0.274222"/>
    <limit lower="-0.02198" upper="1.58810" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.027075 -0.032611 -0.006005" rpy="1.327696 -0.242380 2.982041"/>
  </joint>
</robot>
