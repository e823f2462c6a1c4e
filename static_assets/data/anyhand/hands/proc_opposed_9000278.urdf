<?xml version="1.0"?>
<robot name="proc_opposed_9000278">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.004565 0.002722 0.015034" rpy="-0.335623 -0.054376 0.878557"/><geometry><box size="0.085029 0.075093 0.031891"/></geometry></visual>
    <collision><origin xyz="-0.004565 0.002722 0.015034" rpy="-0.335623 -0.054376 0.878557"/><geometry><box size="0.085029 0.075093 0.031891"/></geometry></collision>
    <inertial><origin xyz="-0.004565 0.002722 0.015034"/><mass value="0.30000"/><inertia ixx="2.1690e-04" ixy="0" ixz="0" iyy="2.1690e-04" iyz="0" izz="2.1690e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.013921 -0.002199 -0.016820" rpy="-2.788641 0.614889 -2.729973"/><geometry><box size="0.015930 0.015930 0.043888"/></geometry></visual>
    <collision><origin xyz="0.013921 -0.002199 -0.016820" rpy="-2.788641 0.614889 -2.729973"/><geometry><box size="0.015930 0.015930 0.043888"/></geometry></collision>
    <inertial><origin xyz="0.013921 -0.002199 -0.016820"/><mass value="0.01000"/><inertia ixx="1.9261e-06" ixy="0" ixz="0" iyy="1.9261e-06" iyz="0" izz="1.9261e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.011938 -0.002241 0.008765" rpy="-0.819728 -0.540456 -2.204200"/><geometry><cylinder radius="0.007328" length="0.029959"/></geometry></visual>
    <collision><origin xyz="0.011938 -0.002241 0.008765" rpy="-0.819728 -0.540456 -2.204200"/><geometry><cylinder radius="0.007328" length="0.029959"/></geometry></collision>
    <inertial><origin xyz="0.011938 -0.002241 0.008765"/><mass value="0.01000"/><inertia ixx="3.5901e-06" ixy="0" ixz="0" iyy="3.5901e-06" iyz="0" izz="3.5901e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.005973 -0.003054 0.001390" rpy="0.901566 1.237741 0.456252"/><geometry><box size="0.013381 0.013381 0.013702"/></geometry></visual>
    <collision><origin xyz="0.005973 -0.003054 0.001390" rpy="0.901566 1.237741 0.456252"/><geometry><box size="0.013381 0.013381 0.013702"/></geometry></collision>
    <inertial><origin xyz="0.005973 -0.003054 0.001390"/><mass value="0.01000"/><inertia ixx="1.8775e-07" ixy="0" ixz="0" iyy="1.8775e-07" iyz="0" izz="1.8775e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.023189" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015930 0.015930 0.046378"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023189" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015930 0.015930 0.046378"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023189"/><mass value="0.01000"/><inertia ixx="2.1509e-06" ixy="0" ixz="0" iyy="2.1509e-06" iyz="0" izz="2.1509e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.006915" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007328"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006915" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007328"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006915"/><mass value="0.01000"/><inertia ixx="2.1478e-07" ixy="0" ixz="0" iyy="2.1478e-07" iyz="0" izz="2.1478e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.013037" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015930 0.015930 0.026073"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013037" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015930 0.015930 0.026073"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013037"/><mass value="0.01000"/><inertia ixx="6.7981e-07" ixy="0" ixz="0" iyy="6.7981e-07" iyz="0" izz="6.7981e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.003976 0.012206 -0.002078" rpy="-1.916615 1.079849 0.007216"/><geometry><cylinder radius="0.007328" length="0.026009"/></geometry></visual>
    <collision><origin xyz="-0.003976 0.012206 -0.002078" rpy="-1.916615 1.079849 0.007216"/><geometry><cylinder radius="0.007328" length="0.026009"/></geometry></collision>
    <inertial><origin xyz="-0.003976 0.012206 -0.002078"/><mass value="0.01000"/><inertia ixx="2.7059e-06" ixy="0" ixz="0" iyy="2.7059e-06" iyz="0" izz="2.7059e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.003441 -0.002002 0.010616" rpy="0.327439 0.149255 -1.456575"/><geometry><cylinder radius="0.006690" length="0.022676"/></geometry></visual>
    <collision><origin xyz="-0.003441 -0.002002 0.010616" rpy="0.327439 0.149255 -1.456575"/><geometry><cylinder radius="0.006690" length="0.022676"/></geometry></collision>
    <inertial><origin xyz="-0.003441 -0.002002 0.010616"/><mass value="0.01000"/><inertia ixx="2.0569e-06" ixy="0" ixz="0" iyy="2.0569e-06" iyz="0" izz="2.0569e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.010496" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010496"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010496" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010496"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010496"/><mass value="0.01000"/><inertia ixx="4.4066e-07" ixy="0" ixz="0" iyy="4.4066e-07" iyz="0" izz="4.4066e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.070677 0.024990 0.099784" rpy="0.444153 0.786319 -3.126165"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.084010 -0.335108 -0.711196"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.025582 0.030549 -0.041856" rpy="0.258027 0.708240 1.401193"/>
    <axis xyz="0.748610 0.326812 0.576868"/>
    <limit lower="-1.01749" upper="0.47679" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.027842 -0.004399 -0.033639" rpy="2.243762 0.423064 0.446449"/>
    <axis xyz="-0.507532 -0.691139 0.514527"/>
    <limit lower="-0.16094" upper="0.99430" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.023877 -0.004483 0.017530" rpy="-2.190482 -0.428450 -0.735798"/>
    <axis xyz="-0.293490 -0.144042 0.945048"/>
    <limit lower="-0.70611" upper="-0.05842" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.011947 -0.006108 0.002779" rpy="1.759491 -0.476372 0.291219"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.025582 -0.030549 -0.041856" rpy="3.114510 -0.000000 -1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08710" upper="0.43743" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.046378" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49679" upper="1.53676" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.26830" offset="0.10799"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.013829" rpy="-0.643447 -0.321283 -0.345610"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.025582 0.000000 -0.041856" rpy="3.028486 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75350" upper="0.35657" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.026073" rpy="1.739440 0.310686 -1.052782"/>
    <axis xyz="-0.471450 -0.003402 0.881886"/>
    <limit lower="-0.61401" upper="-0.01401" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.007951 0.024413 -0.004157" rpy="1.752637 0.489926 -2.376966"/>
    <axis xyz="0.112706 -0.982438 -0.148702"/>
    <limit lower="0.06807" upper="0.85636" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.006882 -0.004003 0.021233" rpy="0.327439 0.149255 -1.456575"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.31714" upper="1.32418" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="1.15064" offset="0.28882"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.020992" rpy="-2.689998 1.020339 2.827735"/>
  </joint>
</robot>
