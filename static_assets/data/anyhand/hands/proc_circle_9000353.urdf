<?xml version="1.0"?>
<robot name="proc_circle_9000353">
  <link name="post">
    <visual><origin xyz="0.024418 -0.014302 -0.006873" rpy="-1.884868 0.701370 -2.307251"/><geometry><cylinder radius="0.013753" length="0.058242"/></geometry></visual>
    <collision><origin xyz="0.024418 -0.014302 -0.006873" rpy="-1.884868 0.701370 -2.307251"/><geometry><cylinder radius="0.013753" length="0.058242"/></geometry></collision>
    <inertial><origin xyz="0.024418 -0.014302 -0.006873"/><mass value="0.50000"/><inertia ixx="6.7844e-04" ixy="0" ixz="0" iyy="6.7844e-04" iyz="0" izz="6.7844e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.016201 -0.016348 0.010148" rpy="1.117317 -0.400419 0.968624"/><geometry><box size="0.108770 0.108770 0.050308"/></geometry></visual>
    <collision><origin xyz="0.016201 -0.016348 0.010148" rpy="1.117317 -0.400419 0.968624"/><geometry><box size="0.108770 0.108770 0.050308"/></geometry></collision>
    <inertial><origin xyz="0.016201 -0.016348 0.010148"/><mass value="0.30000"/><inertia ixx="3.5493e-04" ixy="0" ixz="0" iyy="3.5493e-04" iyz="0" izz="3.5493e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007102"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007102"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0088e-07" ixy="0" ixz="0" iyy="1.0088e-07" iyz="0" izz="1.0088e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.015460 -0.025146 -0.012115" rpy="3.026480 -1.178604 -0.895084"/><geometry><cylinder radius="0.007102" length="0.063816"/></geometry></visual>
    <collision><origin xyz="0.015460 -0.025146 -0.012115" rpy="3.026480 -1.178604 -0.895084"/><geometry><cylinder radius="0.007102" length="0.063816"/></geometry></collision>
    <inertial><origin xyz="0.015460 -0.025146 -0.012115"/><mass value="0.01000"/><inertia ixx="1.6290e-05" ixy="0" ixz="0" iyy="1.6290e-05" iyz="0" izz="1.6290e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.003570" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006534" length="0.007139"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003570" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006534" length="0.007139"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003570"/><mass value="0.01000"/><inertia ixx="2.0389e-07" ixy="0" ixz="0" iyy="2.0389e-07" iyz="0" izz="2.0389e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003018" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006037"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003018" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006037"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003018"/><mass value="0.00400"/><inertia ixx="5.8311e-08" ixy="0" ixz="0" iyy="5.8311e-08" iyz="0" izz="5.8311e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007102"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007102"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0088e-07" ixy="0" ixz="0" iyy="1.0088e-07" iyz="0" izz="1.0088e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.006595 0.014067 -0.013748" rpy="-2.943171 -0.828568 1.742859"/><geometry><box size="0.014204 0.014204 0.041492"/></geometry></visual>
    <collision><origin xyz="-0.006595 0.014067 -0.013748" rpy="-2.943171 -0.828568 1.742859"/><geometry><box size="0.014204 0.014204 0.041492"/></geometry></collision>
    <inertial><origin xyz="-0.006595 0.014067 -0.013748"/><mass value="0.01000"/><inertia ixx="1.7216e-06" ixy="0" ixz="0" iyy="1.7216e-06" iyz="0" izz="1.7216e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000236 0.001542 -0.012038" rpy="3.131823 0.128474 -1.494869"/><geometry><cylinder radius="0.006534" length="0.024276"/></geometry></visual>
    <collision><origin xyz="-0.000236 0.001542 -0.012038" rpy="3.131823 0.128474 -1.494869"/><geometry><cylinder radius="0.006534" length="0.024276"/></geometry></collision>
    <inertial><origin xyz="-0.000236 0.001542 -0.012038"/><mass value="0.01000"/><inertia ixx="2.3574e-06" ixy="0" ixz="0" iyy="2.3574e-06" iyz="0" izz="2.3574e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.292390 -0.652292 1.437368"/><geometry><sphere radius="0.007102"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.292390 -0.652292 1.437368"/><geometry><sphere radius="0.007102"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0088e-07" ixy="0" ixz="0" iyy="1.0088e-07" iyz="0" izz="1.0088e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.022749 0.010936 -0.008913" rpy="1.911251 -0.076058 -2.045799"/><geometry><cylinder radius="0.007102" length="0.053537"/></geometry></visual>
    <collision><origin xyz="-0.022749 0.010936 -0.008913" rpy="1.911251 -0.076058 -2.045799"/><geometry><cylinder radius="0.007102" length="0.053537"/></geometry></collision>
    <inertial><origin xyz="-0.022749 0.010936 -0.008913"/><mass value="0.01000"/><inertia ixx="1.1465e-05" ixy="0" ixz="0" iyy="1.1465e-05" iyz="0" izz="1.1465e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.002837 0.019449 -0.003777" rpy="-1.908855 -0.965489 0.426243"/><geometry><cylinder radius="0.006534" length="0.040029"/></geometry></visual>
    <collision><origin xyz="-0.002837 0.019449 -0.003777" rpy="-1.908855 -0.965489 0.426243"/><geometry><cylinder radius="0.006534" length="0.040029"/></geometry></collision>
    <inertial><origin xyz="-0.002837 0.019449 -0.003777"/><mass value="0.01000"/><inertia ixx="6.4092e-06" ixy="0" ixz="0" iyy="6.4092e-06" iyz="0" izz="6.4092e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007102"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007102"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0088e-07" ixy="0" ixz="0" iyy="1.0088e-07" iyz="0" izz="1.0088e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.024942" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014204 0.014204 0.049883"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.024942" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014204 0.014204 0.049883"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.024942"/><mass value="0.01000"/><inertia ixx="2.4883e-06" ixy="0" ixz="0" iyy="2.4883e-06" iyz="0" izz="2.4883e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.007385" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006534" length="0.014770"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007385" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006534" length="0.014770"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007385"/><mass value="0.01000"/><inertia ixx="8.7256e-07" ixy="0" ixz="0" iyy="8.7256e-07" iyz="0" izz="8.7256e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001677 0.000982 0.000472" rpy="0.386893 -0.170811 -2.783101"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.050403 -0.050029 -0.013802" rpy="-1.283306 0.012950 -2.354994"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.47540" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.019764 -0.505815 -1.293998"/>
    <axis xyz="-0.239058 0.298228 -0.924073"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.030920 -0.050292 -0.024230" rpy="3.026480 -1.178604 -0.895084"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.007139" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.069172 -0.012032 0.017445" rpy="-0.657412 1.122660 -1.199887"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.47176" upper="0.47176" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.344697 0.323530 1.693164"/>
    <axis xyz="0.115730 -0.665951 -0.736964"/>
    <limit lower="-1.07261" upper="0.30995" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.013191 0.028135 -0.027495" rpy="-0.960410 -0.202557 -2.859007"/>
    <axis xyz="-0.075229 0.988901 0.128121"/>
    <limit lower="-1.31473" upper="0.17118" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.024341 -0.029030 0.061633" rpy="0.165851 1.331903 0.066313"/>
    <axis xyz="0.363005 0.537734 -0.760966"/>
    <limit lower="-0.26434" upper="0.26434" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.561405 1.041178 0.036335"/>
    <axis xyz="0.456019 0.886721 -0.075985"/>
    <limit lower="-1.27340" upper="0.20181" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.045499 0.021871 -0.017825" rpy="-2.492018 -1.074469 -2.361975"/>
    <axis xyz="0.518102 0.235261 0.822328"/>
    <limit lower="-0.14294" upper="1.22785" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.005673 0.038898 -0.007554" rpy="-1.908855 -0.965489 0.426243"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.009894 -0.068470 0.021162" rpy="-0.188962 -1.149296 2.534307"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.45541" upper="0.45541" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.049883" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.000000 -0.000000 0.014770" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
</robot>
