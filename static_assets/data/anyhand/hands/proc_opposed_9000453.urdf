<?xml version="1.0"?>
<robot name="proc_opposed_9000453">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.010723 -0.006219 0.009987" rpy="0.379465 -0.829236 2.120280"/><geometry><box size="0.072097 0.076138 0.031836"/></geometry></visual>
    <collision><origin xyz="0.010723 -0.006219 0.009987" rpy="0.379465 -0.829236 2.120280"/><geometry><box size="0.072097 0.076138 0.031836"/></geometry></collision>
    <inertial><origin xyz="0.010723 -0.006219 0.009987"/><mass value="0.30000"/><inertia ixx="1.7391e-04" ixy="0" ixz="0" iyy="1.7391e-04" iyz="0" izz="1.7391e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.024398" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017138 0.017138 0.048796"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024398" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017138 0.017138 0.048796"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024398"/><mass value="0.01000"/><inertia ixx="2.3810e-06" ixy="0" ixz="0" iyy="2.3810e-06" iyz="0" izz="2.3810e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.018568" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015767 0.015767 0.037136"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018568" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015767 0.015767 0.037136"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018568"/><mass value="0.01000"/><inertia ixx="1.3791e-06" ixy="0" ixz="0" iyy="1.3791e-06" iyz="0" izz="1.3791e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.028267" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008569" length="0.056535"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028267" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008569" length="0.056535"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028267"/><mass value="0.01000"/><inertia ixx="1.2785e-05" ixy="0" ixz="0" iyy="1.2785e-05" iyz="0" izz="1.2785e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.020214" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015767 0.015767 0.040427"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.020214" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015767 0.015767 0.040427"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.020214"/><mass value="0.01000"/><inertia ixx="1.6344e-06" ixy="0" ixz="0" iyy="1.6344e-06" iyz="0" izz="1.6344e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003642" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007284"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003642" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007284"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003642"/><mass value="0.00400"/><inertia ixx="8.4884e-08" ixy="0" ixz="0" iyy="8.4884e-08" iyz="0" izz="8.4884e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.040499 -0.075787 0.010874" rpy="-2.147295 0.065176 -2.987595"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.275753 0.252885 0.835497"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.025500 0.000000 -0.042405" rpy="2.948497 -0.000000 -1.570796"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.048796" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.037136" rpy="0.546603 0.256349 -0.290443"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.025500 0.000000 -0.042405" rpy="2.951528 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27422" upper="0.15710" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.056535" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02732" upper="1.12751" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.040427" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
