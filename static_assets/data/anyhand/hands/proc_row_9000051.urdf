<?xml version="1.0"?>
<robot name="proc_row_9000051">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.038230" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.077352 0.018512 0.076461"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038230" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.077352 0.018512 0.076461"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038230"/><mass value="0.30000"/><inertia ixx="1.7950e-04" ixy="0" ixz="0" iyy="1.7950e-04" iyz="0" izz="1.7950e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009827"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009827"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9315e-07" ixy="0" ixz="0" iyy="1.9315e-07" iyz="0" izz="1.9315e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.018097" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019654 0.019654 0.036194"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018097" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019654 0.019654 0.036194"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018097"/><mass value="0.01000"/><inertia ixx="1.3100e-06" ixy="0" ixz="0" iyy="1.3100e-06" iyz="0" izz="1.3100e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012747" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018082 0.018082 0.025494"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012747" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018082 0.018082 0.025494"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012747"/><mass value="0.01000"/><inertia ixx="6.4997e-07" ixy="0" ixz="0" iyy="6.4997e-07" iyz="0" izz="6.4997e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.009773" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009773"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009773" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009773"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009773"/><mass value="0.01000"/><inertia ixx="3.8203e-07" ixy="0" ixz="0" iyy="3.8203e-07" iyz="0" izz="3.8203e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008934"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008934"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5963e-07" ixy="0" ixz="0" iyy="1.5963e-07" iyz="0" izz="1.5963e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.021273" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017868 0.017868 0.042547"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021273" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017868 0.017868 0.042547"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021273"/><mass value="0.01000"/><inertia ixx="1.8102e-06" ixy="0" ixz="0" iyy="1.8102e-06" iyz="0" izz="1.8102e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014833" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008219" length="0.029666"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014833" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008219" length="0.029666"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014833"/><mass value="0.01000"/><inertia ixx="3.5202e-06" ixy="0" ixz="0" iyy="3.5202e-06" iyz="0" izz="3.5202e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.007547 0.006542 0.002237" rpy="0.787789 1.255811 1.527196"/><geometry><box size="0.015009 0.015009 0.020470"/></geometry></visual>
    <collision><origin xyz="0.007547 0.006542 0.002237" rpy="0.787789 1.255811 1.527196"/><geometry><box size="0.015009 0.015009 0.020470"/></geometry></collision>
    <inertial><origin xyz="0.007547 0.006542 0.002237"/><mass value="0.01000"/><inertia ixx="4.1903e-07" ixy="0" ixz="0" iyy="4.1903e-07" iyz="0" izz="4.1903e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.004623 0.001357 -0.004378" rpy="2.335577 0.240051 -1.632004"/><geometry><box size="0.013579 0.013579 0.013020"/></geometry></visual>
    <collision><origin xyz="-0.004623 0.001357 -0.004378" rpy="2.335577 0.240051 -1.632004"/><geometry><box size="0.013579 0.013579 0.013020"/></geometry></collision>
    <inertial><origin xyz="-0.004623 0.001357 -0.004378"/><mass value="0.01000"/><inertia ixx="1.8440e-07" ixy="0" ixz="0" iyy="1.8440e-07" iyz="0" izz="1.8440e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.009256 0.022938" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.035950 -0.024824 0.024615" rpy="-1.570796 -0.000000 1.954179"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.00804" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.30231" upper="0.18032" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.036194" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.12672" upper="1.61209" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.93441" offset="0.34521"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.025494" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11016" upper="0.95626" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.65183" offset="0.05738"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.005494 0.087395" rpy="0.000000 -0.028860 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.38038" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10978" upper="0.68065" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.042547" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08325" upper="1.01861" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.029666" rpy="1.241350 -0.829147 -1.550805"/>
    <axis xyz="-0.013503 -0.309508 0.950801"/>
    <limit lower="-0.79259" upper="-0.06858" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.015094 0.013084 0.004474" rpy="1.327610 0.255523 -1.623102"/>
    <axis xyz="-0.059416 -0.969507 -0.237753"/>
    <limit lower="0.09491" upper="0.82317" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.009246 0.002714 -0.008756" rpy="2.335577 0.240051 -1.632004"/>
  </joint>
</robot>
