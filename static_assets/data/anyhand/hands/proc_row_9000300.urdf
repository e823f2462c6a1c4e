<?xml version="1.0"?>
<robot name="proc_row_9000300">
  <link name="palm">
    <visual><origin xyz="0.018212 0.015216 -0.044150" rpy="2.801279 -0.364212 1.478432"/><geometry><box size="0.093771 0.019490 0.100249"/></geometry></visual>
    <collision><origin xyz="0.018212 0.015216 -0.044150" rpy="2.801279 -0.364212 1.478432"/><geometry><box size="0.093771 0.019490 0.100249"/></geometry></collision>
    <inertial><origin xyz="0.018212 0.015216 -0.044150"/><mass value="0.30000"/><inertia ixx="3.0150e-04" ixy="0" ixz="0" iyy="3.0150e-04" iyz="0" izz="3.0150e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.001315 -0.005593 -0.003998" rpy="-2.395063 -0.679116 -2.776054"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.001315 -0.005593 -0.003998" rpy="-2.395063 -0.679116 -2.776054"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.001315 -0.005593 -0.003998"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.023230 -0.001472 -0.009579" rpy="-2.411835 -1.034921 -0.868437"/><geometry><cylinder radius="0.009304" length="0.050341"/></geometry></visual>
    <collision><origin xyz="0.023230 -0.001472 -0.009579" rpy="-2.411835 -1.034921 -0.868437"/><geometry><cylinder radius="0.009304" length="0.050341"/></geometry></collision>
    <inertial><origin xyz="0.023230 -0.001472 -0.009579"/><mass value="0.01000"/><inertia ixx="1.0137e-05" ixy="0" ixz="0" iyy="1.0137e-05" iyz="0" izz="1.0137e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000731 0.010396 -0.000074" rpy="1.581296 0.830434 3.079118"/><geometry><sphere radius="0.010422"/></geometry></visual>
    <collision><origin xyz="0.000731 0.010396 -0.000074" rpy="1.581296 0.830434 3.079118"/><geometry><sphere radius="0.010422"/></geometry></collision>
    <inertial><origin xyz="0.000731 0.010396 -0.000074"/><mass value="0.01000"/><inertia ixx="4.3448e-07" ixy="0" ixz="0" iyy="4.3448e-07" iyz="0" izz="4.3448e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008458"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008458"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4308e-07" ixy="0" ixz="0" iyy="1.4308e-07" iyz="0" izz="1.4308e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000860 0.007815 0.009877" rpy="-0.435569 -0.529701 -0.716850"/><geometry><box size="0.016916 0.016916 0.025248"/></geometry></visual>
    <collision><origin xyz="-0.000860 0.007815 0.009877" rpy="-0.435569 -0.529701 -0.716850"/><geometry><box size="0.016916 0.016916 0.025248"/></geometry></collision>
    <inertial><origin xyz="-0.000860 0.007815 0.009877"/><mass value="0.01000"/><inertia ixx="6.3745e-07" ixy="0" ixz="0" iyy="6.3745e-07" iyz="0" izz="6.3745e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.007340" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015563 0.015563 0.014679"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007340" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015563 0.015563 0.014679"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007340"/><mass value="0.01000"/><inertia ixx="2.4220e-07" ixy="0" ixz="0" iyy="2.4220e-07" iyz="0" izz="2.4220e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007066" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007105" length="0.014131"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007066" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007105" length="0.014131"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007066"/><mass value="0.01000"/><inertia ixx="7.9879e-07" ixy="0" ixz="0" iyy="7.9879e-07" iyz="0" izz="7.9879e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000379 -0.005463 0.000952" rpy="1.393403 0.242537 -0.112281"/><geometry><cylinder radius="0.006428" length="0.011116"/></geometry></visual>
    <collision><origin xyz="-0.000379 -0.005463 0.000952" rpy="1.393403 0.242537 -0.112281"/><geometry><cylinder radius="0.006428" length="0.011116"/></geometry></collision>
    <inertial><origin xyz="-0.000379 -0.005463 0.000952"/><mass value="0.01000"/><inertia ixx="4.9428e-07" ixy="0" ixz="0" iyy="4.9428e-07" iyz="0" izz="4.9428e-07"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.019967 0.007129 -0.023451" rpy="2.860425 1.118524 -1.563536"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="0.037086 0.041670 -0.000517" rpy="2.236946 -0.092856 0.714007"/>
    <axis xyz="0.329854 -0.389747 0.859822"/>
    <limit lower="0.03306" upper="1.21912" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.046460 -0.002944 -0.019158" rpy="-2.743210 0.362913 1.582692"/>
    <axis xyz="-0.673239 0.042115 -0.738224"/>
    <limit lower="0.05431" upper="1.07832" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.001463 0.020792 -0.000148" rpy="-1.166979 0.007206 -1.590358"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.056057 -0.031165 0.051057" rpy="-0.853262 -0.710381 -2.730772"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.25920" upper="0.25920" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.669380 0.068192 0.860469"/>
    <axis xyz="-0.650566 0.566975 -0.505276"/>
    <limit lower="-0.62792" upper="0.04813" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.001720 0.015630 0.019753" rpy="-0.435569 -0.529701 -0.716850"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86151" upper="-0.03131" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.014679" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06402" upper="0.66402" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.014131" rpy="-1.398242 0.068226 0.258132"/>
    <axis xyz="0.964619 -0.108766 -0.240166"/>
    <limit lower="-0.01822" upper="0.84527" effort="2" velocity="4"/>
  </joint>
</robot>
