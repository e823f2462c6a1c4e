<?xml version="1.0"?>
<robot name="proc_opposed_9000527">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.021533" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.089261 0.084983 0.043066"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021533" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.089261 0.084983 0.043066"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021533"/><mass value="0.30000"/><inertia ixx="2.3903e-04" ixy="0" ixz="0" iyy="2.3903e-04" iyz="0" izz="2.3903e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008691"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008691"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.5107e-07" ixy="0" ixz="0" iyy="1.5107e-07" iyz="0" izz="1.5107e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.028894" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017382 0.017382 0.057788"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028894" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017382 0.017382 0.057788"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028894"/><mass value="0.01000"/><inertia ixx="3.3394e-06" ixy="0" ixz="0" iyy="3.3394e-06" iyz="0" izz="3.3394e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.019544" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015991 0.015991 0.039088"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019544" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015991 0.015991 0.039088"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019544"/><mass value="0.01000"/><inertia ixx="1.5278e-06" ixy="0" ixz="0" iyy="1.5278e-06" iyz="0" izz="1.5278e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008691"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008691"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5107e-07" ixy="0" ixz="0" iyy="1.5107e-07" iyz="0" izz="1.5107e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.032191" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017382 0.017382 0.064382"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032191" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017382 0.017382 0.064382"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032191"/><mass value="0.01000"/><inertia ixx="4.1450e-06" ixy="0" ixz="0" iyy="4.1450e-06" iyz="0" izz="4.1450e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008691"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008691"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5107e-07" ixy="0" ixz="0" iyy="1.5107e-07" iyz="0" izz="1.5107e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.014257 -0.018095 -0.011434" rpy="2.174702 0.671478 -0.261889"/><geometry><box size="0.017382 0.017382 0.051437"/></geometry></visual>
    <collision><origin xyz="-0.014257 -0.018095 -0.011434" rpy="2.174702 0.671478 -0.261889"/><geometry><box size="0.017382 0.017382 0.051437"/></geometry></collision>
    <inertial><origin xyz="-0.014257 -0.018095 -0.011434"/><mass value="0.01000"/><inertia ixx="2.6457e-06" ixy="0" ixz="0" iyy="2.6457e-06" iyz="0" izz="2.6457e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017900" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015991 0.015991 0.035799"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017900" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015991 0.015991 0.035799"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017900"/><mass value="0.01000"/><inertia ixx="1.2816e-06" ixy="0" ixz="0" iyy="1.2816e-06" iyz="0" izz="1.2816e-06"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.031940 0.029801 0.053757" rpy="-0.111645 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.47364" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24803" upper="1.45937" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.057788" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11392" upper="0.14571" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.031940 0.029801 0.053757" rpy="-0.096978 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.38465" upper="0.38465" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18370" upper="1.28364" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.064382" rpy="-2.260188 0.584918 -0.799285"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.000000 -0.029801 0.053757" rpy="-0.209739 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.24724" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.134325 0.587590 0.430879"/>
    <axis xyz="0.756208 -0.202698 -0.622144"/>
    <limit lower="-0.40280" upper="1.18367" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.028514 -0.036190 -0.022868" rpy="2.174702 0.671478 -0.261889"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.37072" upper="-0.01414" effort="2" velocity="4"/>
  </joint>
</robot>
