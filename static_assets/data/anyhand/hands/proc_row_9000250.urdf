<?xml version="1.0"?>
<robot name="proc_row_9000250">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.022837 -0.032179 0.032988" rpy="-0.861653 -0.173679 2.377199"/><geometry><box size="0.070563 0.023199 0.102863"/></geometry></visual>
    <collision><origin xyz="-0.022837 -0.032179 0.032988" rpy="-0.861653 -0.173679 2.377199"/><geometry><box size="0.070563 0.023199 0.102863"/></geometry></collision>
    <inertial><origin xyz="-0.022837 -0.032179 0.032988"/><mass value="0.30000"/><inertia ixx="3.1743e-04" ixy="0" ixz="0" iyy="3.1743e-04" iyz="0" izz="3.1743e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010170"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010170"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0687e-07" ixy="0" ixz="0" iyy="2.0687e-07" iyz="0" izz="2.0687e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.016695" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010170" length="0.033390"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016695" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010170" length="0.033390"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016695"/><mass value="0.01000"/><inertia ixx="4.4595e-06" ixy="0" ixz="0" iyy="4.4595e-06" iyz="0" izz="4.4595e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.005845 -0.014270 0.003818" rpy="1.311336 -0.357368 0.481328"/><geometry><box size="0.018713 0.018713 0.031773"/></geometry></visual>
    <collision><origin xyz="0.005845 -0.014270 0.003818" rpy="1.311336 -0.357368 0.481328"/><geometry><box size="0.018713 0.018713 0.031773"/></geometry></collision>
    <inertial><origin xyz="0.005845 -0.014270 0.003818"/><mass value="0.01000"/><inertia ixx="1.0095e-06" ixy="0" ixz="0" iyy="1.0095e-06" iyz="0" izz="1.0095e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.005281 0.001421 0.009019" rpy="0.004570 0.545043 2.887619"/><geometry><box size="0.017086 0.017086 0.021094"/></geometry></visual>
    <collision><origin xyz="-0.005281 0.001421 0.009019" rpy="0.004570 0.545043 2.887619"/><geometry><box size="0.017086 0.017086 0.021094"/></geometry></collision>
    <inertial><origin xyz="-0.005281 0.001421 0.009019"/><mass value="0.01000"/><inertia ixx="4.4497e-07" ixy="0" ixz="0" iyy="4.4497e-07" iyz="0" izz="4.4497e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017345" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018491 0.018491 0.034690"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017345" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018491 0.018491 0.034690"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017345"/><mass value="0.01000"/><inertia ixx="1.2034e-06" ixy="0" ixz="0" iyy="1.2034e-06" iyz="0" izz="1.2034e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.013749 0.006366 -0.006389" rpy="-2.021175 -0.467642 1.351800"/><geometry><cylinder radius="0.008506" length="0.032886"/></geometry></visual>
    <collision><origin xyz="-0.013749 0.006366 -0.006389" rpy="-2.021175 -0.467642 1.351800"/><geometry><cylinder radius="0.008506" length="0.032886"/></geometry></collision>
    <inertial><origin xyz="-0.013749 0.006366 -0.006389"/><mass value="0.01000"/><inertia ixx="4.3259e-06" ixy="0" ixz="0" iyy="4.3259e-06" iyz="0" izz="4.3259e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.001535 0.001927 -0.006029" rpy="-2.962905 0.346297 -1.754470"/><geometry><box size="0.015533 0.015533 0.013026"/></geometry></visual>
    <collision><origin xyz="0.001535 0.001927 -0.006029" rpy="-2.962905 0.346297 -1.754470"/><geometry><box size="0.015533 0.015533 0.013026"/></geometry></collision>
    <inertial><origin xyz="0.001535 0.001927 -0.006029"/><mass value="0.01000"/><inertia ixx="2.4126e-07" ixy="0" ixz="0" iyy="2.4126e-07" iyz="0" izz="2.4126e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.018996 0.016362 -0.004414" rpy="-1.746239 0.115182 0.839396"/><geometry><cylinder radius="0.009246" length="0.050913"/></geometry></visual>
    <collision><origin xyz="-0.018996 0.016362 -0.004414" rpy="-1.746239 0.115182 0.839396"/><geometry><cylinder radius="0.009246" length="0.050913"/></geometry></collision>
    <inertial><origin xyz="-0.018996 0.016362 -0.004414"/><mass value="0.01000"/><inertia ixx="1.0369e-05" ixy="0" ixz="0" iyy="1.0369e-05" iyz="0" izz="1.0369e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009007" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017012 0.017012 0.018015"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009007" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017012 0.017012 0.018015"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009007"/><mass value="0.01000"/><inertia ixx="3.2453e-07" ixy="0" ixz="0" iyy="3.2453e-07" iyz="0" izz="3.2453e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.006671" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007766"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006671" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007766"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006671"/><mass value="0.01000"/><inertia ixx="2.4126e-07" ixy="0" ixz="0" iyy="2.4126e-07" iyz="0" izz="2.4126e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.078472 -0.013114 0.044805" rpy="1.143708 0.279419 1.167320"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.024472 -0.029685 0.037152" rpy="-1.110426 0.772850 -1.570388"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.70302" upper="0.70302" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07577" upper="0.87309" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.033390" rpy="-1.309349 -0.376761 -0.466794"/>
    <axis xyz="-0.830380 -0.433707 -0.349809"/>
    <limit lower="-0.68366" upper="0.02902" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.64569" offset="-0.06991"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.011689 -0.028540 0.007637" rpy="-1.534761 0.693767 3.046772"/>
    <axis xyz="0.827675 -0.214847 0.518455"/>
    <limit lower="-1.15785" upper="-0.27726" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.82266" offset="-0.38959"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.010561 0.002841 0.018038" rpy="0.004570 0.545043 2.887619"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.037324 -0.085440 0.068725" rpy="-0.874249 -0.226310 2.440561"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.36558" upper="-0.03795" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.034690" rpy="2.358051 0.990225 1.209429"/>
    <axis xyz="-0.193925 -0.871314 -0.450783"/>
    <limit lower="-1.08191" upper="0.07164" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.027498 0.012731 -0.012778" rpy="-1.130574 -0.643025 -2.693284"/>
    <axis xyz="-0.171800 -0.924814 -0.339417"/>
    <limit lower="0.01482" upper="0.89873" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.065499 -0.058385 0.075612" rpy="0.831721 0.459927 1.693496"/>
    <axis xyz="-0.663487 -0.739308 0.114927"/>
    <limit lower="-0.67335" upper="-0.07335" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.037992 0.032724 -0.008828" rpy="-1.746239 0.115182 0.839396"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92227" upper="0.10194" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.018015" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81136" upper="0.02304" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.013342" rpy="0.318963 -0.323921 -1.007546"/>
  </joint>
</robot>
