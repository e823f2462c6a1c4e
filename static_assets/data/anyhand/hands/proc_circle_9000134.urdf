<?xml version="1.0"?>
<robot name="proc_circle_9000134">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000543 -0.025649 0.002229" rpy="-1.479861 0.307388 -3.092858"/><geometry><box size="0.104583 0.104583 0.051503"/></geometry></visual>
    <collision><origin xyz="0.000543 -0.025649 0.002229" rpy="-1.479861 0.307388 -3.092858"/><geometry><box size="0.104583 0.104583 0.051503"/></geometry></collision>
    <inertial><origin xyz="0.000543 -0.025649 0.002229"/><mass value="0.30000"/><inertia ixx="3.2813e-04" ixy="0" ixz="0" iyy="3.2813e-04" iyz="0" izz="3.2813e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010329"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010329"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1339e-07" ixy="0" ixz="0" iyy="2.1339e-07" iyz="0" izz="2.1339e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.016228 0.000576 -0.029828" rpy="-2.813821 -0.382670 -0.703178"/><geometry><box size="0.020659 0.020659 0.067924"/></geometry></visual>
    <collision><origin xyz="0.016228 0.000576 -0.029828" rpy="-2.813821 -0.382670 -0.703178"/><geometry><box size="0.020659 0.020659 0.067924"/></geometry></collision>
    <inertial><origin xyz="0.016228 0.000576 -0.029828"/><mass value="0.01000"/><inertia ixx="4.6137e-06" ixy="0" ixz="0" iyy="4.6137e-06" iyz="0" izz="4.6137e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010329"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010329"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1339e-07" ixy="0" ixz="0" iyy="2.1339e-07" iyz="0" izz="2.1339e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.027898" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.020659 0.020659 0.055797"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027898" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.020659 0.020659 0.055797"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027898"/><mass value="0.01000"/><inertia ixx="3.1133e-06" ixy="0" ixz="0" iyy="3.1133e-06" iyz="0" izz="3.1133e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.009231 -0.005605 0.012069" rpy="0.559183 0.496833 0.374242"/><geometry><box size="0.019006 0.019006 0.032390"/></geometry></visual>
    <collision><origin xyz="0.009231 -0.005605 0.012069" rpy="0.559183 0.496833 0.374242"/><geometry><box size="0.019006 0.019006 0.032390"/></geometry></collision>
    <inertial><origin xyz="0.009231 -0.005605 0.012069"/><mass value="0.01000"/><inertia ixx="1.0491e-06" ixy="0" ixz="0" iyy="1.0491e-06" iyz="0" izz="1.0491e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010329"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010329"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1339e-07" ixy="0" ixz="0" iyy="2.1339e-07" iyz="0" izz="2.1339e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.019505" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.020659 0.020659 0.039011"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.019505" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.020659 0.020659 0.039011"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.019505"/><mass value="0.01000"/><inertia ixx="1.5218e-06" ixy="0" ixz="0" iyy="1.5218e-06" iyz="0" izz="1.5218e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018182" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.019006 0.019006 0.036363"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018182" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.019006 0.019006 0.036363"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018182"/><mass value="0.01000"/><inertia ixx="1.3223e-06" ixy="0" ixz="0" iyy="1.3223e-06" iyz="0" izz="1.3223e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.016965" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.016965"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.016965" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.016965"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.016965"/><mass value="0.01000"/><inertia ixx="1.1513e-06" ixy="0" ixz="0" iyy="1.1513e-06" iyz="0" izz="1.1513e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.002334 0.000312 0.003705" rpy="-0.428729 -0.381862 0.753878"/><geometry><sphere radius="0.008780"/></geometry></visual>
    <collision><origin xyz="-0.002334 0.000312 0.003705" rpy="-0.428729 -0.381862 0.753878"/><geometry><sphere radius="0.008780"/></geometry></collision>
    <inertial><origin xyz="-0.002334 0.000312 0.003705"/><mass value="0.00400"/><inertia ixx="1.2334e-07" ixy="0" ixz="0" iyy="1.2334e-07" iyz="0" izz="1.2334e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.287304 0.287696 -0.540686"/><geometry><sphere radius="0.010329"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.287304 0.287696 -0.540686"/><geometry><sphere radius="0.010329"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1339e-07" ixy="0" ixz="0" iyy="2.1339e-07" iyz="0" izz="2.1339e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.026568" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010329" length="0.053136"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026568" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010329" length="0.053136"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026568"/><mass value="0.01000"/><inertia ixx="1.1294e-05" ixy="0" ixz="0" iyy="1.1294e-05" iyz="0" izz="1.1294e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.014018" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.019006 0.019006 0.028037"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014018" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.019006 0.019006 0.028037"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014018"/><mass value="0.01000"/><inertia ixx="7.8606e-07" ixy="0" ixz="0" iyy="7.8606e-07" iyz="0" izz="7.8606e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.011813 -0.002346 0.006297" rpy="-1.000133 0.539981 2.085607"/><geometry><sphere radius="0.013590"/></geometry></visual>
    <collision><origin xyz="-0.011813 -0.002346 0.006297" rpy="-1.000133 0.539981 2.085607"/><geometry><sphere radius="0.013590"/></geometry></collision>
    <inertial><origin xyz="-0.011813 -0.002346 0.006297"/><mass value="0.01000"/><inertia ixx="7.3880e-07" ixy="0" ixz="0" iyy="7.3880e-07" iyz="0" izz="7.3880e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.012145 0.033068 -0.073451" rpy="0.837294 -1.293622 -2.483139"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.034608 -0.061698 0.019064" rpy="1.344248 1.174187 -0.187816"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.44091" upper="0.44091" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="3.122277 -0.498193 -0.634221"/>
    <axis xyz="-0.707619 0.599874 -0.373399"/>
    <limit lower="-1.42893" upper="0.26788" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.032457 0.001152 -0.059656" rpy="-2.813821 -0.382670 -0.703178"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.010200 -0.060872 0.039476" rpy="1.452836 -0.323788 0.050312"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.40893" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.055797" rpy="-0.434763 -0.606519 -0.090836"/>
    <axis xyz="-0.818250 -0.321369 0.476644"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.034359 -0.064695 0.001367" rpy="-0.939237 -1.425857 2.525204"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.36942" upper="0.36942" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.79460" upper="0.45056" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.039011" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12489" upper="0.76219" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.036363" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00203" upper="1.20950" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="1.24844" offset="0.20795"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="-0.000000 -0.000000 0.033931" rpy="0.084033 0.560527 -0.645566"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.014430 -0.066203 -0.027869" rpy="-0.294354 0.293712 -2.449885"/>
    <axis xyz="0.562224 0.782282 0.268214"/>
    <limit lower="-0.30207" upper="0.30207" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.287304 0.287696 -0.540686"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72095" upper="0.35936" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.053136" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75747" upper="0.05859" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.028037" rpy="-0.356642 1.053601 -2.594654"/>
    <axis xyz="-0.422315 0.746546 -0.514120"/>
    <limit lower="0.09480" upper="0.83395" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="-0.78322" offset="0.19069"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.023626 -0.004692 0.012594" rpy="-1.000133 0.539981 2.085607"/>
  </joint>
</robot>
