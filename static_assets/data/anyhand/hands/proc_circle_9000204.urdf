<?xml version="1.0"?>
<robot name="proc_circle_9000204">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.056629" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017553" length="0.113258"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.056629" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017553" length="0.113258"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.056629"/><mass value="0.50000"/><inertia ixx="2.5655e-03" ixy="0" ixz="0" iyy="2.5655e-03" iyz="0" izz="2.5655e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018869" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.111971 0.111971 0.037738"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018869" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.111971 0.111971 0.037738"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018869"/><mass value="0.30000"/><inertia ixx="3.7613e-04" ixy="0" ixz="0" iyy="3.7613e-04" iyz="0" izz="3.7613e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009972"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009972"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9887e-07" ixy="0" ixz="0" iyy="1.9887e-07" iyz="0" izz="1.9887e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.021851" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009972" length="0.043701"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.021851" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009972" length="0.043701"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.021851"/><mass value="0.01000"/><inertia ixx="7.6392e-06" ixy="0" ixz="0" iyy="7.6392e-06" iyz="0" izz="7.6392e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.020555" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009174" length="0.041111"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020555" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009174" length="0.041111"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020555"/><mass value="0.01000"/><inertia ixx="6.7604e-06" ixy="0" ixz="0" iyy="6.7604e-06" iyz="0" izz="6.7604e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009972"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009972"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9887e-07" ixy="0" ixz="0" iyy="1.9887e-07" iyz="0" izz="1.9887e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.038051" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019943 0.019943 0.076102"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038051" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019943 0.019943 0.076102"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038051"/><mass value="0.01000"/><inertia ixx="5.7916e-06" ixy="0" ixz="0" iyy="5.7916e-06" iyz="0" izz="5.7916e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.010011" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018348 0.018348 0.020022"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010011" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018348 0.018348 0.020022"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010011"/><mass value="0.01000"/><inertia ixx="4.0089e-07" ixy="0" ixz="0" iyy="4.0089e-07" iyz="0" izz="4.0089e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009972"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009972"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9887e-07" ixy="0" ixz="0" iyy="1.9887e-07" iyz="0" izz="1.9887e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.031191 -0.017450 0.019808" rpy="0.923856 -0.636405 -0.638743"/><geometry><box size="0.019943 0.019943 0.081725"/></geometry></visual>
    <collision><origin xyz="-0.031191 -0.017450 0.019808" rpy="0.923856 -0.636405 -0.638743"/><geometry><box size="0.019943 0.019943 0.081725"/></geometry></collision>
    <inertial><origin xyz="-0.031191 -0.017450 0.019808"/><mass value="0.01000"/><inertia ixx="6.6789e-06" ixy="0" ixz="0" iyy="6.6789e-06" iyz="0" izz="6.6789e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.068872 -0.593528 -1.653658"/><geometry><sphere radius="0.009972"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.068872 -0.593528 -1.653658"/><geometry><sphere radius="0.009972"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9887e-07" ixy="0" ixz="0" iyy="1.9887e-07" iyz="0" izz="1.9887e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.024498" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019943 0.019943 0.048997"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024498" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019943 0.019943 0.048997"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024498"/><mass value="0.01000"/><inertia ixx="2.4007e-06" ixy="0" ixz="0" iyy="2.4007e-06" iyz="0" izz="2.4007e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.010932" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.018348 0.018348 0.021864"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010932" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.018348 0.018348 0.021864"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010932"/><mass value="0.01000"/><inertia ixx="4.7805e-07" ixy="0" ixz="0" iyy="4.7805e-07" iyz="0" izz="4.7805e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.003150 -0.000777 0.002625" rpy="0.702824 -0.601512 -0.739946"/><geometry><cylinder radius="0.008376" length="0.008346"/></geometry></visual>
    <collision><origin xyz="-0.003150 -0.000777 0.002625" rpy="0.702824 -0.601512 -0.739946"/><geometry><cylinder radius="0.008376" length="0.008346"/></geometry></collision>
    <inertial><origin xyz="-0.003150 -0.000777 0.002625"/><mass value="0.01000"/><inertia ixx="2.8064e-07" ixy="0" ixz="0" iyy="2.8064e-07" iyz="0" izz="2.8064e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.010230 -0.038684 0.049710" rpy="-0.070060 0.000000 -2.883052"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.45325" upper="0.45325" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.043701" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.041111" rpy="-1.567497 -0.120078 2.107908"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.039637 0.005482 0.049710" rpy="-0.215389 0.000000 -1.433357"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.44125" upper="0.44125" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.43366" upper="1.26885" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.076102" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11252" upper="1.24506" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.020022" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.011027 0.038465 0.049710" rpy="-0.271899 0.000000 0.279191"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.29683" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.722200 0.868421 -0.033090"/>
    <axis xyz="0.645679 -0.479476 0.594308"/>
    <limit lower="-0.49132" upper="1.46662" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.062381 -0.034901 0.039616" rpy="0.923856 -0.636405 -0.638743"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.036617 -0.016133 0.049710" rpy="0.508099 -0.901389 -2.615797"/>
    <axis xyz="0.895921 0.195600 0.398830"/>
    <limit lower="-0.39167" upper="0.39167" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.068872 -0.593528 -1.653658"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84026" upper="0.40460" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.048997" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79701" upper="0.05212" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.021864" rpy="-0.287796 0.855185 0.381614"/>
    <axis xyz="-0.608883 0.555904 -0.565890"/>
    <limit lower="-0.80351" upper="-0.02094" effort="2" velocity="4"/>
  </joint>
</robot>
