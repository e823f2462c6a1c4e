<?xml version="1.0"?>
<robot name="proc_row_9000389">
  <link name="palm">
    <visual><origin xyz="0.008204 -0.022925 -0.020990" rpy="2.490354 -0.607695 -0.299292"/><geometry><box size="0.087735 0.024321 0.064294"/></geometry></visual>
    <collision><origin xyz="0.008204 -0.022925 -0.020990" rpy="2.490354 -0.607695 -0.299292"/><geometry><box size="0.087735 0.024321 0.064294"/></geometry></collision>
    <inertial><origin xyz="0.008204 -0.022925 -0.020990"/><mass value="0.30000"/><inertia ixx="2.3092e-04" ixy="0" ixz="0" iyy="2.3092e-04" iyz="0" izz="2.3092e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021859" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010183" length="0.043717"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021859" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010183" length="0.043717"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021859"/><mass value="0.01000"/><inertia ixx="7.6448e-06" ixy="0" ixz="0" iyy="7.6448e-06" iyz="0" izz="7.6448e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.002345 -0.005105 -0.000518" rpy="1.666031 -0.264095 0.405678"/><geometry><cylinder radius="0.009369" length="0.011284"/></geometry></visual>
    <collision><origin xyz="0.002345 -0.005105 -0.000518" rpy="1.666031 -0.264095 0.405678"/><geometry><cylinder radius="0.009369" length="0.011284"/></geometry></collision>
    <inertial><origin xyz="0.002345 -0.005105 -0.000518"/><mass value="0.01000"/><inertia ixx="5.0932e-07" ixy="0" ixz="0" iyy="5.0932e-07" iyz="0" izz="5.0932e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.003599 -0.001245 0.002508" rpy="-0.676608 -0.787718 -2.627061"/><geometry><box size="0.017108 0.017108 0.009120"/></geometry></visual>
    <collision><origin xyz="0.003599 -0.001245 0.002508" rpy="-0.676608 -0.787718 -2.627061"/><geometry><box size="0.017108 0.017108 0.009120"/></geometry></collision>
    <inertial><origin xyz="0.003599 -0.001245 0.002508"/><mass value="0.01000"/><inertia ixx="2.9268e-07" ixy="0" ixz="0" iyy="2.9268e-07" iyz="0" izz="2.9268e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-3.038958 -1.165181 -2.558124"/><geometry><sphere radius="0.009257"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-3.038958 -1.165181 -2.558124"/><geometry><sphere radius="0.009257"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7140e-07" ixy="0" ixz="0" iyy="1.7140e-07" iyz="0" izz="1.7140e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.013909" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009257" length="0.027817"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013909" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009257" length="0.027817"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013909"/><mass value="0.01000"/><inertia ixx="3.0952e-06" ixy="0" ixz="0" iyy="3.0952e-06" iyz="0" izz="3.0952e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.005451 0.001089 -0.011589" rpy="-2.713796 -0.134751 1.660066"/><geometry><cylinder radius="0.008517" length="0.025706"/></geometry></visual>
    <collision><origin xyz="-0.005451 0.001089 -0.011589" rpy="-2.713796 -0.134751 1.660066"/><geometry><cylinder radius="0.008517" length="0.025706"/></geometry></collision>
    <inertial><origin xyz="-0.005451 0.001089 -0.011589"/><mass value="0.01000"/><inertia ixx="2.6432e-06" ixy="0" ixz="0" iyy="2.6432e-06" iyz="0" izz="2.6432e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012783" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015553 0.015553 0.025565"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012783" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015553 0.015553 0.025565"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012783"/><mass value="0.01000"/><inertia ixx="6.5358e-07" ixy="0" ixz="0" iyy="6.5358e-07" iyz="0" izz="6.5358e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.012593" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007036" length="0.025187"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012593" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007036" length="0.025187"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012593"/><mass value="0.01000"/><inertia ixx="2.5375e-06" ixy="0" ixz="0" iyy="2.5375e-06" iyz="0" izz="2.5375e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.008362 0.017687 -0.049224" rpy="2.429007 0.051005 -2.841948"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94277" upper="0.07512" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.043717" rpy="-1.671894 -0.428669 -0.223100"/>
    <axis xyz="-0.886978 -0.380959 -0.261035"/>
    <limit lower="-1.06771" upper="0.12705" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.004690 -0.010211 -0.001036" rpy="-1.873747 0.237487 -1.795061"/>
    <axis xyz="0.614123 0.347179 -0.708745"/>
    <limit lower="-1.06470" upper="0.10492" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.018447 -0.054848 -0.048596" rpy="0.680712 0.064180 1.674475"/>
    <axis xyz="0.626589 -0.778301 0.040427"/>
    <limit lower="0.00000" upper="0.45338" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-3.038958 -1.165181 -2.558124"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18703" upper="0.67623" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.027817" rpy="3.047856 0.437982 1.668503"/>
    <axis xyz="0.088343 -0.986989 -0.134344"/>
    <limit lower="-0.71077" upper="0.12868" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.010902 0.002179 -0.023178" rpy="-2.713796 -0.134751 1.660066"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01606" upper="0.66748" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.025565" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05533" upper="0.68685" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.025187" rpy="-0.815565 -0.411400 2.372379"/>
  </joint>
</robot>
