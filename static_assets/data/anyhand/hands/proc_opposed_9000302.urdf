<?xml version="1.0"?>
<robot name="proc_opposed_9000302">
  <link name="post">
    <visual><origin xyz="0.045764 -0.005506 0.020460" rpy="-0.468494 -1.098760 -2.744619"/><geometry><cylinder radius="0.012864" length="0.100863"/></geometry></visual>
    <collision><origin xyz="0.045764 -0.005506 0.020460" rpy="-0.468494 -1.098760 -2.744619"/><geometry><cylinder radius="0.012864" length="0.100863"/></geometry></collision>
    <inertial><origin xyz="0.045764 -0.005506 0.020460"/><mass value="0.50000"/><inertia ixx="2.0347e-03" ixy="0" ixz="0" iyy="2.0347e-03" iyz="0" izz="2.0347e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018657" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.052106 0.093977 0.037315"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018657" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.052106 0.093977 0.037315"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018657"/><mass value="0.30000"/><inertia ixx="2.6495e-04" ixy="0" ixz="0" iyy="2.6495e-04" iyz="0" izz="2.6495e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007597"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007597"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1543e-07" ixy="0" ixz="0" iyy="1.1543e-07" iyz="0" izz="1.1543e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.003514 -0.016451 -0.011133" rpy="-2.771072 0.937163 1.809553"/><geometry><box size="0.015194 0.015194 0.040346"/></geometry></visual>
    <collision><origin xyz="-0.003514 -0.016451 -0.011133" rpy="-2.771072 0.937163 1.809553"/><geometry><box size="0.015194 0.015194 0.040346"/></geometry></collision>
    <inertial><origin xyz="-0.003514 -0.016451 -0.011133"/><mass value="0.01000"/><inertia ixx="1.6278e-06" ixy="0" ixz="0" iyy="1.6278e-06" iyz="0" izz="1.6278e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.008128 -0.012005 -0.007337" rpy="2.105135 0.480731 0.862267"/><geometry><box size="0.013979 0.013979 0.032497"/></geometry></visual>
    <collision><origin xyz="0.008128 -0.012005 -0.007337" rpy="2.105135 0.480731 0.862267"/><geometry><box size="0.013979 0.013979 0.032497"/></geometry></collision>
    <inertial><origin xyz="0.008128 -0.012005 -0.007337"/><mass value="0.01000"/><inertia ixx="1.0561e-06" ixy="0" ixz="0" iyy="1.0561e-06" iyz="0" izz="1.0561e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003229" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006458"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003229" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006458"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003229"/><mass value="0.00400"/><inertia ixx="6.6721e-08" ixy="0" ixz="0" iyy="6.6721e-08" iyz="0" izz="6.6721e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007597"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007597"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1543e-07" ixy="0" ixz="0" iyy="1.1543e-07" iyz="0" izz="1.1543e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.015445" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007597" length="0.030890"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015445" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007597" length="0.030890"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015445"/><mass value="0.01000"/><inertia ixx="3.8168e-06" ixy="0" ixz="0" iyy="3.8168e-06" iyz="0" izz="3.8168e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.006100 0.006642 -0.008048" rpy="-2.299960 0.034959 0.711667"/><geometry><cylinder radius="0.006989" length="0.024175"/></geometry></visual>
    <collision><origin xyz="-0.006100 0.006642 -0.008048" rpy="-2.299960 0.034959 0.711667"/><geometry><cylinder radius="0.006989" length="0.024175"/></geometry></collision>
    <inertial><origin xyz="-0.006100 0.006642 -0.008048"/><mass value="0.01000"/><inertia ixx="2.3378e-06" ixy="0" ixz="0" iyy="2.3378e-06" iyz="0" izz="2.3378e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.004142 -0.001128 0.005354" rpy="0.667177 -0.117079 -1.157593"/><geometry><box size="0.012763 0.012763 0.013726"/></geometry></visual>
    <collision><origin xyz="-0.004142 -0.001128 0.005354" rpy="0.667177 -0.117079 -1.157593"/><geometry><box size="0.012763 0.012763 0.013726"/></geometry></collision>
    <inertial><origin xyz="-0.004142 -0.001128 0.005354"/><mass value="0.01000"/><inertia ixx="1.8839e-07" ixy="0" ixz="0" iyy="1.8839e-07" iyz="0" izz="1.8839e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000255 0.000232 0.005550" rpy="0.029082 0.054839 1.225795"/><geometry><cylinder radius="0.005774" length="0.011121"/></geometry></visual>
    <collision><origin xyz="0.000255 0.000232 0.005550" rpy="0.029082 0.054839 1.225795"/><geometry><cylinder radius="0.005774" length="0.011121"/></geometry></collision>
    <inertial><origin xyz="0.000255 0.000232 0.005550"/><mass value="0.01000"/><inertia ixx="4.9467e-07" ixy="0" ixz="0" iyy="4.9467e-07" iyz="0" izz="4.9467e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001815 0.000218 -0.000811" rpy="-1.998231 -0.206788 1.544309"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.035391 0.046912" rpy="-0.028078 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.48817" upper="0.48817" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.165743 0.175068 1.713476"/>
    <axis xyz="0.140023 -0.575281 0.805882"/>
    <limit lower="-1.23810" upper="0.34710" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.007027 -0.032903 -0.022267" rpy="-0.273466 1.074737 -0.247851"/>
    <axis xyz="-0.576963 -0.673256 0.462428"/>
    <limit lower="-1.05075" upper="0.12523" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.016256 -0.024010 -0.014674" rpy="2.105135 0.480731 0.862267"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.035391 0.046912" rpy="-0.232705 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.28405" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.34744" upper="0.88163" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.030890" rpy="2.451616 0.528999 0.501970"/>
    <axis xyz="-0.756811 -0.652698 0.034952"/>
    <limit lower="-0.67292" upper="0.34450" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.74644" offset="0.03516"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.012201 0.013285 -0.016097" rpy="-2.996769 0.126981 -0.449996"/>
    <axis xyz="0.398796 -0.909569 0.116812"/>
    <limit lower="-0.28761" upper="1.18725" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.11861" offset="0.15104"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.008284 -0.002257 0.010709" rpy="0.418030 0.526483 -2.248553"/>
    <axis xyz="-0.337689 -0.939660 0.054811"/>
    <limit lower="-1.25544" upper="0.25098" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.14430" offset="-0.19659"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000510 0.000464 0.011099" rpy="0.185607 -0.878344 -1.273422"/>
  </joint>
</robot>
