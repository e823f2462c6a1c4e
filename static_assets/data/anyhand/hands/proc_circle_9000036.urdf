<?xml version="1.0"?>
<robot name="proc_circle_9000036">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.017529 0.020179 -0.002948" rpy="-2.064839 -1.337535 1.197911"/><geometry><box size="0.093476 0.093476 0.053782"/></geometry></visual>
    <collision><origin xyz="-0.017529 0.020179 -0.002948" rpy="-2.064839 -1.337535 1.197911"/><geometry><box size="0.093476 0.093476 0.053782"/></geometry></collision>
    <inertial><origin xyz="-0.017529 0.020179 -0.002948"/><mass value="0.30000"/><inertia ixx="2.6213e-04" ixy="0" ixz="0" iyy="2.6213e-04" iyz="0" izz="2.6213e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.003779 -0.015605 0.021190" rpy="-0.648061 0.023923 2.935578"/><geometry><cylinder radius="0.007030" length="0.053172"/></geometry></visual>
    <collision><origin xyz="-0.003779 -0.015605 0.021190" rpy="-0.648061 0.023923 2.935578"/><geometry><cylinder radius="0.007030" length="0.053172"/></geometry></collision>
    <inertial><origin xyz="-0.003779 -0.015605 0.021190"/><mass value="0.01000"/><inertia ixx="1.1309e-05" ixy="0" ixz="0" iyy="1.1309e-05" iyz="0" izz="1.1309e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.017054" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006467" length="0.034109"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.017054" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006467" length="0.034109"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.017054"/><mass value="0.01000"/><inertia ixx="4.6537e-06" ixy="0" ixz="0" iyy="4.6537e-06" iyz="0" izz="4.6537e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.005222" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005905"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.005222" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005905"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.005222"/><mass value="0.01000"/><inertia ixx="1.3947e-07" ixy="0" ixz="0" iyy="1.3947e-07" iyz="0" izz="1.3947e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.002988" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005975"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.002988" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005975"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.002988"/><mass value="0.00400"/><inertia ixx="5.7124e-08" ixy="0" ixz="0" iyy="5.7124e-08" iyz="0" izz="5.7124e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.016598 -0.000577 -0.009567" rpy="-3.109353 -1.047908 3.139144"/><geometry><cylinder radius="0.007030" length="0.038333"/></geometry></visual>
    <collision><origin xyz="-0.016598 -0.000577 -0.009567" rpy="-3.109353 -1.047908 3.139144"/><geometry><cylinder radius="0.007030" length="0.038333"/></geometry></collision>
    <inertial><origin xyz="-0.016598 -0.000577 -0.009567"/><mass value="0.01000"/><inertia ixx="5.8778e-06" ixy="0" ixz="0" iyy="5.8778e-06" iyz="0" izz="5.8778e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016798" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.012934 0.012934 0.033596"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016798" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.012934 0.012934 0.033596"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016798"/><mass value="0.01000"/><inertia ixx="1.1287e-06" ixy="0" ixz="0" iyy="1.1287e-06" iyz="0" izz="1.1287e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.012760" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007030" length="0.025520"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012760" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007030" length="0.025520"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012760"/><mass value="0.01000"/><inertia ixx="2.6050e-06" ixy="0" ixz="0" iyy="2.6050e-06" iyz="0" izz="2.6050e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.011331" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.012934 0.012934 0.022662"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011331" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.012934 0.012934 0.022662"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011331"/><mass value="0.01000"/><inertia ixx="5.1355e-07" ixy="0" ixz="0" iyy="5.1355e-07" iyz="0" izz="5.1355e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.006595" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005905" length="0.013190"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006595" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005905" length="0.013190"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006595"/><mass value="0.01000"/><inertia ixx="6.9589e-07" ixy="0" ixz="0" iyy="6.9589e-07" iyz="0" izz="6.9589e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 -0.000000 0.002988" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005975"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.002988" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005975"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.002988"/><mass value="0.00400"/><inertia ixx="5.7124e-08" ixy="0" ixz="0" iyy="5.7124e-08" iyz="0" izz="5.7124e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.126045 -0.021621 0.018601" rpy="1.528254 -0.647325 -2.021919"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.458609 -0.204943 -2.449273"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.024833 -0.022795 -0.062812" rpy="2.721176 -0.107197 -2.491296"/>
    <axis xyz="-0.978574 0.204502 -0.023921"/>
    <limit lower="-0.45989" upper="0.70070" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.007558 -0.031211 0.042379" rpy="-0.648061 0.023923 2.935578"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.55069" upper="0.44778" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.77416" offset="0.04176"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.034109" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.78843" upper="0.19580" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.76189" offset="-0.20458"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="-0.000000 -0.000000 0.010444" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.033707 -0.000258 -0.062812" rpy="0.139435 -1.043766 1.458953"/>
    <axis xyz="-0.499383 0.001223 0.866381"/>
    <limit lower="-0.49884" upper="1.11962" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.033197 -0.001154 -0.019133" rpy="-3.109353 -1.047908 3.139144"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06944" upper="0.17064" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.006584 0.033059 -0.062812" rpy="3.065800 -0.000000 2.944995"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.84800" upper="0.15832" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.025520" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.85260" upper="-0.04693" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.022662" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.09433" upper="-0.07749" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.013190" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
</robot>
