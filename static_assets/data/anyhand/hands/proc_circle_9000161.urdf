<?xml version="1.0"?>
<robot name="proc_circle_9000161">
  <link name="palm">
    <visual><origin xyz="-0.006240 -0.000504 -0.011001" rpy="2.894672 0.459401 -0.436373"/><geometry><cylinder radius="0.059456" length="0.025315"/></geometry></visual>
    <collision><origin xyz="-0.006240 -0.000504 -0.011001" rpy="2.894672 0.459401 -0.436373"/><geometry><cylinder radius="0.059456" length="0.025315"/></geometry></collision>
    <inertial><origin xyz="-0.006240 -0.000504 -0.011001"/><mass value="0.30000"/><inertia ixx="4.2420e-04" ixy="0" ixz="0" iyy="4.2420e-04" iyz="0" izz="4.2420e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.021834" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021949 0.021949 0.043668"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.021834" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021949 0.021949 0.043668"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.021834"/><mass value="0.01000"/><inertia ixx="1.9069e-06" ixy="0" ixz="0" iyy="1.9069e-06" iyz="0" izz="1.9069e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.008569 0.008996 -0.011492" rpy="2.390628 0.379529 -2.002673"/><geometry><box size="0.020193 0.020193 0.033848"/></geometry></visual>
    <collision><origin xyz="-0.008569 0.008996 -0.011492" rpy="2.390628 0.379529 -2.002673"/><geometry><box size="0.020193 0.020193 0.033848"/></geometry></collision>
    <inertial><origin xyz="-0.008569 0.008996 -0.011492"/><mass value="0.01000"/><inertia ixx="1.1457e-06" ixy="0" ixz="0" iyy="1.1457e-06" iyz="0" izz="1.1457e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.023468" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010975" length="0.046937"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023468" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010975" length="0.046937"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023468"/><mass value="0.01000"/><inertia ixx="8.8122e-06" ixy="0" ixz="0" iyy="8.8122e-06" iyz="0" izz="8.8122e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000281 -0.009445 0.002320" rpy="1.292077 0.522318 -0.171543"/><geometry><sphere radius="0.010097"/></geometry></visual>
    <collision><origin xyz="-0.000281 -0.009445 0.002320" rpy="1.292077 0.522318 -0.171543"/><geometry><sphere radius="0.010097"/></geometry></collision>
    <inertial><origin xyz="-0.000281 -0.009445 0.002320"/><mass value="0.01000"/><inertia ixx="4.0777e-07" ixy="0" ixz="0" iyy="4.0777e-07" iyz="0" izz="4.0777e-07"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.471756 0.220869 1.245729"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.042158 0.005228 -0.038289" rpy="3.098170 -0.000000 -1.694179"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.043668" rpy="2.477382 0.530921 -2.038518"/>
    <axis xyz="0.388790 0.843555 0.370483"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.017138 0.017993 -0.022983" rpy="2.390628 0.379529 -2.002673"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.041032 0.011003 -0.038289" rpy="3.069921 -0.000000 1.832795"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.046937" rpy="-1.329934 0.028877 0.546592"/>
    <axis xyz="0.853945 -0.147942 -0.498890"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
</robot>
