<?xml version="1.0"?>
<robot name="proc_opposed_9000128">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010469" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.078968 0.081209 0.020939"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010469" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.078968 0.081209 0.020939"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010469"/><mass value="0.30000"/><inertia ixx="1.9784e-04" ixy="0" ixz="0" iyy="1.9784e-04" iyz="0" izz="1.9784e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.009723" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014293 0.014293 0.019447"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009723" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014293 0.014293 0.019447"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009723"/><mass value="0.01000"/><inertia ixx="3.7817e-07" ixy="0" ixz="0" iyy="3.7817e-07" iyz="0" izz="3.7817e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.009604" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013150 0.013150 0.019209"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009604" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013150 0.013150 0.019209"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009604"/><mass value="0.01000"/><inertia ixx="3.6897e-07" ixy="0" ixz="0" iyy="3.6897e-07" iyz="0" izz="3.6897e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000448 0.004264 0.006425" rpy="0.536447 0.254886 2.845276"/><geometry><box size="0.012006 0.012006 0.015448"/></geometry></visual>
    <collision><origin xyz="-0.000448 0.004264 0.006425" rpy="0.536447 0.254886 2.845276"/><geometry><box size="0.012006 0.012006 0.015448"/></geometry></collision>
    <inertial><origin xyz="-0.000448 0.004264 0.006425"/><mass value="0.01000"/><inertia ixx="2.3865e-07" ixy="0" ixz="0" iyy="2.3865e-07" iyz="0" izz="2.3865e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.002838 0.000105 0.001403" rpy="-1.070285 0.394101 -1.326743"/><geometry><cylinder radius="0.005431" length="0.006335"/></geometry></visual>
    <collision><origin xyz="0.002838 0.000105 0.001403" rpy="-1.070285 0.394101 -1.326743"/><geometry><cylinder radius="0.005431" length="0.006335"/></geometry></collision>
    <inertial><origin xyz="0.002838 0.000105 0.001403"/><mass value="0.01000"/><inertia ixx="1.6051e-07" ixy="0" ixz="0" iyy="1.6051e-07" iyz="0" izz="1.6051e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.003212 -0.007937 0.021546" rpy="0.362105 -0.111871 0.671109"/><geometry><box size="0.014293 0.014293 0.046370"/></geometry></visual>
    <collision><origin xyz="0.003212 -0.007937 0.021546" rpy="0.362105 -0.111871 0.671109"/><geometry><box size="0.014293 0.014293 0.046370"/></geometry></collision>
    <inertial><origin xyz="0.003212 -0.007937 0.021546"/><mass value="0.01000"/><inertia ixx="2.1502e-06" ixy="0" ixz="0" iyy="2.1502e-06" iyz="0" izz="2.1502e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.011468" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013150 0.013150 0.022935"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011468" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013150 0.013150 0.022935"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011468"/><mass value="0.01000"/><inertia ixx="5.2603e-07" ixy="0" ixz="0" iyy="5.2603e-07" iyz="0" izz="5.2603e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.003668 -0.002926 -0.003356" rpy="3.103659 0.949332 0.626756"/><geometry><sphere radius="0.006003"/></geometry></visual>
    <collision><origin xyz="-0.003668 -0.002926 -0.003356" rpy="3.103659 0.949332 0.626756"/><geometry><sphere radius="0.006003"/></geometry></collision>
    <inertial><origin xyz="-0.003668 -0.002926 -0.003356"/><mass value="0.01000"/><inertia ixx="1.4415e-07" ixy="0" ixz="0" iyy="1.4415e-07" iyz="0" izz="1.4415e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.029458 0.030085" rpy="-0.111734 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92162" upper="0.36902" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.019447" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89158" upper="0.14111" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.72266" offset="-0.17556"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.019209" rpy="0.585990 0.058069 -2.757347"/>
    <axis xyz="0.925519 -0.282565 0.252135"/>
    <limit lower="-1.03538" upper="0.16759" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.85459" offset="-0.19777"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000897 0.008529 0.012849" rpy="1.434698 -1.073612 2.574474"/>
    <axis xyz="-0.223115 0.895980 0.383978"/>
    <limit lower="-1.07389" upper="0.22410" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.92822" offset="-0.16843"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.029458 0.030085" rpy="-0.479267 -0.234483 2.498314"/>
    <axis xyz="-0.778237 -0.617968 -0.111637"/>
    <limit lower="-1.02917" upper="0.25684" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.006424 -0.015874 0.043092" rpy="0.362105 -0.111871 0.671109"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07672" upper="1.20670" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.022935" rpy="-2.424568 0.689021 0.913550"/>
    <axis xyz="0.471565 0.341487 -0.813027"/>
    <limit lower="-0.05099" upper="0.98008" effort="2" velocity="4"/>
  </joint>
</robot>
