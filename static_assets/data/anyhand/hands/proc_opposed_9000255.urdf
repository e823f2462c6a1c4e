<?xml version="1.0"?>
<robot name="proc_opposed_9000255">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.065129" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016526" length="0.130259"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.065129" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016526" length="0.130259"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.065129"/><mass value="0.50000"/><inertia ixx="3.3935e-03" ixy="0" ixz="0" iyy="3.3935e-03" iyz="0" izz="3.3935e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015154" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.075042 0.090776 0.030308"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015154" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.075042 0.090776 0.030308"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015154"/><mass value="0.30000"/><inertia ixx="2.4721e-04" ixy="0" ixz="0" iyy="2.4721e-04" iyz="0" izz="2.4721e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.023756" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021195 0.021195 0.047511"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023756" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021195 0.021195 0.047511"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023756"/><mass value="0.01000"/><inertia ixx="2.2573e-06" ixy="0" ixz="0" iyy="2.2573e-06" iyz="0" izz="2.2573e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008045" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009750"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008045" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009750"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008045"/><mass value="0.01000"/><inertia ixx="3.8022e-07" ixy="0" ixz="0" iyy="3.8022e-07" iyz="0" izz="3.8022e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.012335" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010597" length="0.024669"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012335" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010597" length="0.024669"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012335"/><mass value="0.01000"/><inertia ixx="2.4343e-06" ixy="0" ixz="0" iyy="2.4343e-06" iyz="0" izz="2.4343e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.010534" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019499 0.019499 0.021068"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.010534" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019499 0.019499 0.021068"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.010534"/><mass value="0.01000"/><inertia ixx="4.4384e-07" ixy="0" ixz="0" iyy="4.4384e-07" iyz="0" izz="4.4384e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.004617 -0.008301 -0.000034" rpy="-1.574862 0.505312 -2.635981"/><geometry><box size="0.017804 0.017804 0.018998"/></geometry></visual>
    <collision><origin xyz="0.004617 -0.008301 -0.000034" rpy="-1.574862 0.505312 -2.635981"/><geometry><box size="0.017804 0.017804 0.018998"/></geometry></collision>
    <inertial><origin xyz="0.004617 -0.008301 -0.000034"/><mass value="0.01000"/><inertia ixx="3.6094e-07" ixy="0" ixz="0" iyy="3.6094e-07" iyz="0" izz="3.6094e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.008402" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008054" length="0.016805"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008402" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008054" length="0.016805"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008402"/><mass value="0.01000"/><inertia ixx="1.1296e-06" ixy="0" ixz="0" iyy="1.1296e-06" iyz="0" izz="1.1296e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.019515 0.009070 0.009567" rpy="-1.064081 -0.578901 0.840899"/><geometry><cylinder radius="0.010597" length="0.047102"/></geometry></visual>
    <collision><origin xyz="-0.019515 0.009070 0.009567" rpy="-1.064081 -0.578901 0.840899"/><geometry><cylinder radius="0.010597" length="0.047102"/></geometry></collision>
    <inertial><origin xyz="-0.019515 0.009070 0.009567"/><mass value="0.01000"/><inertia ixx="8.8743e-06" ixy="0" ixz="0" iyy="8.8743e-06" iyz="0" izz="8.8743e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.018426" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019499 0.019499 0.036851"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018426" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019499 0.019499 0.036851"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018426"/><mass value="0.01000"/><inertia ixx="1.3580e-06" ixy="0" ixz="0" iyy="1.3580e-06" iyz="0" izz="1.3580e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.041844" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021195 0.021195 0.083688"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041844" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021195 0.021195 0.083688"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041844"/><mass value="0.01000"/><inertia ixx="7.0036e-06" ixy="0" ixz="0" iyy="7.0036e-06" iyz="0" izz="7.0036e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.022924 0.030791 0.042906" rpy="-0.111857 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24374" upper="1.18774" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.047511" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.58886" upper="0.05834" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.016090" rpy="-0.115974 0.316427 -0.614260"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.022924 0.030791 0.042906" rpy="-0.232225 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24374" upper="1.18774" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.024669" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.57960" upper="0.02040" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.021068" rpy="-1.574867 -0.507576 2.638256"/>
    <axis xyz="-0.765540 -0.423811 -0.484080"/>
    <limit lower="-0.10719" upper="0.71609" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.009234 -0.016603 -0.000068" rpy="-1.574862 0.505312 -2.635981"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04951" upper="0.02439" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-1.18294" offset="-0.15241"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.016805" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.022924 -0.030791 0.042906" rpy="0.520635 0.952666 2.869222"/>
    <axis xyz="-0.558149 -0.623816 -0.547105"/>
    <limit lower="-1.18774" upper="0.24374" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.039030 0.018140 0.019134" rpy="-1.064081 -0.578901 0.840899"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08221" upper="1.16045" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.036851" rpy="-1.349917 0.896828 -1.749956"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.022924 -0.030791 0.042906" rpy="-0.222426 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18774" upper="0.24374" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
</robot>
