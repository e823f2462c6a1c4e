<?xml version="1.0"?>
<robot name="proc_row_9000506">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.049574" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.044982" length="0.099147"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.049574" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.044982" length="0.099147"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.049574"/><mass value="0.30000"/><inertia ixx="1.1796e-03" ixy="0" ixz="0" iyy="1.1796e-03" iyz="0" izz="1.1796e-03"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.001893 -0.000935 0.003398" rpy="0.181233 -0.528548 0.110427"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.001893 -0.000935 0.003398" rpy="0.181233 -0.528548 0.110427"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.001893 -0.000935 0.003398"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.005512 -0.001263 0.015635" rpy="-0.124681 0.324711 2.992614"/><geometry><cylinder radius="0.010043" length="0.033252"/></geometry></visual>
    <collision><origin xyz="-0.005512 -0.001263 0.015635" rpy="-0.124681 0.324711 2.992614"/><geometry><cylinder radius="0.010043" length="0.033252"/></geometry></collision>
    <inertial><origin xyz="-0.005512 -0.001263 0.015635"/><mass value="0.01000"/><inertia ixx="4.4227e-06" ixy="0" ixz="0" iyy="4.4227e-06" iyz="0" izz="4.4227e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.014535" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009239" length="0.029070"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014535" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009239" length="0.029070"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014535"/><mass value="0.01000"/><inertia ixx="3.3802e-06" ixy="0" ixz="0" iyy="3.3802e-06" iyz="0" izz="3.3802e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000310 0.002548 0.012639" rpy="0.191434 -0.059439 -2.965367"/><geometry><sphere radius="0.012896"/></geometry></visual>
    <collision><origin xyz="0.000310 0.002548 0.012639" rpy="0.191434 -0.059439 -2.965367"/><geometry><sphere radius="0.012896"/></geometry></collision>
    <inertial><origin xyz="0.000310 0.002548 0.012639"/><mass value="0.01000"/><inertia ixx="6.6527e-07" ixy="0" ixz="0" iyy="6.6527e-07" iyz="0" izz="6.6527e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.004268" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008536"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004268" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008536"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004268"/><mass value="0.00400"/><inertia ixx="1.1659e-07" ixy="0" ixz="0" iyy="1.1659e-07" iyz="0" izz="1.1659e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009130"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009130"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6671e-07" ixy="0" ixz="0" iyy="1.6671e-07" iyz="0" izz="1.6671e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.027445 -0.008703 0.036129" rpy="0.319195 0.602975 0.220589"/><geometry><cylinder radius="0.009130" length="0.092396"/></geometry></visual>
    <collision><origin xyz="0.027445 -0.008703 0.036129" rpy="0.319195 0.602975 0.220589"/><geometry><cylinder radius="0.009130" length="0.092396"/></geometry></collision>
    <inertial><origin xyz="0.027445 -0.008703 0.036129"/><mass value="0.01000"/><inertia ixx="3.4148e-05" ixy="0" ixz="0" iyy="3.4148e-05" iyz="0" izz="3.4148e-05"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.044982 0.029744" rpy="-1.730286 -0.200069 -0.503811"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.040552 -0.063558 0.032542" rpy="1.451963 -0.108252 -0.518873"/>
    <axis xyz="-0.937245 0.140671 -0.319035"/>
    <limit lower="-0.12023" upper="1.12572" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.011023 -0.002527 0.031270" rpy="-0.124681 0.324711 2.992614"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87759" upper="0.05259" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.029070" rpy="0.198910 -0.024061 2.957258"/>
    <axis xyz="0.982774 0.175005 -0.059404"/>
    <limit lower="-0.98946" upper="0.02163" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.000621 0.005095 0.025277" rpy="0.191434 -0.059439 -2.965367"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.001482 0.110277" rpy="0.000000 0.089090 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.20511" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.236382 -0.636102 -0.042414"/>
    <axis xyz="-0.803694 -0.180219 0.567095"/>
    <limit lower="-1.34390" upper="-0.02405" effort="2" velocity="4"/>
  </joint>
</robot>
