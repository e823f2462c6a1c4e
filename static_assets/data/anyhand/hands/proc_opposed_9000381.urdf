<?xml version="1.0"?>
<robot name="proc_opposed_9000381">
  <link name="palm">
    <visual><origin xyz="-0.002227 0.000064 -0.013874" rpy="-2.985270 -0.030547 1.733468"/><geometry><box size="0.068180 0.098282 0.028103"/></geometry></visual>
    <collision><origin xyz="-0.002227 0.000064 -0.013874" rpy="-2.985270 -0.030547 1.733468"/><geometry><box size="0.068180 0.098282 0.028103"/></geometry></collision>
    <inertial><origin xyz="-0.002227 0.000064 -0.013874"/><mass value="0.30000"/><inertia ixx="2.8978e-04" ixy="0" ixz="0" iyy="2.8978e-04" iyz="0" izz="2.8978e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.001414 -0.032737 -0.003133" rpy="1.938699 1.302961 0.312713"/><geometry><cylinder radius="0.008078" length="0.065834"/></geometry></visual>
    <collision><origin xyz="-0.001414 -0.032737 -0.003133" rpy="1.938699 1.302961 0.312713"/><geometry><cylinder radius="0.008078" length="0.065834"/></geometry></collision>
    <inertial><origin xyz="-0.001414 -0.032737 -0.003133"/><mass value="0.01000"/><inertia ixx="1.7336e-05" ixy="0" ixz="0" iyy="1.7336e-05" iyz="0" izz="1.7336e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014376" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.014376"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014376" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.014376"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014376"/><mass value="0.01000"/><inertia ixx="8.2672e-07" ixy="0" ixz="0" iyy="8.2672e-07" iyz="0" izz="8.2672e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.024662" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008078" length="0.049324"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024662" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008078" length="0.049324"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024662"/><mass value="0.01000"/><inertia ixx="9.7314e-06" ixy="0" ixz="0" iyy="9.7314e-06" iyz="0" izz="9.7314e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.005385 0.000766 0.000417" rpy="1.376085 -1.164951 1.891272"/><geometry><sphere radius="0.007432"/></geometry></visual>
    <collision><origin xyz="0.005385 0.000766 0.000417" rpy="1.376085 -1.164951 1.891272"/><geometry><sphere radius="0.007432"/></geometry></collision>
    <inertial><origin xyz="0.005385 0.000766 0.000417"/><mass value="0.01000"/><inertia ixx="2.2095e-07" ixy="0" ixz="0" iyy="2.2095e-07" iyz="0" izz="2.2095e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003433" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006867"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003433" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006867"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003433"/><mass value="0.00400"/><inertia ixx="7.5441e-08" ixy="0" ixz="0" iyy="7.5441e-08" iyz="0" izz="7.5441e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.036683" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008078" length="0.073366"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036683" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008078" length="0.073366"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036683"/><mass value="0.01000"/><inertia ixx="2.1530e-05" ixy="0" ixz="0" iyy="2.1530e-05" iyz="0" izz="2.1530e-05"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.003433" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006867"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003433" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006867"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003433"/><mass value="0.00400"/><inertia ixx="7.5441e-08" ixy="0" ixz="0" iyy="7.5441e-08" iyz="0" izz="7.5441e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.016455" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016157 0.016157 0.032909"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016455" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016157 0.016157 0.032909"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016455"/><mass value="0.01000"/><inertia ixx="1.0830e-06" ixy="0" ixz="0" iyy="1.0830e-06" iyz="0" izz="1.0830e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.003396 -0.014962 -0.000235" rpy="1.600666 -1.033531 -0.248844"/><geometry><box size="0.014864 0.014864 0.030689"/></geometry></visual>
    <collision><origin xyz="-0.003396 -0.014962 -0.000235" rpy="1.600666 -1.033531 -0.248844"/><geometry><box size="0.014864 0.014864 0.030689"/></geometry></collision>
    <inertial><origin xyz="-0.003396 -0.014962 -0.000235"/><mass value="0.01000"/><inertia ixx="9.4182e-07" ixy="0" ixz="0" iyy="9.4182e-07" iyz="0" izz="9.4182e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 -0.000000 0.013066" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013572 0.013572 0.026133"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013066" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013572 0.013572 0.026133"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013066"/><mass value="0.01000"/><inertia ixx="6.8292e-07" ixy="0" ixz="0" iyy="6.8292e-07" iyz="0" izz="6.8292e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 -0.000000 0.005120" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006140"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005120" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006140"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005120"/><mass value="0.01000"/><inertia ixx="1.5078e-07" ixy="0" ixz="0" iyy="1.5078e-07" iyz="0" izz="1.5078e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.033609 -0.015434 -0.044138" rpy="1.503817 -0.055139 0.415997"/>
    <axis xyz="0.251810 0.081415 -0.964346"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.002828 -0.065474 -0.006266" rpy="1.938699 1.302961 0.312713"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.028753" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.026483 0.027988 -0.042793" rpy="-3.024959 -0.030547 1.733468"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15309" upper="1.22071" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.049324" rpy="1.072371 -1.410319 2.462781"/>
    <axis xyz="-0.124367 0.374694 0.918769"/>
    <limit lower="-0.23433" upper="1.52218" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.20578" offset="0.00027"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.010769 0.001531 0.000833" rpy="1.376085 -1.164951 1.891272"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.038588 -0.027640 -0.032603" rpy="2.782748 0.030547 -1.408125"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.073366" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.045714 0.015782 -0.031258" rpy="2.769049 0.030547 -1.408125"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.032909" rpy="-1.586470 0.223155 -1.037196"/>
    <axis xyz="-0.496024 0.126045 -0.859111"/>
    <limit lower="-0.64254" upper="0.07578" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.006792 -0.029924 -0.000469" rpy="1.600666 -1.033531 -0.248844"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67099" upper="-0.02004" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 -0.000000 0.026133" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72256" upper="0.00523" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.010239" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
