<?xml version="1.0"?>
<robot name="proc_opposed_9000522">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.010240 0.003637 -0.018709" rpy="-2.936076 0.487922 0.077141"/><geometry><box size="0.051203 0.077429 0.043272"/></geometry></visual>
    <collision><origin xyz="-0.010240 0.003637 -0.018709" rpy="-2.936076 0.487922 0.077141"/><geometry><box size="0.051203 0.077429 0.043272"/></geometry></collision>
    <inertial><origin xyz="-0.010240 0.003637 -0.018709"/><mass value="0.30000"/><inertia ixx="1.7986e-04" ixy="0" ixz="0" iyy="1.7986e-04" iyz="0" izz="1.7986e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.045815" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014686 0.014686 0.091630"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.045815" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014686 0.014686 0.091630"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.045815"/><mass value="0.01000"/><inertia ixx="8.3960e-06" ixy="0" ixz="0" iyy="8.3960e-06" iyz="0" izz="8.3960e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.041504" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014686 0.014686 0.083008"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.041504" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014686 0.014686 0.083008"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.041504"/><mass value="0.01000"/><inertia ixx="6.8904e-06" ixy="0" ixz="0" iyy="6.8904e-06" iyz="0" izz="6.8904e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.008400 -0.006907 0.000795" rpy="1.497230 0.130638 -0.892238"/><geometry><sphere radius="0.010904"/></geometry></visual>
    <collision><origin xyz="-0.008400 -0.006907 0.000795" rpy="1.497230 0.130638 -0.892238"/><geometry><sphere radius="0.010904"/></geometry></collision>
    <inertial><origin xyz="-0.008400 -0.006907 0.000795"/><mass value="0.01000"/><inertia ixx="4.7557e-07" ixy="0" ixz="0" iyy="4.7557e-07" iyz="0" izz="4.7557e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.017260" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014686 0.014686 0.034520"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017260" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014686 0.014686 0.034520"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017260"/><mass value="0.01000"/><inertia ixx="1.1916e-06" ixy="0" ixz="0" iyy="1.1916e-06" iyz="0" izz="1.1916e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012777" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012777"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012777" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012777"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012777"/><mass value="0.01000"/><inertia ixx="6.5303e-07" ixy="0" ixz="0" iyy="6.5303e-07" iyz="0" izz="6.5303e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.003121" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006241"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003121" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006241"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003121"/><mass value="0.00400"/><inertia ixx="6.2329e-08" ixy="0" ixz="0" iyy="6.2329e-08" iyz="0" izz="6.2329e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.054812 0.056371 -0.034757" rpy="0.215538 -0.757060 2.131274"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.038005 -0.019044 -0.043747" rpy="-3.116027 0.487922 0.077141"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.30706" upper="0.20245" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.091630" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.012891 -0.017103 -0.057116" rpy="3.125810 0.487922 0.077141"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.21506" upper="1.01758" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.083008" rpy="-1.456254 0.879410 0.219385"/>
    <axis xyz="0.622323 -0.771845 -0.130267"/>
    <limit lower="0.02988" upper="0.89474" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.62051" offset="0.21332"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.024356 0.035762 -0.040563" rpy="2.845832 -0.487922 -3.064452"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.33574" upper="1.38942" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.034520" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.39013" upper="1.22610" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.87889" offset="-0.04505"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.000000 -0.000000 0.025554" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
