<?xml version="1.0"?>
<robot name="proc_opposed_9000295">
  <link name="post">
    <visual><origin xyz="0.026818 0.086698 -0.007810" rpy="-1.685753 -0.726442 -0.223448"/><geometry><cylinder radius="0.012314" length="0.182173"/></geometry></visual>
    <collision><origin xyz="0.026818 0.086698 -0.007810" rpy="-1.685753 -0.726442 -0.223448"/><geometry><cylinder radius="0.012314" length="0.182173"/></geometry></collision>
    <inertial><origin xyz="0.026818 0.086698 -0.007810"/><mass value="0.50000"/><inertia ixx="6.6374e-03" ixy="0" ixz="0" iyy="6.6374e-03" iyz="0" izz="6.6374e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.006366 0.008230 0.008126" rpy="0.904607 0.089490 2.413100"/><geometry><box size="0.046380 0.106618 0.026405"/></geometry></visual>
    <collision><origin xyz="0.006366 0.008230 0.008126" rpy="0.904607 0.089490 2.413100"/><geometry><box size="0.046380 0.106618 0.026405"/></geometry></collision>
    <inertial><origin xyz="0.006366 0.008230 0.008126"/><mass value="0.30000"/><inertia ixx="3.4102e-04" ixy="0" ixz="0" iyy="3.4102e-04" iyz="0" izz="3.4102e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.034015" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010855" length="0.068031"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034015" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010855" length="0.068031"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034015"/><mass value="0.01000"/><inertia ixx="1.8513e-05" ixy="0" ixz="0" iyy="1.8513e-05" iyz="0" izz="1.8513e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.011356" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009987" length="0.022711"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011356" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009987" length="0.022711"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011356"/><mass value="0.01000"/><inertia ixx="2.0632e-06" ixy="0" ixz="0" iyy="2.0632e-06" iyz="0" izz="2.0632e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.035613" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010855" length="0.071226"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035613" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010855" length="0.071226"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035613"/><mass value="0.01000"/><inertia ixx="2.0293e-05" ixy="0" ixz="0" iyy="2.0293e-05" iyz="0" izz="2.0293e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.021874" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010855" length="0.043748"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021874" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010855" length="0.043748"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021874"/><mass value="0.01000"/><inertia ixx="7.6557e-06" ixy="0" ixz="0" iyy="7.6557e-06" iyz="0" izz="7.6557e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.015820" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.015820"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015820" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.015820"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015820"/><mass value="0.01000"/><inertia ixx="1.0011e-06" ixy="0" ixz="0" iyy="1.0011e-06" iyz="0" izz="1.0011e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.002766 -0.029779 -0.018334" rpy="2.121918 0.061660 0.130488"/><geometry><cylinder radius="0.010855" length="0.070159"/></geometry></visual>
    <collision><origin xyz="0.002766 -0.029779 -0.018334" rpy="2.121918 0.061660 0.130488"/><geometry><cylinder radius="0.010855" length="0.070159"/></geometry></collision>
    <inertial><origin xyz="0.002766 -0.029779 -0.018334"/><mass value="0.01000"/><inertia ixx="1.9689e-05" ixy="0" ixz="0" iyy="1.9689e-05" iyz="0" izz="1.9689e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000589 -0.001904 0.000171" rpy="2.147161 0.203866 -0.837497"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.007288 0.003015 0.055021" rpy="0.864475 0.089490 2.413100"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.47855" upper="0.33312" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.068031" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.59184" upper="0.12055" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.005101 0.014068 0.053531" rpy="0.718470 0.089490 2.413100"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.26075" upper="1.33695" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.071226" rpy="-0.602870 -0.356361 -1.438984"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.042962 0.034882 -0.005201" rpy="-1.100811 -0.089490 -0.728492"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.043748" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.030573 0.045935 -0.006690" rpy="-3.050919 -0.040231 -0.592615"/>
    <axis xyz="-0.989614 -0.129871 0.061621"/>
    <limit lower="-1.63935" upper="0.41305" effort="2" velocity="4"/>
  </joint>
</robot>
