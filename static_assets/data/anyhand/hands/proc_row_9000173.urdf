<?xml version="1.0"?>
<robot name="proc_row_9000173">
  <link name="palm">
    <visual><origin xyz="-0.007581 -0.030323 -0.006426" rpy="2.924200 -1.363074 -1.593761"/><geometry><box size="0.097959 0.029020 0.063820"/></geometry></visual>
    <collision><origin xyz="-0.007581 -0.030323 -0.006426" rpy="2.924200 -1.363074 -1.593761"/><geometry><box size="0.097959 0.029020 0.063820"/></geometry></collision>
    <inertial><origin xyz="-0.007581 -0.030323 -0.006426"/><mass value="0.30000"/><inertia ixx="2.8788e-04" ixy="0" ixz="0" iyy="2.8788e-04" iyz="0" izz="2.8788e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.000915 0.003255 0.006129" rpy="0.496427 0.091429 -3.034636"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.000915 0.003255 0.006129" rpy="0.496427 0.091429 -3.034636"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.000915 0.003255 0.006129"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.009940 -0.000156 -0.012950" rpy="-2.490282 -0.071745 -1.492724"/><geometry><box size="0.018518 0.018518 0.032651"/></geometry></visual>
    <collision><origin xyz="0.009940 -0.000156 -0.012950" rpy="-2.490282 -0.071745 -1.492724"/><geometry><box size="0.018518 0.018518 0.032651"/></geometry></collision>
    <inertial><origin xyz="0.009940 -0.000156 -0.012950"/><mass value="0.01000"/><inertia ixx="1.0661e-06" ixy="0" ixz="0" iyy="1.0661e-06" iyz="0" izz="1.0661e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.002075 0.001333 0.010674" rpy="0.219368 0.058901 -2.399996"/><geometry><cylinder radius="0.008518" length="0.021911"/></geometry></visual>
    <collision><origin xyz="-0.002075 0.001333 0.010674" rpy="0.219368 0.058901 -2.399996"/><geometry><cylinder radius="0.008518" length="0.021911"/></geometry></collision>
    <inertial><origin xyz="-0.002075 0.001333 0.010674"/><mass value="0.01000"/><inertia ixx="1.9204e-06" ixy="0" ixz="0" iyy="1.9204e-06" iyz="0" izz="1.9204e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.009114" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015555 0.015555 0.018229"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009114" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015555 0.015555 0.018229"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009114"/><mass value="0.01000"/><inertia ixx="3.3229e-07" ixy="0" ixz="0" iyy="3.3229e-07" iyz="0" izz="3.3229e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000395 0.003122 -0.002362" rpy="-3.050860 0.923754 -1.331311"/><geometry><sphere radius="0.007870"/></geometry></visual>
    <collision><origin xyz="-0.000395 0.003122 -0.002362" rpy="-3.050860 0.923754 -1.331311"/><geometry><sphere radius="0.007870"/></geometry></collision>
    <inertial><origin xyz="-0.000395 0.003122 -0.002362"/><mass value="0.00400"/><inertia ixx="9.9098e-08" ixy="0" ixz="0" iyy="9.9098e-08" iyz="0" izz="9.9098e-08"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008417"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008417"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4169e-07" ixy="0" ixz="0" iyy="1.4169e-07" iyz="0" izz="1.4169e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.022588" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008417" length="0.045176"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022588" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008417" length="0.045176"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022588"/><mass value="0.01000"/><inertia ixx="8.1634e-06" ixy="0" ixz="0" iyy="8.1634e-06" iyz="0" izz="8.1634e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.002321 0.013951 -0.001792" rpy="-1.697065 -0.060419 -0.157187"/><geometry><cylinder radius="0.007744" length="0.028512"/></geometry></visual>
    <collision><origin xyz="0.002321 0.013951 -0.001792" rpy="-1.697065 -0.060419 -0.157187"/><geometry><cylinder radius="0.007744" length="0.028512"/></geometry></collision>
    <inertial><origin xyz="0.002321 0.013951 -0.001792"/><mass value="0.01000"/><inertia ixx="3.2517e-06" ixy="0" ixz="0" iyy="3.2517e-06" iyz="0" izz="3.2517e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008417"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008417"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4169e-07" ixy="0" ixz="0" iyy="1.4169e-07" iyz="0" izz="1.4169e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.011932" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008417" length="0.023864"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011932" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008417" length="0.023864"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011932"/><mass value="0.01000"/><inertia ixx="2.2779e-06" ixy="0" ixz="0" iyy="2.2779e-06" iyz="0" izz="2.2779e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.003464 -0.004524 0.005106" rpy="0.117576 -0.833914 2.066087"/><geometry><box size="0.015487 0.015487 0.015301"/></geometry></visual>
    <collision><origin xyz="0.003464 -0.004524 0.005106" rpy="0.117576 -0.833914 2.066087"/><geometry><box size="0.015487 0.015487 0.015301"/></geometry></collision>
    <inertial><origin xyz="0.003464 -0.004524 0.005106"/><mass value="0.01000"/><inertia ixx="2.3986e-07" ixy="0" ixz="0" iyy="2.3986e-07" iyz="0" izz="2.3986e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.005339 -0.002495 0.004798" rpy="-0.782670 0.472570 -1.578761"/><geometry><box size="0.014141 0.014141 0.015199"/></geometry></visual>
    <collision><origin xyz="0.005339 -0.002495 0.004798" rpy="-0.782670 0.472570 -1.578761"/><geometry><box size="0.014141 0.014141 0.015199"/></geometry></collision>
    <inertial><origin xyz="0.005339 -0.002495 0.004798"/><mass value="0.01000"/><inertia ixx="2.3100e-07" ixy="0" ixz="0" iyy="2.3100e-07" iyz="0" izz="2.3100e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000155 -0.006823 0.003190" rpy="-0.741734 -0.959031 2.389632"/><geometry><cylinder radius="0.006397" length="0.015067"/></geometry></visual>
    <collision><origin xyz="-0.000155 -0.006823 0.003190" rpy="-0.741734 -0.959031 2.389632"/><geometry><cylinder radius="0.006397" length="0.015067"/></geometry></collision>
    <inertial><origin xyz="-0.000155 -0.006823 0.003190"/><mass value="0.01000"/><inertia ixx="9.0811e-07" ixy="0" ixz="0" iyy="9.0811e-07" iyz="0" izz="9.0811e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.002845 0.000454 0.002120" rpy="-0.257462 -0.911027 0.163579"/><geometry><sphere radius="0.007155"/></geometry></visual>
    <collision><origin xyz="-0.002845 0.000454 0.002120" rpy="-0.257462 -0.911027 0.163579"/><geometry><sphere radius="0.007155"/></geometry></collision>
    <inertial><origin xyz="-0.002845 0.000454 0.002120"/><mass value="0.00400"/><inertia ixx="8.1899e-08" ixy="0" ixz="0" iyy="8.1899e-08" iyz="0" izz="8.1899e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="2.491026 -1.360204 1.449078"/><geometry><sphere radius="0.008417"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="2.491026 -1.360204 1.449078"/><geometry><sphere radius="0.008417"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4169e-07" ixy="0" ixz="0" iyy="1.4169e-07" iyz="0" izz="1.4169e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.046491" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008417" length="0.092982"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.046491" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008417" length="0.092982"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.046491"/><mass value="0.01000"/><inertia ixx="3.4582e-05" ixy="0" ixz="0" iyy="3.4582e-05" iyz="0" izz="3.4582e-05"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="2.205212 0.237417 -2.371765"/><geometry><sphere radius="0.008417"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="2.205212 0.237417 -2.371765"/><geometry><sphere radius="0.008417"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4169e-07" ixy="0" ixz="0" iyy="1.4169e-07" iyz="0" izz="1.4169e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017269" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016834 0.016834 0.034537"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017269" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016834 0.016834 0.034537"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017269"/><mass value="0.01000"/><inertia ixx="1.1928e-06" ixy="0" ixz="0" iyy="1.1928e-06" iyz="0" izz="1.1928e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011573" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015487 0.015487 0.023147"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011573" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015487 0.015487 0.023147"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011573"/><mass value="0.01000"/><inertia ixx="5.3578e-07" ixy="0" ixz="0" iyy="5.3578e-07" iyz="0" izz="5.3578e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.004821 -0.008989 -0.002611" rpy="2.116077 1.072327 0.981855"/><geometry><cylinder radius="0.007070" length="0.021059"/></geometry></visual>
    <collision><origin xyz="0.004821 -0.008989 -0.002611" rpy="2.116077 1.072327 0.981855"/><geometry><cylinder radius="0.007070" length="0.021059"/></geometry></collision>
    <inertial><origin xyz="0.004821 -0.008989 -0.002611"/><mass value="0.01000"/><inertia ixx="1.7740e-06" ixy="0" ixz="0" iyy="1.7740e-06" iyz="0" izz="1.7740e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 0.000000 0.010476" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012794 0.012794 0.020951"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010476" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012794 0.012794 0.020951"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010476"/><mass value="0.01000"/><inertia ixx="4.3896e-07" ixy="0" ixz="0" iyy="4.3896e-07" iyz="0" izz="4.3896e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.018643 -0.014807 -0.003210" rpy="1.353404 -1.363074 -1.593761"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.018643 -0.014807 -0.003210" rpy="-1.399174 1.303410 0.996007"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="0.050618 -0.013616 -0.037666" rpy="-1.447334 0.605834 0.858040"/>
    <axis xyz="-0.077793 0.994389 -0.071683"/>
    <limit lower="-1.11151" upper="0.08567" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.019879 -0.000312 -0.025900" rpy="2.827027 0.299972 2.371182"/>
    <axis xyz="-0.736112 -0.674295 -0.058867"/>
    <limit lower="0.05778" upper="1.12566" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.004149 0.002666 0.021349" rpy="0.219368 0.058901 -2.399996"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06563" upper="0.11896" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="-0.000000 0.000000 0.018229" rpy="2.218556 0.100625 -1.426577"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.032047 0.043893 -0.038238" rpy="2.062607 0.115387 -3.079342"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.25465" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.045176" rpy="1.698547 -0.163533 0.039994"/>
    <axis xyz="-0.985869 0.156255 -0.060383"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.004642 0.027902 -0.003584" rpy="-1.697065 -0.060419 -0.157187"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.010564 0.040716 -0.041831" rpy="2.073141 0.043738 -2.947076"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.29557" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05163" upper="0.76822" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.023864" rpy="-0.725073 -0.469859 -1.937138"/>
    <axis xyz="0.319385 -0.591231 -0.740567"/>
    <limit lower="-0.79515" upper="0.09207" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.006928 -0.009048 0.010211" rpy="-1.530138 -0.546502 -1.894795"/>
    <axis xyz="-0.007092 -0.890373 -0.455176"/>
    <limit lower="-0.04297" upper="1.01782" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.010678 -0.004990 0.009595" rpy="-1.360950 -0.844638 2.999434"/>
    <axis xyz="-0.419450 0.392298 0.818636"/>
    <limit lower="0.11029" upper="1.39188" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="1.11388" offset="0.20815"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="-0.000311 -0.013646 0.006380" rpy="-0.252728 -0.142856 1.851781"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.011968 0.041268 -0.038403" rpy="-1.517046 -0.308316 1.658057"/>
    <axis xyz="-0.717943 0.684492 -0.126602"/>
    <limit lower="-0.44970" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="2.491026 -1.360204 1.449078"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02458" upper="1.18491" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="-0.032394 0.034329 -0.049081" rpy="0.044384 0.168003 -0.731596"/>
    <axis xyz="-0.548546 0.293737 0.782825"/>
    <limit lower="-0.23132" upper="0.23132" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="2.205212 0.237417 -2.371765"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17338" upper="0.74827" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.034537" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11385" upper="0.82461" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.023147" rpy="-1.853465 -0.475626 1.267443"/>
    <axis xyz="0.265565 0.397539 -0.878315"/>
    <limit lower="-0.15878" upper="0.68959" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.009643 -0.017979 -0.005222" rpy="2.116077 1.072327 0.981855"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78952" upper="0.05709" effort="2" velocity="4"/>
  </joint>
</robot>
