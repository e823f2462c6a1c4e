<?xml version="1.0"?>
<robot name="proc_circle_9000198">
  <link name="palm">
    <visual><origin xyz="-0.024884 -0.014167 -0.008789" rpy="-2.172316 1.025681 1.557647"/><geometry><cylinder radius="0.055900" length="0.059905"/></geometry></visual>
    <collision><origin xyz="-0.024884 -0.014167 -0.008789" rpy="-2.172316 1.025681 1.557647"/><geometry><cylinder radius="0.055900" length="0.059905"/></geometry></collision>
    <inertial><origin xyz="-0.024884 -0.014167 -0.008789"/><mass value="0.30000"/><inertia ixx="4.3064e-04" ixy="0" ixz="0" iyy="4.3064e-04" iyz="0" izz="4.3064e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="2.054361 -0.524712 -1.632105"/><geometry><sphere radius="0.007493"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="2.054361 -0.524712 -1.632105"/><geometry><sphere radius="0.007493"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1230e-07" ixy="0" ixz="0" iyy="1.1230e-07" iyz="0" izz="1.1230e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019856" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007493" length="0.039712"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019856" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007493" length="0.039712"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019856"/><mass value="0.01000"/><inertia ixx="6.3083e-06" ixy="0" ixz="0" iyy="6.3083e-06" iyz="0" izz="6.3083e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015117" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006894" length="0.030233"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015117" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006894" length="0.030233"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015117"/><mass value="0.01000"/><inertia ixx="3.6561e-06" ixy="0" ixz="0" iyy="3.6561e-06" iyz="0" izz="3.6561e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007493"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007493"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1230e-07" ixy="0" ixz="0" iyy="1.1230e-07" iyz="0" izz="1.1230e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.011880 0.005637 0.003915" rpy="-1.090017 0.905881 1.517304"/><geometry><cylinder radius="0.007493" length="0.027440"/></geometry></visual>
    <collision><origin xyz="-0.011880 0.005637 0.003915" rpy="-1.090017 0.905881 1.517304"/><geometry><cylinder radius="0.007493" length="0.027440"/></geometry></collision>
    <inertial><origin xyz="-0.011880 0.005637 0.003915"/><mass value="0.01000"/><inertia ixx="3.0117e-06" ixy="0" ixz="0" iyy="3.0117e-06" iyz="0" izz="3.0117e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013458" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013787 0.013787 0.026917"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013458" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013787 0.013787 0.026917"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013458"/><mass value="0.01000"/><inertia ixx="7.2450e-07" ixy="0" ixz="0" iyy="7.2450e-07" iyz="0" izz="7.2450e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.011804 -0.005355 0.003320" rpy="0.046120 1.319756 -2.668070"/><geometry><box size="0.012589 0.012589 0.026761"/></geometry></visual>
    <collision><origin xyz="-0.011804 -0.005355 0.003320" rpy="0.046120 1.319756 -2.668070"/><geometry><box size="0.012589 0.012589 0.026761"/></geometry></collision>
    <inertial><origin xyz="-0.011804 -0.005355 0.003320"/><mass value="0.01000"/><inertia ixx="7.1613e-07" ixy="0" ixz="0" iyy="7.1613e-07" iyz="0" izz="7.1613e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.005460 0.009446 -0.000345" rpy="1.618300 0.841390 -2.582056"/><geometry><cylinder radius="0.005695" length="0.021831"/></geometry></visual>
    <collision><origin xyz="-0.005460 0.009446 -0.000345" rpy="1.618300 0.841390 -2.582056"/><geometry><cylinder radius="0.005695" length="0.021831"/></geometry></collision>
    <inertial><origin xyz="-0.005460 0.009446 -0.000345"/><mass value="0.01000"/><inertia ixx="1.9064e-06" ixy="0" ixz="0" iyy="1.9064e-06" iyz="0" izz="1.9064e-06"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.078109 0.004274 -0.022253" rpy="-0.884996 -0.202677 -0.206918"/>
    <axis xyz="0.897951 0.178235 0.402389"/>
    <limit lower="-0.41941" upper="0.41941" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.054361 -0.524712 -1.632105"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.39654" upper="1.68995" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.039712" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.16045" upper="0.11678" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.030233" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.034708 -0.067172 -0.029963" rpy="-2.698839 1.191143 1.210714"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.34486" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.963744 1.046962 -1.504799"/>
    <axis xyz="0.032988 0.616110 -0.786969"/>
    <limit lower="-0.40950" upper="0.79146" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.023760 0.011273 0.007830" rpy="-1.090017 0.905881 1.517304"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.62297" upper="0.10338" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.026917" rpy="-1.015791 1.080469 2.059482"/>
    <axis xyz="0.221078 0.113282 0.968655"/>
    <limit lower="-0.69476" upper="-0.06620" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.023608 -0.010710 0.006641" rpy="0.653909 -0.428444 1.242591"/>
    <axis xyz="0.564798 0.353735 0.745570"/>
    <limit lower="-1.01248" upper="-0.37086" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.86167" offset="-0.36382"/>
  </joint>
</robot>
