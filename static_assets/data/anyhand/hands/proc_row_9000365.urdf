<?xml version="1.0"?>
<robot name="proc_row_9000365">
  <link name="post">
    <visual><origin xyz="0.037669 -0.029501 -0.092164" rpy="2.684882 0.149267 1.200288"/><geometry><cylinder radius="0.017359" length="0.207686"/></geometry></visual>
    <collision><origin xyz="0.037669 -0.029501 -0.092164" rpy="2.684882 0.149267 1.200288"/><geometry><cylinder radius="0.017359" length="0.207686"/></geometry></collision>
    <inertial><origin xyz="0.037669 -0.029501 -0.092164"/><mass value="0.50000"/><inertia ixx="8.6267e-03" ixy="0" ixz="0" iyy="8.6267e-03" iyz="0" izz="8.6267e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.015249 -0.007425 -0.041228" rpy="3.035684 0.376355 2.406927"/><geometry><box size="0.060869 0.023358 0.089160"/></geometry></visual>
    <collision><origin xyz="0.015249 -0.007425 -0.041228" rpy="3.035684 0.376355 2.406927"/><geometry><box size="0.060869 0.023358 0.089160"/></geometry></collision>
    <inertial><origin xyz="0.015249 -0.007425 -0.041228"/><mass value="0.30000"/><inertia ixx="2.3849e-04" ixy="0" ixz="0" iyy="2.3849e-04" iyz="0" izz="2.3849e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.033181" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020424 0.020424 0.066362"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033181" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020424 0.020424 0.066362"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033181"/><mass value="0.01000"/><inertia ixx="4.4039e-06" ixy="0" ixz="0" iyy="4.4039e-06" iyz="0" izz="4.4039e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.007177" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009395"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007177" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009395"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007177"/><mass value="0.01000"/><inertia ixx="3.5307e-07" ixy="0" ixz="0" iyy="3.5307e-07" iyz="0" izz="3.5307e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009284"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009284"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7237e-07" ixy="0" ixz="0" iyy="1.7237e-07" iyz="0" izz="1.7237e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.022191" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018567 0.018567 0.044383"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022191" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018567 0.018567 0.044383"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022191"/><mass value="0.01000"/><inertia ixx="1.9698e-06" ixy="0" ixz="0" iyy="1.9698e-06" iyz="0" izz="1.9698e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.011082 0.017867 0.005521" rpy="-1.211485 -0.763638 0.301032"/><geometry><cylinder radius="0.008541" length="0.043476"/></geometry></visual>
    <collision><origin xyz="-0.011082 0.017867 0.005521" rpy="-1.211485 -0.763638 0.301032"/><geometry><cylinder radius="0.008541" length="0.043476"/></geometry></collision>
    <inertial><origin xyz="-0.011082 0.017867 0.005521"/><mass value="0.01000"/><inertia ixx="7.5607e-06" ixy="0" ixz="0" iyy="7.5607e-06" iyz="0" izz="7.5607e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003946" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007891"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003946" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007891"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003946"/><mass value="0.00400"/><inertia ixx="9.9630e-08" ixy="0" ixz="0" iyy="9.9630e-08" iyz="0" izz="9.9630e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009284"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009284"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7237e-07" ixy="0" ixz="0" iyy="1.7237e-07" iyz="0" izz="1.7237e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018819" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009284" length="0.037638"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018819" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009284" length="0.037638"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018819"/><mass value="0.01000"/><inertia ixx="5.6665e-06" ixy="0" ixz="0" iyy="5.6665e-06" iyz="0" izz="5.6665e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.015623" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017082 0.017082 0.031245"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015623" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017082 0.017082 0.031245"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015623"/><mass value="0.01000"/><inertia ixx="9.7625e-07" ixy="0" ixz="0" iyy="9.7625e-07" iyz="0" izz="9.7625e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012900" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015596 0.015596 0.025801"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012900" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015596 0.015596 0.025801"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012900"/><mass value="0.01000"/><inertia ixx="6.6567e-07" ixy="0" ixz="0" iyy="6.6567e-07" iyz="0" izz="6.6567e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009284"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009284"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7237e-07" ixy="0" ixz="0" iyy="1.7237e-07" iyz="0" izz="1.7237e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.020681" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018567 0.018567 0.041361"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020681" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018567 0.018567 0.041361"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020681"/><mass value="0.01000"/><inertia ixx="1.7107e-06" ixy="0" ixz="0" iyy="1.7107e-06" iyz="0" izz="1.7107e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.020504" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017082 0.017082 0.041007"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020504" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017082 0.017082 0.041007"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020504"/><mass value="0.01000"/><inertia ixx="1.6816e-06" ixy="0" ixz="0" iyy="1.6816e-06" iyz="0" izz="1.6816e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.018051 -0.003171 0.023805" rpy="-1.082645 0.659303 -1.973898"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.016598 0.004467 -0.023588" rpy="1.464887 0.376355 2.406927"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.023299 0.001225 -0.044307" rpy="3.141593 -0.508064 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90871" upper="-0.02417" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.066362" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85365" upper="0.05814" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.91776" offset="0.03033"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.014354" rpy="1.290685 -0.686906 1.947929"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.015436 -0.073696 -0.015266" rpy="1.570796 -0.000000 -0.083759"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.43830" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01148" upper="1.40809" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.044383" rpy="1.271090 0.534960 0.640373"/>
    <axis xyz="-0.689842 -0.214174 -0.691554"/>
    <limit lower="-1.48621" upper="0.00403" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.97934" offset="-0.05721"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.022164 0.035735 0.011043" rpy="-1.211485 -0.763638 0.301032"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.073696 -0.016040" rpy="1.570796 -0.000000 0.072436"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.42860" upper="0.42860" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16298" upper="0.90058" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.037638" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00306" upper="0.75967" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.031245" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.21833" upper="0.80540" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="0.64376" offset="0.26636"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.015436 -0.073696 -0.015482" rpy="1.570796 -0.000000 -0.075447"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.34991" upper="0.34991" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.09940" upper="-0.04860" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.041361" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03761" upper="1.10463" effort="2" velocity="4"/>
  </joint>
</robot>
