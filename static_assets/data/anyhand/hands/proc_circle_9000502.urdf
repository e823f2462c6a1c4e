<?xml version="1.0"?>
<robot name="proc_circle_9000502">
  <link name="palm">
    <visual><origin xyz="-0.019915 -0.010050 0.005385" rpy="-1.306585 0.454176 2.156282"/><geometry><box size="0.108561 0.108561 0.045895"/></geometry></visual>
    <collision><origin xyz="-0.019915 -0.010050 0.005385" rpy="-1.306585 0.454176 2.156282"/><geometry><box size="0.108561 0.108561 0.045895"/></geometry></collision>
    <inertial><origin xyz="-0.019915 -0.010050 0.005385"/><mass value="0.30000"/><inertia ixx="3.5356e-04" ixy="0" ixz="0" iyy="3.5356e-04" iyz="0" izz="3.5356e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="2.136001 -1.287940 0.377245"/><geometry><sphere radius="0.008682"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="2.136001 -1.287940 0.377245"/><geometry><sphere radius="0.008682"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5075e-07" ixy="0" ixz="0" iyy="1.5075e-07" iyz="0" izz="1.5075e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.002468 -0.011875 0.021532" rpy="0.290868 -0.428747 0.741820"/><geometry><cylinder radius="0.008682" length="0.049425"/></geometry></visual>
    <collision><origin xyz="-0.002468 -0.011875 0.021532" rpy="0.290868 -0.428747 0.741820"/><geometry><cylinder radius="0.008682" length="0.049425"/></geometry></collision>
    <inertial><origin xyz="-0.002468 -0.011875 0.021532"/><mass value="0.01000"/><inertia ixx="9.7712e-06" ixy="0" ixz="0" iyy="9.7712e-06" iyz="0" izz="9.7712e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.001077 0.007131 0.006596" rpy="0.829889 0.010259 2.982357"/><geometry><cylinder radius="0.007987" length="0.019547"/></geometry></visual>
    <collision><origin xyz="0.001077 0.007131 0.006596" rpy="0.829889 0.010259 2.982357"/><geometry><cylinder radius="0.007987" length="0.019547"/></geometry></collision>
    <inertial><origin xyz="0.001077 0.007131 0.006596"/><mass value="0.01000"/><inertia ixx="1.5284e-06" ixy="0" ixz="0" iyy="1.5284e-06" iyz="0" izz="1.5284e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000377 -0.006325 -0.006398" rpy="-2.558619 -0.552737 -2.409621"/><geometry><sphere radius="0.009005"/></geometry></visual>
    <collision><origin xyz="0.000377 -0.006325 -0.006398" rpy="-2.558619 -0.552737 -2.409621"/><geometry><sphere radius="0.009005"/></geometry></collision>
    <inertial><origin xyz="0.000377 -0.006325 -0.006398"/><mass value="0.01000"/><inertia ixx="3.2437e-07" ixy="0" ixz="0" iyy="3.2437e-07" iyz="0" izz="3.2437e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008682"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008682"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5075e-07" ixy="0" ixz="0" iyy="1.5075e-07" iyz="0" izz="1.5075e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.029562" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017364 0.017364 0.059124"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029562" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017364 0.017364 0.059124"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029562"/><mass value="0.01000"/><inertia ixx="3.4957e-06" ixy="0" ixz="0" iyy="3.4957e-06" iyz="0" izz="3.4957e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.012916" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.012916"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.012916" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.012916"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.012916"/><mass value="0.01000"/><inertia ixx="6.6729e-07" ixy="0" ixz="0" iyy="6.6729e-07" iyz="0" izz="6.6729e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008682"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008682"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.5075e-07" ixy="0" ixz="0" iyy="1.5075e-07" iyz="0" izz="1.5075e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.043825" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008682" length="0.087650"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.043825" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008682" length="0.087650"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.043825"/><mass value="0.01000"/><inertia ixx="3.0730e-05" ixy="0" ixz="0" iyy="3.0730e-05" iyz="0" izz="3.0730e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.068765 0.006058 -0.001904" rpy="0.447473 -0.614547 -2.404938"/>
    <axis xyz="-0.789214 0.595648 0.149482"/>
    <limit lower="-0.41993" upper="0.41993" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.183176 -0.506962 0.955839"/>
    <axis xyz="-0.670511 -0.614478 -0.415731"/>
    <limit lower="-1.16451" upper="0.15029" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.004936 -0.023749 0.043063" rpy="0.597425 0.351529 -2.248716"/>
    <axis xyz="-0.987297 0.158555 -0.010259"/>
    <limit lower="-0.12972" upper="0.82675" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.002153 0.014262 0.013193" rpy="-2.959908 0.565126 0.554090"/>
    <axis xyz="0.633091 0.568816 -0.525019"/>
    <limit lower="-0.93387" upper="-0.10504" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-0.76199" offset="-0.25389"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000754 -0.012651 -0.012796" rpy="-2.558619 -0.552737 -2.409621"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.036689 -0.058397 -0.003568" rpy="-1.162473 1.063476 2.487429"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.41993" upper="0.41993" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13739" upper="0.33805" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.059124" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.58983" upper="0.10967" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.08408" offset="-0.30681"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.025832" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.039481 -0.023269 0.051660" rpy="1.058744 0.073386 -1.121197"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.41993" upper="0.41993" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15029" upper="1.16451" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.087650" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
