<?xml version="1.0"?>
<robot name="proc_opposed_9000404">
  <link name="post">
    <visual><origin xyz="-0.012949 0.050114 -0.033497" rpy="2.896594 0.976374 -1.611040"/><geometry><cylinder radius="0.013413" length="0.123306"/></geometry></visual>
    <collision><origin xyz="-0.012949 0.050114 -0.033497" rpy="2.896594 0.976374 -1.611040"/><geometry><cylinder radius="0.013413" length="0.123306"/></geometry></collision>
    <inertial><origin xyz="-0.012949 0.050114 -0.033497"/><mass value="0.50000"/><inertia ixx="3.0409e-03" ixy="0" ixz="0" iyy="3.0409e-03" iyz="0" izz="3.0409e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014897" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.049816 0.071977 0.029794"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014897" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.049816 0.071977 0.029794"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014897"/><mass value="0.30000"/><inertia ixx="1.5542e-04" ixy="0" ixz="0" iyy="1.5542e-04" iyz="0" izz="1.5542e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010763"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010763"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.3168e-07" ixy="0" ixz="0" iyy="2.3168e-07" iyz="0" izz="2.3168e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.023330" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010763" length="0.046660"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023330" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010763" length="0.046660"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023330"/><mass value="0.01000"/><inertia ixx="8.7087e-06" ixy="0" ixz="0" iyy="8.7087e-06" iyz="0" izz="8.7087e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.002064 0.017808 0.006559" rpy="1.198476 -0.334659 -3.129389"/><geometry><box size="0.019804 0.019804 0.038178"/></geometry></visual>
    <collision><origin xyz="0.002064 0.017808 0.006559" rpy="1.198476 -0.334659 -3.129389"/><geometry><box size="0.019804 0.019804 0.038178"/></geometry></collision>
    <inertial><origin xyz="0.002064 0.017808 0.006559"/><mass value="0.01000"/><inertia ixx="1.4575e-06" ixy="0" ixz="0" iyy="1.4575e-06" iyz="0" izz="1.4575e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010763"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010763"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3168e-07" ixy="0" ixz="0" iyy="2.3168e-07" iyz="0" izz="2.3168e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.028790" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010763" length="0.057580"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028790" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010763" length="0.057580"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028790"/><mass value="0.01000"/><inertia ixx="1.3262e-05" ixy="0" ixz="0" iyy="1.3262e-05" iyz="0" izz="1.3262e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.006197" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009902" length="0.012394"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006197" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009902" length="0.012394"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006197"/><mass value="0.01000"/><inertia ixx="6.1442e-07" ixy="0" ixz="0" iyy="6.1442e-07" iyz="0" izz="6.1442e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="2.060368 0.226579 -0.433243"/><geometry><sphere radius="0.010763"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="2.060368 0.226579 -0.433243"/><geometry><sphere radius="0.010763"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3168e-07" ixy="0" ixz="0" iyy="2.3168e-07" iyz="0" izz="2.3168e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.050708" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021526 0.021526 0.101417"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050708" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021526 0.021526 0.101417"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050708"/><mass value="0.01000"/><inertia ixx="1.0285e-05" ixy="0" ixz="0" iyy="1.0285e-05" iyz="0" izz="1.0285e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.515924 -0.661259 0.627283"/>
    <axis xyz="-0.782384 0.416158 -0.463344"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.120407 0.389993 0.098234"/>
    <axis xyz="-0.805519 -0.580996 0.116549"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000616 -0.001157 -0.001511" rpy="2.434827 0.116814 0.624858"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.010145 0.021226 0.042557" rpy="-0.159701 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.40772" upper="0.40772" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93630" upper="0.23960" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.046660" rpy="1.217895 -0.108317 2.824096"/>
    <axis xyz="-0.944452 -0.011526 0.328447"/>
    <limit lower="0.07823" upper="1.07565" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.76318" offset="0.31108"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.004127 0.035615 0.013118" rpy="-2.647648 -0.486089 2.052604"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.010145 0.021226 0.042557" rpy="-0.055485 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.43355" upper="0.43355" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32921" upper="1.11605" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.057580" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.72917" upper="0.18123" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.25265" offset="-0.28115"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.000000 -0.021226 0.042557" rpy="-2.128635 0.484927 3.115627"/>
    <axis xyz="0.466382 0.756647 0.458229"/>
    <limit lower="-0.31873" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.060368 0.226579 -0.433243"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.68685" upper="0.48707" effort="2" velocity="4"/>
  </joint>
</robot>
