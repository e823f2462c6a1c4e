<?xml version="1.0"?>
<robot name="proc_circle_9000491">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010685" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.062369" length="0.021371"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010685" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.062369" length="0.021371"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010685"/><mass value="0.30000"/><inertia ixx="4.6679e-04" ixy="0" ixz="0" iyy="4.6679e-04" iyz="0" izz="4.6679e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007613"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007613"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1590e-07" ixy="0" ixz="0" iyy="1.1590e-07" iyz="0" izz="1.1590e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005257 0.035198 0.012295" rpy="-0.901204 1.016776 0.444236"/><geometry><cylinder radius="0.007613" length="0.075305"/></geometry></visual>
    <collision><origin xyz="0.005257 0.035198 0.012295" rpy="-0.901204 1.016776 0.444236"/><geometry><cylinder radius="0.007613" length="0.075305"/></geometry></collision>
    <inertial><origin xyz="0.005257 0.035198 0.012295"/><mass value="0.01000"/><inertia ixx="2.2683e-05" ixy="0" ixz="0" iyy="2.2683e-05" iyz="0" izz="2.2683e-05"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.598140 -0.231155 2.612786"/><geometry><sphere radius="0.007613"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.598140 -0.231155 2.612786"/><geometry><sphere radius="0.007613"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1590e-07" ixy="0" ixz="0" iyy="1.1590e-07" iyz="0" izz="1.1590e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.030820" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015225 0.015225 0.061639"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.030820" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015225 0.015225 0.061639"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.030820"/><mass value="0.01000"/><inertia ixx="3.7994e-06" ixy="0" ixz="0" iyy="3.7994e-06" iyz="0" izz="3.7994e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.020259" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007004" length="0.040518"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020259" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007004" length="0.040518"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020259"/><mass value="0.01000"/><inertia ixx="6.5667e-06" ixy="0" ixz="0" iyy="6.5667e-06" iyz="0" izz="6.5667e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003235" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006471"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003235" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006471"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003235"/><mass value="0.00400"/><inertia ixx="6.6992e-08" ixy="0" ixz="0" iyy="6.6992e-08" iyz="0" izz="6.6992e-08"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.031803 -0.036956 0.030983" rpy="-0.100679 -0.000000 -2.430996"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.46255" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.234737 -0.140081 -1.070432"/>
    <axis xyz="0.475046 0.226106 -0.850416"/>
    <limit lower="-0.48542" upper="1.19027" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.031693 0.037051 0.030983" rpy="0.467546 -0.468985 -2.092245"/>
    <axis xyz="0.447556 0.390676 0.804404"/>
    <limit lower="-0.46255" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.598140 -0.231155 2.612786"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.19027" upper="0.48542" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.061639" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.02556" upper="-0.00656" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.040518" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
