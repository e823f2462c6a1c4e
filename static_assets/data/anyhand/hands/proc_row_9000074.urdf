<?xml version="1.0"?>
<robot name="proc_row_9000074">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.006663 0.028390 -0.010300" rpy="1.953293 0.468418 -2.731383"/><geometry><box size="0.067866 0.019936 0.061854"/></geometry></visual>
    <collision><origin xyz="-0.006663 0.028390 -0.010300" rpy="1.953293 0.468418 -2.731383"/><geometry><box size="0.067866 0.019936 0.061854"/></geometry></collision>
    <inertial><origin xyz="-0.006663 0.028390 -0.010300"/><mass value="0.30000"/><inertia ixx="1.3817e-04" ixy="0" ixz="0" iyy="1.3817e-04" iyz="0" izz="1.3817e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.000407 0.003622 0.001649" rpy="0.685128 -1.009515 -2.226506"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.000407 0.003622 0.001649" rpy="0.685128 -1.009515 -2.226506"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.000407 0.003622 0.001649"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014037" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008255" length="0.028074"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014037" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008255" length="0.028074"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014037"/><mass value="0.01000"/><inertia ixx="3.1526e-06" ixy="0" ixz="0" iyy="3.1526e-06" iyz="0" izz="3.1526e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.005252 -0.001596 -0.007785" rpy="2.595716 0.296944 1.724739"/><geometry><cylinder radius="0.007595" length="0.019051"/></geometry></visual>
    <collision><origin xyz="0.005252 -0.001596 -0.007785" rpy="2.595716 0.296944 1.724739"/><geometry><cylinder radius="0.007595" length="0.019051"/></geometry></collision>
    <inertial><origin xyz="0.005252 -0.001596 -0.007785"/><mass value="0.01000"/><inertia ixx="1.4518e-06" ixy="0" ixz="0" iyy="1.4518e-06" iyz="0" izz="1.4518e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.002343 0.006867 -0.004882" rpy="2.183105 0.240340 -2.647129"/><geometry><sphere radius="0.008745"/></geometry></visual>
    <collision><origin xyz="-0.002343 0.006867 -0.004882" rpy="2.183105 0.240340 -2.647129"/><geometry><sphere radius="0.008745"/></geometry></collision>
    <inertial><origin xyz="-0.002343 0.006867 -0.004882"/><mass value="0.01000"/><inertia ixx="3.0588e-07" ixy="0" ixz="0" iyy="3.0588e-07" iyz="0" izz="3.0588e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.009640" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007505" length="0.019280"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009640" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007505" length="0.019280"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009640"/><mass value="0.01000"/><inertia ixx="1.4869e-06" ixy="0" ixz="0" iyy="1.4869e-06" iyz="0" izz="1.4869e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.008992" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013809 0.013809 0.017983"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008992" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013809 0.013809 0.017983"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008992"/><mass value="0.01000"/><inertia ixx="3.2340e-07" ixy="0" ixz="0" iyy="3.2340e-07" iyz="0" izz="3.2340e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.005175 0.005209 0.001734" rpy="1.024217 1.112892 -2.859003"/><geometry><cylinder radius="0.006304" length="0.015089"/></geometry></visual>
    <collision><origin xyz="-0.005175 0.005209 0.001734" rpy="1.024217 1.112892 -2.859003"/><geometry><cylinder radius="0.006304" length="0.015089"/></geometry></collision>
    <inertial><origin xyz="-0.005175 0.005209 0.001734"/><mass value="0.01000"/><inertia ixx="9.1071e-07" ixy="0" ixz="0" iyy="9.1071e-07" iyz="0" izz="9.1071e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.003476 -0.001854 -0.000116" rpy="-1.607293 -0.631052 2.082462"/><geometry><cylinder radius="0.005704" length="0.007882"/></geometry></visual>
    <collision><origin xyz="-0.003476 -0.001854 -0.000116" rpy="-1.607293 -0.631052 2.082462"/><geometry><cylinder radius="0.005704" length="0.007882"/></geometry></collision>
    <inertial><origin xyz="-0.003476 -0.001854 -0.000116"/><mass value="0.01000"/><inertia ixx="2.4853e-07" ixy="0" ixz="0" iyy="2.4853e-07" iyz="0" izz="2.4853e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.030499" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007505" length="0.060997"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030499" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007505" length="0.060997"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030499"/><mass value="0.01000"/><inertia ixx="1.4883e-05" ixy="0" ixz="0" iyy="1.4883e-05" iyz="0" izz="1.4883e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.019571" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013809 0.013809 0.039141"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019571" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013809 0.013809 0.039141"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019571"/><mass value="0.01000"/><inertia ixx="1.5320e-06" ixy="0" ixz="0" iyy="1.5320e-06" iyz="0" izz="1.5320e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.017336 0.073790 -0.076376" rpy="-2.411764 0.506627 -0.034695"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.009310 0.018781 0.002071" rpy="1.493961 -0.384811 -0.971980"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.035567 0.018776 -0.010579" rpy="1.386508 -1.225187 1.996916"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06706" upper="0.93810" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.028074" rpy="-2.939426 -0.584010 1.747469"/>
    <axis xyz="0.146625 -0.944927 0.292599"/>
    <limit lower="-0.95781" upper="0.19243" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.010504 -0.003191 -0.015570" rpy="-0.316651 -0.251217 -1.982028"/>
    <axis xyz="-0.854923 -0.460920 -0.238033"/>
    <limit lower="-0.19322" upper="0.62241" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.62216" offset="-0.02350"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000647 0.072851 -0.013882" rpy="1.981168 0.444661 -2.668174"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06248" upper="0.74270" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.019280" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03919" upper="0.96069" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.11762" offset="0.08064"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.017983" rpy="1.249523 0.755906 -2.193746"/>
    <axis xyz="-0.424535 -0.123268 -0.896981"/>
    <limit lower="-0.09028" upper="0.95077" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.16875" offset="0.03274"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.010350 0.010418 0.003467" rpy="-2.571740 -0.054986 -0.387213"/>
    <axis xyz="0.395331 -0.704003 -0.589994"/>
    <limit lower="-0.94823" upper="-0.20475" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.79917" offset="-0.30468"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.031662 0.058247 -0.033235" rpy="1.963404 0.460177 -2.708805"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.060997" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
</robot>
