<?xml version="1.0"?>
<robot name="proc_opposed_9000103">
  <link name="post">
    <visual><origin xyz="0.010681 -0.041477 0.008714" rpy="-0.294912 1.360895 -1.619891"/><geometry><cylinder radius="0.013417" length="0.087416"/></geometry></visual>
    <collision><origin xyz="0.010681 -0.041477 0.008714" rpy="-0.294912 1.360895 -1.619891"/><geometry><cylinder radius="0.013417" length="0.087416"/></geometry></collision>
    <inertial><origin xyz="0.010681 -0.041477 0.008714"/><mass value="0.50000"/><inertia ixx="1.5283e-03" ixy="0" ixz="0" iyy="1.5283e-03" iyz="0" izz="1.5283e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.012761 -0.002753 0.010762" rpy="0.781168 -0.460583 -0.936930"/><geometry><box size="0.088274 0.105700 0.033837"/></geometry></visual>
    <collision><origin xyz="-0.012761 -0.002753 0.010762" rpy="0.781168 -0.460583 -0.936930"/><geometry><box size="0.088274 0.105700 0.033837"/></geometry></collision>
    <inertial><origin xyz="-0.012761 -0.002753 0.010762"/><mass value="0.30000"/><inertia ixx="3.3517e-04" ixy="0" ixz="0" iyy="3.3517e-04" iyz="0" izz="3.3517e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="2.824343 1.159473 1.680380"/><geometry><sphere radius="0.009428"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="2.824343 1.159473 1.680380"/><geometry><sphere radius="0.009428"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7777e-07" ixy="0" ixz="0" iyy="1.7777e-07" iyz="0" izz="1.7777e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.020022" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009428" length="0.040044"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020022" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009428" length="0.040044"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020022"/><mass value="0.01000"/><inertia ixx="6.4140e-06" ixy="0" ixz="0" iyy="6.4140e-06" iyz="0" izz="6.4140e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014059" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.014059"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014059" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.014059"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014059"/><mass value="0.01000"/><inertia ixx="7.9066e-07" ixy="0" ixz="0" iyy="7.9066e-07" iyz="0" izz="7.9066e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009428"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009428"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7777e-07" ixy="0" ixz="0" iyy="1.7777e-07" iyz="0" izz="1.7777e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.018049" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009428" length="0.036098"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018049" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009428" length="0.036098"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018049"/><mass value="0.01000"/><inertia ixx="5.2123e-06" ixy="0" ixz="0" iyy="5.2123e-06" iyz="0" izz="5.2123e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012075" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012075"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012075" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012075"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012075"/><mass value="0.01000"/><inertia ixx="5.8322e-07" ixy="0" ixz="0" iyy="5.8322e-07" iyz="0" izz="5.8322e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000489 0.001898 -0.000399" rpy="0.896390 -0.595370 -1.975700"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.018893 0.019155 0.053658" rpy="-2.852405 -0.895094 1.405132"/>
    <axis xyz="-0.405324 0.831511 0.379871"/>
    <limit lower="0.00000" upper="0.33622" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="2.824343 1.159473 1.680380"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.28590" upper="0.34306" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.040044" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.25558" upper="-0.01077" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.70279" offset="-0.30187"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.028119" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.049390 -0.033885 0.003928" rpy="-0.943509 0.460583 2.204663"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.27453" upper="0.27453" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.44404" upper="1.14769" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.036098" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.38369" upper="0.43985" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.08281" offset="-0.09096"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.024150" rpy="1.704036 0.415519 2.837166"/>
  </joint>
</robot>
