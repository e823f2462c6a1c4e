<?xml version="1.0"?>
<robot name="proc_opposed_9000220">
  <link name="palm">
    <visual><origin xyz="-0.003915 -0.005452 -0.009849" rpy="-2.660426 0.370327 1.912666"/><geometry><box size="0.050210 0.076535 0.023837"/></geometry></visual>
    <collision><origin xyz="-0.003915 -0.005452 -0.009849" rpy="-2.660426 0.370327 1.912666"/><geometry><box size="0.050210 0.076535 0.023837"/></geometry></collision>
    <inertial><origin xyz="-0.003915 -0.005452 -0.009849"/><mass value="0.30000"/><inertia ixx="1.7573e-04" ixy="0" ixz="0" iyy="1.7573e-04" iyz="0" izz="1.7573e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.001216 -0.005409 0.004273" rpy="0.660635 0.686984 -0.463295"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.001216 -0.005409 0.004273" rpy="0.660635 0.686984 -0.463295"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.001216 -0.005409 0.004273"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.016040" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007839" length="0.032079"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016040" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007839" length="0.032079"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016040"/><mass value="0.01000"/><inertia ixx="4.1163e-06" ixy="0" ixz="0" iyy="4.1163e-06" iyz="0" izz="4.1163e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005422 -0.007623 0.009931" rpy="-0.699737 0.312746 -2.172972"/><geometry><cylinder radius="0.007212" length="0.027286"/></geometry></visual>
    <collision><origin xyz="0.005422 -0.007623 0.009931" rpy="-0.699737 0.312746 -2.172972"/><geometry><cylinder radius="0.007212" length="0.027286"/></geometry></collision>
    <inertial><origin xyz="0.005422 -0.007623 0.009931"/><mass value="0.01000"/><inertia ixx="2.9781e-06" ixy="0" ixz="0" iyy="2.9781e-06" iyz="0" izz="2.9781e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009966" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006585" length="0.019933"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009966" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006585" length="0.019933"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009966"/><mass value="0.01000"/><inertia ixx="1.5893e-06" ixy="0" ixz="0" iyy="1.5893e-06" iyz="0" izz="1.5893e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.007788" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011916 0.011916 0.015576"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007788" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011916 0.011916 0.015576"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007788"/><mass value="0.01000"/><inertia ixx="2.4260e-07" ixy="0" ixz="0" iyy="2.4260e-07" iyz="0" izz="2.4260e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.021994 0.006021 -0.009201" rpy="-2.255596 0.937745 -1.885836"/><geometry><box size="0.015679 0.015679 0.049179"/></geometry></visual>
    <collision><origin xyz="0.021994 0.006021 -0.009201" rpy="-2.255596 0.937745 -1.885836"/><geometry><box size="0.015679 0.015679 0.049179"/></geometry></collision>
    <inertial><origin xyz="0.021994 0.006021 -0.009201"/><mass value="0.01000"/><inertia ixx="2.4186e-06" ixy="0" ixz="0" iyy="2.4186e-06" iyz="0" izz="2.4186e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.006155 -0.016158 -0.005304" rpy="1.960722 -0.689502 0.108222"/><geometry><cylinder radius="0.007212" length="0.036172"/></geometry></visual>
    <collision><origin xyz="0.006155 -0.016158 -0.005304" rpy="1.960722 -0.689502 0.108222"/><geometry><cylinder radius="0.007212" length="0.036172"/></geometry></collision>
    <inertial><origin xyz="0.006155 -0.016158 -0.005304"/><mass value="0.01000"/><inertia ixx="5.2337e-06" ixy="0" ixz="0" iyy="5.2337e-06" iyz="0" izz="5.2337e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.015109 -0.024935 0.010505" rpy="0.996811 0.896580 0.077044"/><geometry><box size="0.015679 0.015679 0.061980"/></geometry></visual>
    <collision><origin xyz="0.015109 -0.024935 0.010505" rpy="0.996811 0.896580 0.077044"/><geometry><box size="0.015679 0.015679 0.061980"/></geometry></collision>
    <inertial><origin xyz="0.015109 -0.024935 0.010505"/><mass value="0.01000"/><inertia ixx="3.8415e-06" ixy="0" ixz="0" iyy="3.8415e-06" iyz="0" izz="3.8415e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.001631 0.004625 -0.001924" rpy="-1.957889 -0.255730 0.441777"/><geometry><cylinder radius="0.007212" length="0.010537"/></geometry></visual>
    <collision><origin xyz="-0.001631 0.004625 -0.001924" rpy="-1.957889 -0.255730 0.441777"/><geometry><cylinder radius="0.007212" length="0.010537"/></geometry></collision>
    <inertial><origin xyz="-0.001631 0.004625 -0.001924"/><mass value="0.01000"/><inertia ixx="4.4409e-07" ixy="0" ixz="0" iyy="4.4409e-07" iyz="0" izz="4.4409e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.015827" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015679 0.015679 0.031654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015827" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015679 0.015679 0.031654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015827"/><mass value="0.01000"/><inertia ixx="1.0020e-06" ixy="0" ixz="0" iyy="1.0020e-06" iyz="0" izz="1.0020e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.010382 -0.006980 0.006701" rpy="-0.650184 -0.935785 1.348861"/><geometry><cylinder radius="0.007212" length="0.028384"/></geometry></visual>
    <collision><origin xyz="-0.010382 -0.006980 0.006701" rpy="-0.650184 -0.935785 1.348861"/><geometry><cylinder radius="0.007212" length="0.028384"/></geometry></collision>
    <inertial><origin xyz="-0.010382 -0.006980 0.006701"/><mass value="0.01000"/><inertia ixx="3.2225e-06" ixy="0" ixz="0" iyy="3.2225e-06" iyz="0" izz="3.2225e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.007649" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006585" length="0.015299"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007649" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006585" length="0.015299"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007649"/><mass value="0.01000"/><inertia ixx="9.3620e-07" ixy="0" ixz="0" iyy="9.3620e-07" iyz="0" izz="9.3620e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.004129 0.000691 -0.003796" rpy="2.415828 0.455532 2.196861"/><geometry><box size="0.011916 0.011916 0.011302"/></geometry></visual>
    <collision><origin xyz="0.004129 0.000691 -0.003796" rpy="2.415828 0.455532 2.196861"/><geometry><box size="0.011916 0.011916 0.011302"/></geometry></collision>
    <inertial><origin xyz="0.004129 0.000691 -0.003796"/><mass value="0.01000"/><inertia ixx="1.4199e-07" ixy="0" ixz="0" iyy="1.4199e-07" iyz="0" izz="1.4199e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.412803 -0.446087 -2.986478"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.975895 -0.769402 -2.064372"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.014831 0.042218 0.002495" rpy="2.293630 0.494313 -2.492009"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.43096" upper="0.76738" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.032079" rpy="-0.654695 -0.408696 2.198557"/>
    <axis xyz="0.538961 0.784129 0.307673"/>
    <limit lower="-0.67589" upper="0.02186" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.010844 -0.015247 0.019862" rpy="-0.699737 0.312746 -2.172972"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84431" upper="-0.02464" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.019933" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11193" upper="0.61192" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.015576" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.033430 0.028091 -0.010092" rpy="1.198453 0.747966 1.319144"/>
    <axis xyz="-0.183312 -0.562491 -0.806226"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.043988 0.012042 -0.018403" rpy="2.570225 0.519592 -1.110450"/>
    <axis xyz="0.767049 0.083337 0.636153"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.012309 -0.032316 -0.010609" rpy="1.960722 -0.689502 0.108222"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.021727 0.023955 -0.031027" rpy="2.936012 0.396109 0.521513"/>
    <axis xyz="0.622433 0.048050 -0.781197"/>
    <limit lower="-0.44429" upper="1.51610" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.030218 -0.049869 0.021010" rpy="-2.951839 0.634229 0.688754"/>
    <axis xyz="0.874594 0.413643 0.252952"/>
    <limit lower="-0.31280" upper="2.19655" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.22901" offset="0.28324"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.003262 0.009251 -0.003848" rpy="-1.957889 -0.255730 0.441777"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.003128 0.009828 -0.043614" rpy="-2.472979 -0.494313 0.649584"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.25405" upper="0.60387" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.031654" rpy="-0.805817 0.820578 -1.378096"/>
    <axis xyz="0.130571 0.578638 0.805065"/>
    <limit lower="0.02622" upper="0.79554" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.020764 -0.013960 0.013402" rpy="-0.650184 -0.935785 1.348861"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17566" upper="0.57179" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.015299" rpy="2.961571 -0.819276 2.450765"/>
    <axis xyz="0.526209 -0.727707 0.439940"/>
    <limit lower="-0.67562" upper="0.12657" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.008258 0.001382 -0.007592" rpy="1.291445 0.614404 -0.028059"/>
  </joint>
</robot>
