<?xml version="1.0"?>
<robot name="proc_circle_9000199">
  <link name="post">
    <visual><origin xyz="-0.033815 0.005614 0.019582" rpy="-0.370565 1.009640 2.546842"/><geometry><cylinder radius="0.024530" length="0.078953"/></geometry></visual>
    <collision><origin xyz="-0.033815 0.005614 0.019582" rpy="-0.370565 1.009640 2.546842"/><geometry><cylinder radius="0.024530" length="0.078953"/></geometry></collision>
    <inertial><origin xyz="-0.033815 0.005614 0.019582"/><mass value="0.50000"/><inertia ixx="1.2467e-03" ixy="0" ixz="0" iyy="1.2467e-03" iyz="0" izz="1.2467e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.000064 -0.013445 0.002705" rpy="-0.914437 -1.241621 2.506926"/><geometry><box size="0.084200 0.084200 0.027430"/></geometry></visual>
    <collision><origin xyz="-0.000064 -0.013445 0.002705" rpy="-0.914437 -1.241621 2.506926"/><geometry><box size="0.084200 0.084200 0.027430"/></geometry></collision>
    <inertial><origin xyz="-0.000064 -0.013445 0.002705"/><mass value="0.30000"/><inertia ixx="2.1269e-04" ixy="0" ixz="0" iyy="2.1269e-04" iyz="0" izz="2.1269e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008562"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008562"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4662e-07" ixy="0" ixz="0" iyy="1.4662e-07" iyz="0" izz="1.4662e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007461 0.012378 0.001424" rpy="-1.367230 -1.064329 0.363867"/><geometry><cylinder radius="0.008562" length="0.029046"/></geometry></visual>
    <collision><origin xyz="-0.007461 0.012378 0.001424" rpy="-1.367230 -1.064329 0.363867"/><geometry><cylinder radius="0.008562" length="0.029046"/></geometry></collision>
    <inertial><origin xyz="-0.007461 0.012378 0.001424"/><mass value="0.01000"/><inertia ixx="3.3748e-06" ixy="0" ixz="0" iyy="3.3748e-06" iyz="0" izz="3.3748e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.009223" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007877" length="0.018445"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009223" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007877" length="0.018445"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009223"/><mass value="0.01000"/><inertia ixx="1.3609e-06" ixy="0" ixz="0" iyy="1.3609e-06" iyz="0" izz="1.3609e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.007176" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007192"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007176" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007192"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007176"/><mass value="0.01000"/><inertia ixx="2.0691e-07" ixy="0" ixz="0" iyy="2.0691e-07" iyz="0" izz="2.0691e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008562"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008562"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4662e-07" ixy="0" ixz="0" iyy="1.4662e-07" iyz="0" izz="1.4662e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.027854" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008562" length="0.055708"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.027854" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008562" length="0.055708"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.027854"/><mass value="0.01000"/><inertia ixx="1.2414e-05" ixy="0" ixz="0" iyy="1.2414e-05" iyz="0" izz="1.2414e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.003678 0.020117 0.001454" rpy="0.369528 -1.494694 -1.760487"/><geometry><cylinder radius="0.007877" length="0.041003"/></geometry></visual>
    <collision><origin xyz="-0.003678 0.020117 0.001454" rpy="0.369528 -1.494694 -1.760487"/><geometry><cylinder radius="0.007877" length="0.041003"/></geometry></collision>
    <inertial><origin xyz="-0.003678 0.020117 0.001454"/><mass value="0.01000"/><inertia ixx="6.7251e-06" ixy="0" ixz="0" iyy="6.7251e-06" iyz="0" izz="6.7251e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.370565 1.009640 2.546842"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="1.769367 -0.004693 0.263350"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.776312 -0.258980 0.048548"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.010331 -0.042248 -0.017610" rpy="-1.399342 -0.368876 3.058941"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.44642" upper="0.44642" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.456240 0.539553 1.014087"/>
    <axis xyz="-0.453331 -0.172639 -0.874464"/>
    <limit lower="-1.02701" upper="0.41805" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.014923 0.024757 0.002849" rpy="-1.367230 -1.064329 0.363867"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76071" upper="0.11217" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.018445" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.12730" upper="-0.20036" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.94736" offset="-0.35662"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.014352" rpy="-1.323822 1.321390 -2.669370"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.011369 -0.032366 0.032014" rpy="1.079719 0.422735 -0.095432"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.24510" upper="0.24510" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.055708" rpy="1.498668 0.180355 1.585369"/>
    <axis xyz="0.014336 0.074665 -0.997106"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.007355 0.040234 0.002907" rpy="0.369528 -1.494694 -1.760487"/>
  </joint>
</robot>
