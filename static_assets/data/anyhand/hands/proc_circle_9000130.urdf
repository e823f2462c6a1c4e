<?xml version="1.0"?>
<robot name="proc_circle_9000130">
  <link name="post">
    <visual><origin xyz="-0.067909 -0.020292 -0.056192" rpy="2.375730 -0.531742 -1.765640"/><geometry><cylinder radius="0.020978" length="0.180898"/></geometry></visual>
    <collision><origin xyz="-0.067909 -0.020292 -0.056192" rpy="2.375730 -0.531742 -1.765640"/><geometry><cylinder radius="0.020978" length="0.180898"/></geometry></collision>
    <inertial><origin xyz="-0.067909 -0.020292 -0.056192"/><mass value="0.50000"/><inertia ixx="6.5448e-03" ixy="0" ixz="0" iyy="6.5448e-03" iyz="0" izz="6.5448e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.024317" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.103503 0.103503 0.048635"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024317" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.103503 0.103503 0.048635"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024317"/><mass value="0.30000"/><inertia ixx="3.2138e-04" ixy="0" ixz="0" iyy="3.2138e-04" iyz="0" izz="3.2138e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008361"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008361"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3981e-07" ixy="0" ixz="0" iyy="1.3981e-07" iyz="0" izz="1.3981e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018816" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008361" length="0.037632"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018816" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008361" length="0.037632"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018816"/><mass value="0.01000"/><inertia ixx="5.6648e-06" ixy="0" ixz="0" iyy="5.6648e-06" iyz="0" izz="5.6648e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.003744 -0.013310 -0.001670" rpy="1.764233 -0.897051 -0.426088"/><geometry><box size="0.015384 0.015384 0.027854"/></geometry></visual>
    <collision><origin xyz="-0.003744 -0.013310 -0.001670" rpy="1.764233 -0.897051 -0.426088"/><geometry><box size="0.015384 0.015384 0.027854"/></geometry></collision>
    <inertial><origin xyz="-0.003744 -0.013310 -0.001670"/><mass value="0.01000"/><inertia ixx="7.7587e-07" ixy="0" ixz="0" iyy="7.7587e-07" iyz="0" izz="7.7587e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-3.029289 0.261638 0.144233"/><geometry><sphere radius="0.008361"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-3.029289 0.261638 0.144233"/><geometry><sphere radius="0.008361"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3981e-07" ixy="0" ixz="0" iyy="1.3981e-07" iyz="0" izz="1.3981e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.023385" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016722 0.016722 0.046769"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023385" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016722 0.016722 0.046769"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023385"/><mass value="0.01000"/><inertia ixx="2.1874e-06" ixy="0" ixz="0" iyy="2.1874e-06" iyz="0" izz="2.1874e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009315" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007692" length="0.018630"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009315" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007692" length="0.018630"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009315"/><mass value="0.01000"/><inertia ixx="1.3883e-06" ixy="0" ixz="0" iyy="1.3883e-06" iyz="0" izz="1.3883e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000777 -0.002623 -0.000869" rpy="-2.582276 1.205555 1.873269"/><geometry><cylinder radius="0.007023" length="0.005741"/></geometry></visual>
    <collision><origin xyz="-0.000777 -0.002623 -0.000869" rpy="-2.582276 1.205555 1.873269"/><geometry><cylinder radius="0.007023" length="0.005741"/></geometry></collision>
    <inertial><origin xyz="-0.000777 -0.002623 -0.000869"/><mass value="0.01000"/><inertia ixx="1.9730e-07" ixy="0" ixz="0" iyy="1.9730e-07" iyz="0" izz="1.9730e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.002188 -0.000726 -0.000199" rpy="2.403323 1.454452 2.079522"/><geometry><cylinder radius="0.006354" length="0.004627"/></geometry></visual>
    <collision><origin xyz="0.002188 -0.000726 -0.000199" rpy="2.403323 1.454452 2.079522"/><geometry><cylinder radius="0.006354" length="0.004627"/></geometry></collision>
    <inertial><origin xyz="0.002188 -0.000726 -0.000199"/><mass value="0.01000"/><inertia ixx="1.6151e-07" ixy="0" ixz="0" iyy="1.6151e-07" iyz="0" izz="1.6151e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008361"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008361"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3981e-07" ixy="0" ixz="0" iyy="1.3981e-07" iyz="0" izz="1.3981e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017443" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016722 0.016722 0.034887"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017443" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016722 0.016722 0.034887"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017443"/><mass value="0.01000"/><inertia ixx="1.2171e-06" ixy="0" ixz="0" iyy="1.2171e-06" iyz="0" izz="1.2171e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.013885" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015384 0.015384 0.027771"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013885" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015384 0.015384 0.027771"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013885"/><mass value="0.01000"/><inertia ixx="7.7120e-07" ixy="0" ixz="0" iyy="7.7120e-07" iyz="0" izz="7.7120e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.009155" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007023" length="0.018311"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009155" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007023" length="0.018311"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009155"/><mass value="0.01000"/><inertia ixx="1.3411e-06" ixy="0" ixz="0" iyy="1.3411e-06" iyz="0" izz="1.3411e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 -0.000000 0.008310" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006354" length="0.016620"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008310" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006354" length="0.016620"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008310"/><mass value="0.01000"/><inertia ixx="1.1049e-06" ixy="0" ixz="0" iyy="1.1049e-06" iyz="0" izz="1.1049e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.003553" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007107"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003553" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007107"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003553"/><mass value="0.00400"/><inertia ixx="8.0811e-08" ixy="0" ixz="0" iyy="8.0811e-08" iyz="0" izz="8.0811e-08"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.840868 0.318535 -0.345499"/><geometry><sphere radius="0.008361"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.840868 0.318535 -0.345499"/><geometry><sphere radius="0.008361"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3981e-07" ixy="0" ixz="0" iyy="1.3981e-07" iyz="0" izz="1.3981e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.054954" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016722 0.016722 0.109909"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.054954" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016722 0.016722 0.109909"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.054954"/><mass value="0.01000"/><inertia ixx="1.2080e-05" ixy="0" ixz="0" iyy="1.2080e-05" iyz="0" izz="1.2080e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003553" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007107"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003553" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007107"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003553"/><mass value="0.00400"/><inertia ixx="8.0811e-08" ixy="0" ixz="0" iyy="8.0811e-08" iyz="0" izz="8.0811e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.001502 0.000449 0.001243" rpy="-0.684504 0.640319 -0.648525"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.012932 0.035083 0.058996" rpy="-0.259508 -0.000000 -0.353155"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.20917" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.037632" rpy="-1.695641 0.272155 -0.939932"/>
    <axis xyz="0.568133 -0.257873 0.781490"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.036589 0.007701 0.058996" rpy="2.754013 0.296412 1.394136"/>
    <axis xyz="0.270473 -0.073959 0.959882"/>
    <limit lower="-0.33988" upper="0.33988" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-3.029289 0.261638 0.144233"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66126" upper="0.29603" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.046769" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.54261" upper="0.05739" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.018630" rpy="-1.890714 0.274104 1.681545"/>
    <axis xyz="-0.106396 0.340960 -0.934037"/>
    <limit lower="-0.10983" upper="0.59419" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.001554 -0.005246 -0.001738" rpy="-0.187984 0.298605 -1.511546"/>
    <axis xyz="0.056540 -0.101382 0.993240"/>
    <limit lower="-0.57670" upper="0.05945" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.76155" offset="-0.07419"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.006021 -0.036902 0.058996" rpy="-0.260963 0.000000 2.979869"/>
    <axis xyz="-0.000000 -0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.46052" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.79443" upper="0.16743" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.034887" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15393" upper="0.72654" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.027771" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12754" upper="0.67156" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 -0.000000 0.018311" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.82306" upper="0.03794" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-0.95232" offset="-0.13352"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="0.000000 -0.000000 0.016620" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.035154 -0.012737 0.058996" rpy="1.807177 -0.261708 -2.307957"/>
    <axis xyz="0.247772 0.935098 -0.253379"/>
    <limit lower="-0.46647" upper="0.46647" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.840868 0.318535 -0.345499"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.37551" upper="0.24956" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="-0.000000 0.000000 0.109909" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
