<?xml version="1.0"?>
<robot name="proc_circle_9000153">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.110312" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012565" length="0.220623"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.110312" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012565" length="0.220623"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.110312"/><mass value="0.50000"/><inertia ixx="9.7349e-03" ixy="0" ixz="0" iyy="9.7349e-03" iyz="0" izz="9.7349e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.006542 0.009895 0.004220" rpy="1.187236 0.460960 -2.735005"/><geometry><box size="0.117756 0.117756 0.025181"/></geometry></visual>
    <collision><origin xyz="-0.006542 0.009895 0.004220" rpy="1.187236 0.460960 -2.735005"/><geometry><box size="0.117756 0.117756 0.025181"/></geometry></collision>
    <inertial><origin xyz="-0.006542 0.009895 0.004220"/><mass value="0.30000"/><inertia ixx="4.1600e-04" ixy="0" ixz="0" iyy="4.1600e-04" iyz="0" izz="4.1600e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.106942 -0.653577 1.944100"/><geometry><sphere radius="0.008184"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.106942 -0.653577 1.944100"/><geometry><sphere radius="0.008184"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3395e-07" ixy="0" ixz="0" iyy="1.3395e-07" iyz="0" izz="1.3395e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025942" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016368 0.016368 0.051885"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025942" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016368 0.016368 0.051885"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025942"/><mass value="0.01000"/><inertia ixx="2.6920e-06" ixy="0" ixz="0" iyy="2.6920e-06" iyz="0" izz="2.6920e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011410" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007529" length="0.022820"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011410" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007529" length="0.022820"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011410"/><mass value="0.01000"/><inertia ixx="2.0830e-06" ixy="0" ixz="0" iyy="2.0830e-06" iyz="0" izz="2.0830e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008184"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008184"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3395e-07" ixy="0" ixz="0" iyy="1.3395e-07" iyz="0" izz="1.3395e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.009633 0.019672 -0.000211" rpy="1.634295 -1.418613 2.623471"/><geometry><box size="0.016368 0.016368 0.043809"/></geometry></visual>
    <collision><origin xyz="0.009633 0.019672 -0.000211" rpy="1.634295 -1.418613 2.623471"/><geometry><box size="0.016368 0.016368 0.043809"/></geometry></collision>
    <inertial><origin xyz="0.009633 0.019672 -0.000211"/><mass value="0.01000"/><inertia ixx="1.9192e-06" ixy="0" ixz="0" iyy="1.9192e-06" iyz="0" izz="1.9192e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.011142" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007529" length="0.022284"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011142" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007529" length="0.022284"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011142"/><mass value="0.01000"/><inertia ixx="1.9862e-06" ixy="0" ixz="0" iyy="1.9862e-06" iyz="0" izz="1.9862e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.973910 -0.546416 1.297188"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.216537 0.980091 1.143387"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.020368 -0.039783 -0.035365" rpy="-2.671720 1.251866 2.274477"/>
    <axis xyz="0.931948 0.072862 0.355196"/>
    <limit lower="-0.33891" upper="0.33891" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.106942 -0.653577 1.944100"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.30999" upper="0.22352" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.051885" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.65574" upper="0.40257" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.27700" offset="0.06713"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.022820" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.026606 0.035912 -0.035365" rpy="3.030781 -0.000000 2.503968"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.26756" upper="0.26756" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.581507 -0.455332 1.717967"/>
    <axis xyz="-0.131700 0.075078 0.988442"/>
    <limit lower="-0.26690" upper="1.21673" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.019265 0.039343 -0.000421" rpy="1.634295 -1.418613 2.623471"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.33116" upper="0.19860" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.022284" rpy="0.618381 -0.754065 -0.148725"/>
  </joint>
</robot>
