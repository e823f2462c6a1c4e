<?xml version="1.0"?>
<robot name="proc_row_9000508">
  <link name="palm">
    <visual><origin xyz="0.017299 -0.026703 -0.022663" rpy="-2.200994 -0.176297 -2.439514"/><geometry><box size="0.070059 0.022482 0.078125"/></geometry></visual>
    <collision><origin xyz="0.017299 -0.026703 -0.022663" rpy="-2.200994 -0.176297 -2.439514"/><geometry><box size="0.070059 0.022482 0.078125"/></geometry></collision>
    <inertial><origin xyz="0.017299 -0.026703 -0.022663"/><mass value="0.30000"/><inertia ixx="1.8311e-04" ixy="0" ixz="0" iyy="1.8311e-04" iyz="0" izz="1.8311e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.031827" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014971 0.014971 0.063655"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031827" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014971 0.014971 0.063655"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031827"/><mass value="0.01000"/><inertia ixx="4.0520e-06" ixy="0" ixz="0" iyy="4.0520e-06" iyz="0" izz="4.0520e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013130" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006886" length="0.026260"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013130" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006886" length="0.026260"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013130"/><mass value="0.01000"/><inertia ixx="2.7583e-06" ixy="0" ixz="0" iyy="2.7583e-06" iyz="0" izz="2.7583e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.014475" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006805" length="0.028951"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014475" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006805" length="0.028951"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014475"/><mass value="0.01000"/><inertia ixx="3.3526e-06" ixy="0" ixz="0" iyy="3.3526e-06" iyz="0" izz="3.3526e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.008779" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012521 0.012521 0.017559"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008779" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012521 0.012521 0.017559"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008779"/><mass value="0.01000"/><inertia ixx="3.0830e-07" ixy="0" ixz="0" iyy="3.0830e-07" iyz="0" izz="3.0830e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.008710" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011432 0.011432 0.017420"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008710" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011432 0.011432 0.017420"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008710"/><mass value="0.01000"/><inertia ixx="3.0346e-07" ixy="0" ixz="0" iyy="3.0346e-07" iyz="0" izz="3.0346e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.002892" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005784"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002892" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005784"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002892"/><mass value="0.00400"/><inertia ixx="5.3529e-08" ixy="0" ixz="0" iyy="5.3529e-08" iyz="0" izz="5.3529e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.002090 0.022721 0.000427" rpy="-1.550999 -0.330632 0.085286"/><geometry><cylinder radius="0.006805" length="0.045641"/></geometry></visual>
    <collision><origin xyz="-0.002090 0.022721 0.000427" rpy="-1.550999 -0.330632 0.085286"/><geometry><cylinder radius="0.006805" length="0.045641"/></geometry></collision>
    <inertial><origin xyz="-0.002090 0.022721 0.000427"/><mass value="0.01000"/><inertia ixx="8.3324e-06" ixy="0" ixz="0" iyy="8.3324e-06" iyz="0" izz="8.3324e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017477" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012521 0.012521 0.034954"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017477" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012521 0.012521 0.034954"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017477"/><mass value="0.01000"/><inertia ixx="1.2218e-06" ixy="0" ixz="0" iyy="1.2218e-06" iyz="0" izz="1.2218e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.018397" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006805" length="0.036795"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018397" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006805" length="0.036795"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018397"/><mass value="0.01000"/><inertia ixx="5.4154e-06" ixy="0" ixz="0" iyy="5.4154e-06" iyz="0" izz="5.4154e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.011194 -0.011806 0.000469" rpy="0.426786 1.539128 -0.385012"/><geometry><box size="0.012521 0.012521 0.032552"/></geometry></visual>
    <collision><origin xyz="0.011194 -0.011806 0.000469" rpy="0.426786 1.539128 -0.385012"/><geometry><box size="0.012521 0.012521 0.032552"/></geometry></collision>
    <inertial><origin xyz="0.011194 -0.011806 0.000469"/><mass value="0.01000"/><inertia ixx="1.0597e-06" ixy="0" ixz="0" iyy="1.0597e-06" iyz="0" izz="1.0597e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.007339" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011432 0.011432 0.014677"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007339" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011432 0.011432 0.014677"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007339"/><mass value="0.01000"/><inertia ixx="2.1542e-07" ixy="0" ixz="0" iyy="2.1542e-07" iyz="0" izz="2.1542e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.004459" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010343 0.010343 0.008918"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004459" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010343 0.010343 0.008918"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004459"/><mass value="0.01000"/><inertia ixx="1.0698e-07" ixy="0" ixz="0" iyy="1.0698e-07" iyz="0" izz="1.0698e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.018246" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006805" length="0.036491"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018246" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006805" length="0.036491"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018246"/><mass value="0.01000"/><inertia ixx="5.3264e-06" ixy="0" ixz="0" iyy="5.3264e-06" iyz="0" izz="5.3264e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012613" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006260" length="0.025225"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012613" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006260" length="0.025225"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012613"/><mass value="0.01000"/><inertia ixx="2.5453e-06" ixy="0" ixz="0" iyy="2.5453e-06" iyz="0" izz="2.5453e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.000000 0.000000 0.002892" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005784"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002892" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005784"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002892"/><mass value="0.00400"/><inertia ixx="5.3529e-08" ixy="0" ixz="0" iyy="5.3529e-08" iyz="0" izz="5.3529e-08"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.004885 -0.011993 -0.022539" rpy="2.511395 -0.176297 -2.439514"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.041566 0.001921 0.009222" rpy="1.016881 0.820064 1.443534"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02695" upper="0.04852" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.063655" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.20667" upper="-0.03783" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.026260" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.057371 -0.047386 -0.050212" rpy="-2.214519 -0.105873 -2.343463"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00517" upper="0.78700" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.028951" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.15567" upper="1.12071" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.10641" offset="0.19995"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.017559" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.59317" upper="0.11797" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.78167" offset="0.07201"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.017420" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.044168 -0.054957 -0.051369" rpy="-0.626622 0.005061 -2.755269"/>
    <axis xyz="-0.942400 -0.080569 -0.324641"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.004179 0.045441 0.000855" rpy="-1.550999 -0.330632 0.085286"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.034954" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.036023 -0.066237 -0.044295" rpy="-2.203506 -0.165654 -2.424746"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77078" upper="0.05466" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.036795" rpy="-1.531080 -0.758416 1.530360"/>
    <axis xyz="-0.029346 0.011892 0.999499"/>
    <limit lower="-0.97372" upper="-0.04983" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.022389 -0.023612 0.000938" rpy="0.426786 1.539128 -0.385012"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75470" upper="0.19212" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.014677" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84765" upper="-0.03519" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.008918" rpy="0.221175 -0.331745 0.691818"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.023054 -0.073980 -0.045072" rpy="-2.209923 -0.134313 -2.381818"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01551" upper="0.03952" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.036491" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07443" upper="0.98941" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.91357" offset="0.01167"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="-0.000000 0.000000 0.025225" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
