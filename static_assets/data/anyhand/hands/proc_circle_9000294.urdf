<?xml version="1.0"?>
<robot name="proc_circle_9000294">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.029606" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.092089 0.092089 0.059212"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029606" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.092089 0.092089 0.059212"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029606"/><mass value="0.30000"/><inertia ixx="2.5441e-04" ixy="0" ixz="0" iyy="2.5441e-04" iyz="0" izz="2.5441e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.041726" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010506" length="0.083452"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.041726" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010506" length="0.083452"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.041726"/><mass value="0.01000"/><inertia ixx="2.7857e-05" ixy="0" ixz="0" iyy="2.7857e-05" iyz="0" izz="2.7857e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.024247" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010506" length="0.048494"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024247" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010506" length="0.048494"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024247"/><mass value="0.01000"/><inertia ixx="9.4066e-06" ixy="0" ixz="0" iyy="9.4066e-06" iyz="0" izz="9.4066e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.006281" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009666"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006281" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009666"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006281"/><mass value="0.01000"/><inertia ixx="3.7371e-07" ixy="0" ixz="0" iyy="3.7371e-07" iyz="0" izz="3.7371e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.014767 0.025583 0.071719" rpy="-0.261717 -0.000000 -0.523496"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.69982" upper="0.22081" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.083452" rpy="-0.737142 -0.445959 -1.420896"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.019575 -0.022121 0.071719" rpy="-0.163910 -0.000000 2.417178"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.048494" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.012562" rpy="-3.120718 0.467462 0.056957"/>
  </joint>
</robot>
