<?xml version="1.0"?>
<robot name="proc_row_9000444">
  <link name="palm">
    <visual><origin xyz="0.023189 -0.025924 0.004195" rpy="-1.450752 -0.014427 -2.413555"/><geometry><box size="0.091482 0.028685 0.070068"/></geometry></visual>
    <collision><origin xyz="0.023189 -0.025924 0.004195" rpy="-1.450752 -0.014427 -2.413555"/><geometry><box size="0.091482 0.028685 0.070068"/></geometry></collision>
    <inertial><origin xyz="0.023189 -0.025924 0.004195"/><mass value="0.30000"/><inertia ixx="2.5107e-04" ixy="0" ixz="0" iyy="2.5107e-04" iyz="0" izz="2.5107e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.020374" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014097 0.014097 0.040749"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020374" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014097 0.014097 0.040749"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020374"/><mass value="0.01000"/><inertia ixx="1.6605e-06" ixy="0" ixz="0" iyy="1.6605e-06" iyz="0" izz="1.6605e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011726" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006485" length="0.023451"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011726" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006485" length="0.023451"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011726"/><mass value="0.01000"/><inertia ixx="2.1999e-06" ixy="0" ixz="0" iyy="2.1999e-06" iyz="0" izz="2.1999e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017521" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006408" length="0.035042"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017521" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006408" length="0.035042"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017521"/><mass value="0.01000"/><inertia ixx="4.9117e-06" ixy="0" ixz="0" iyy="4.9117e-06" iyz="0" izz="4.9117e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005126 0.002988 0.005891" rpy="0.782172 0.116765 1.981861"/><geometry><cylinder radius="0.005895" length="0.016722"/></geometry></visual>
    <collision><origin xyz="0.005126 0.002988 0.005891" rpy="0.782172 0.116765 1.981861"/><geometry><cylinder radius="0.005895" length="0.016722"/></geometry></collision>
    <inertial><origin xyz="0.005126 0.002988 0.005891"/><mass value="0.01000"/><inertia ixx="1.1185e-06" ixy="0" ixz="0" iyy="1.1185e-06" iyz="0" izz="1.1185e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.004813" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010765 0.010765 0.009626"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004813" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010765 0.010765 0.009626"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004813"/><mass value="0.01000"/><inertia ixx="1.1588e-07" ixy="0" ixz="0" iyy="1.1588e-07" iyz="0" izz="1.1588e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.004369" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.004870"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004369" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.004870"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004369"/><mass value="0.01000"/><inertia ixx="9.4862e-08" ixy="0" ixz="0" iyy="9.4862e-08" iyz="0" izz="9.4862e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.001839 -0.004888 -0.015485" rpy="2.983242 0.285331 1.414547"/><geometry><box size="0.012815 0.012815 0.032683"/></geometry></visual>
    <collision><origin xyz="0.001839 -0.004888 -0.015485" rpy="2.983242 0.285331 1.414547"/><geometry><box size="0.012815 0.012815 0.032683"/></geometry></collision>
    <inertial><origin xyz="0.001839 -0.004888 -0.015485"/><mass value="0.01000"/><inertia ixx="1.0682e-06" ixy="0" ixz="0" iyy="1.0682e-06" iyz="0" izz="1.0682e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014647" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005895" length="0.029295"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014647" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005895" length="0.029295"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014647"/><mass value="0.01000"/><inertia ixx="3.4327e-06" ixy="0" ixz="0" iyy="3.4327e-06" iyz="0" izz="3.4327e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.009126 -0.000460 0.002197" rpy="-1.292562 -0.552731 -1.770043"/><geometry><cylinder radius="0.005382" length="0.018796"/></geometry></visual>
    <collision><origin xyz="0.009126 -0.000460 0.002197" rpy="-1.292562 -0.552731 -1.770043"/><geometry><cylinder radius="0.005382" length="0.018796"/></geometry></collision>
    <inertial><origin xyz="0.009126 -0.000460 0.002197"/><mass value="0.01000"/><inertia ixx="1.4132e-06" ixy="0" ixz="0" iyy="1.4132e-06" iyz="0" izz="1.4132e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.006549 0.004639 -0.002618" rpy="-2.219136 1.031457 0.378045"/><geometry><sphere radius="0.008442"/></geometry></visual>
    <collision><origin xyz="-0.006549 0.004639 -0.002618" rpy="-2.219136 1.031457 0.378045"/><geometry><sphere radius="0.008442"/></geometry></collision>
    <inertial><origin xyz="-0.006549 0.004639 -0.002618"/><mass value="0.01000"/><inertia ixx="2.8506e-07" ixy="0" ixz="0" iyy="2.8506e-07" iyz="0" izz="2.8506e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.014903 -0.016973 -0.011721" rpy="-3.021548 -0.014427 -2.413555"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.043233 0.000986 -0.040881" rpy="3.141593 -1.250571 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.32985" upper="0.02106" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.040749" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01549" upper="1.73238" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.21982" offset="0.06020"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.031800 -0.057455 -0.014534" rpy="1.570796 -0.000000 0.037834"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15182" upper="0.74886" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.035042" rpy="0.469443 -0.659959 -2.097110"/>
    <axis xyz="0.396864 -0.910454 0.116500"/>
    <limit lower="-0.64335" upper="0.16755" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.010252 0.005976 0.011782" rpy="0.782172 0.116765 1.981861"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79256" upper="0.00951" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.009626" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68698" upper="-0.08698" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.031800 -0.057455 -0.018673" rpy="-0.627829 -1.382722 -0.588581"/>
    <axis xyz="0.149323 0.947879 -0.281475"/>
    <limit lower="-0.00258" upper="0.63827" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.003677 -0.009776 -0.030969" rpy="2.983242 0.285331 1.414547"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08408" upper="0.52510" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.79454" offset="-0.03203"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.029295" rpy="-0.206509 -1.329630 2.353685"/>
    <axis xyz="-0.168457 -0.834256 0.525014"/>
    <limit lower="-0.11328" upper="0.48394" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.77587" offset="-0.06127"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.018252 -0.000920 0.004394" rpy="1.778074 -0.419204 -2.994891"/>
    <axis xyz="-0.477305 -0.189560 0.858048"/>
    <limit lower="-0.96101" upper="-0.25817" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.94069" offset="-0.31060"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.013098 0.009278 -0.005236" rpy="-2.219136 1.031457 0.378045"/>
  </joint>
</robot>
