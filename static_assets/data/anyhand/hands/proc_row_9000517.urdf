<?xml version="1.0"?>
<robot name="proc_row_9000517">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.065094" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013028" length="0.130188"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.065094" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013028" length="0.130188"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.065094"/><mass value="0.50000"/><inertia ixx="3.3898e-03" ixy="0" ixz="0" iyy="3.3898e-03" iyz="0" izz="3.3898e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.015242 0.042442 -0.008794" rpy="1.772557 -0.300648 2.736319"/><geometry><cylinder radius="0.047325" length="0.091892"/></geometry></visual>
    <collision><origin xyz="0.015242 0.042442 -0.008794" rpy="1.772557 -0.300648 2.736319"/><geometry><cylinder radius="0.047325" length="0.091892"/></geometry></collision>
    <inertial><origin xyz="0.015242 0.042442 -0.008794"/><mass value="0.30000"/><inertia ixx="1.0133e-03" ixy="0" ixz="0" iyy="1.0133e-03" iyz="0" izz="1.0133e-03"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009355"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009355"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7504e-07" ixy="0" ixz="0" iyy="1.7504e-07" iyz="0" izz="1.7504e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.017131 -0.017584 -0.004730" rpy="2.089077 -1.178901 0.287300"/><geometry><box size="0.018711 0.018711 0.050002"/></geometry></visual>
    <collision><origin xyz="0.017131 -0.017584 -0.004730" rpy="2.089077 -1.178901 0.287300"/><geometry><box size="0.018711 0.018711 0.050002"/></geometry></collision>
    <inertial><origin xyz="0.017131 -0.017584 -0.004730"/><mass value="0.01000"/><inertia ixx="2.5002e-06" ixy="0" ixz="0" iyy="2.5002e-06" iyz="0" izz="2.5002e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013400" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013400"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013400" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013400"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013400"/><mass value="0.01000"/><inertia ixx="7.1822e-07" ixy="0" ixz="0" iyy="7.1822e-07" iyz="0" izz="7.1822e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008505"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008505"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4467e-07" ixy="0" ixz="0" iyy="1.4467e-07" iyz="0" izz="1.4467e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.048417" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017010 0.017010 0.096835"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.048417" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017010 0.017010 0.096835"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.048417"/><mass value="0.01000"/><inertia ixx="9.3770e-06" ixy="0" ixz="0" iyy="9.3770e-06" iyz="0" izz="9.3770e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.027567 -0.049325" rpy="0.074423 -0.352920 -2.780257"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.026704 0.004364 -0.076940" rpy="2.845844 -0.854332 -0.118922"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.83997" upper="0.83997" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.833592 -0.754900 -1.043840"/>
    <axis xyz="-0.366286 -0.108228 -0.924187"/>
    <limit lower="-1.50582" upper="0.08295" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.034262 -0.035168 -0.009461" rpy="2.089077 -1.178901 0.287300"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.43632" upper="0.15439" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.026800" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.031843 0.094160 -0.025355" rpy="1.762845 -0.306829 2.768788"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.39693" upper="0.39693" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18657" upper="-0.01405" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.096835" rpy="0.833233 0.520420 2.060966"/>
  </joint>
</robot>
