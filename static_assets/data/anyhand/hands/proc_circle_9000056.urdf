<?xml version="1.0"?>
<robot name="proc_circle_9000056">
  <link name="palm">
    <visual><origin xyz="-0.027215 -0.004855 -0.003729" rpy="1.973640 1.222803 -1.013226"/><geometry><cylinder radius="0.041107" length="0.055791"/></geometry></visual>
    <collision><origin xyz="-0.027215 -0.004855 -0.003729" rpy="1.973640 1.222803 -1.013226"/><geometry><cylinder radius="0.041107" length="0.055791"/></geometry></collision>
    <inertial><origin xyz="-0.027215 -0.004855 -0.003729"/><mass value="0.30000"/><inertia ixx="3.7352e-04" ixy="0" ixz="0" iyy="3.7352e-04" iyz="0" izz="3.7352e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.024106" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016987 0.016987 0.048213"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.024106" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016987 0.016987 0.048213"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.024106"/><mass value="0.01000"/><inertia ixx="2.3245e-06" ixy="0" ixz="0" iyy="2.3245e-06" iyz="0" izz="2.3245e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012167" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007814" length="0.024333"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012167" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007814" length="0.024333"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012167"/><mass value="0.01000"/><inertia ixx="2.3685e-06" ixy="0" ixz="0" iyy="2.3685e-06" iyz="0" izz="2.3685e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012056" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014269 0.014269 0.024111"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012056" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014269 0.014269 0.024111"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012056"/><mass value="0.01000"/><inertia ixx="5.8136e-07" ixy="0" ixz="0" iyy="5.8136e-07" iyz="0" izz="5.8136e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.035953" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008493" length="0.071906"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035953" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008493" length="0.071906"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035953"/><mass value="0.01000"/><inertia ixx="2.0682e-05" ixy="0" ixz="0" iyy="2.0682e-05" iyz="0" izz="2.0682e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.001567 0.003179 -0.000523" rpy="-1.970118 -1.186131 0.830856"/><geometry><sphere radius="0.007814"/></geometry></visual>
    <collision><origin xyz="-0.001567 0.003179 -0.000523" rpy="-1.970118 -1.186131 0.830856"/><geometry><sphere radius="0.007814"/></geometry></collision>
    <inertial><origin xyz="-0.001567 0.003179 -0.000523"/><mass value="0.01000"/><inertia ixx="2.4422e-07" ixy="0" ixz="0" iyy="2.4422e-07" iyz="0" izz="2.4422e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.011004 -0.024315 -0.027445" rpy="2.374924 0.096088 -0.325723"/><geometry><cylinder radius="0.008493" length="0.076564"/></geometry></visual>
    <collision><origin xyz="-0.011004 -0.024315 -0.027445" rpy="2.374924 0.096088 -0.325723"/><geometry><cylinder radius="0.008493" length="0.076564"/></geometry></collision>
    <inertial><origin xyz="-0.011004 -0.024315 -0.027445"/><mass value="0.01000"/><inertia ixx="2.3448e-05" ixy="0" ixz="0" iyy="2.3448e-05" iyz="0" izz="2.3448e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.003796 0.011975 -0.004595" rpy="1.956194 -0.418402 -2.997966"/><geometry><box size="0.016987 0.016987 0.026752"/></geometry></visual>
    <collision><origin xyz="-0.003796 0.011975 -0.004595" rpy="1.956194 -0.418402 -2.997966"/><geometry><box size="0.016987 0.016987 0.026752"/></geometry></collision>
    <inertial><origin xyz="-0.003796 0.011975 -0.004595"/><mass value="0.01000"/><inertia ixx="7.1568e-07" ixy="0" ixz="0" iyy="7.1568e-07" iyz="0" izz="7.1568e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.010364 -0.007208 0.002648" rpy="-0.986005 -1.189693 1.627439"/><geometry><cylinder radius="0.007814" length="0.025798"/></geometry></visual>
    <collision><origin xyz="-0.010364 -0.007208 0.002648" rpy="-0.986005 -1.189693 1.627439"/><geometry><cylinder radius="0.007814" length="0.025798"/></geometry></collision>
    <inertial><origin xyz="-0.010364 -0.007208 0.002648"/><mass value="0.01000"/><inertia ixx="2.6621e-06" ixy="0" ixz="0" iyy="2.6621e-06" iyz="0" izz="2.6621e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.008431 0.002700 -0.007455" rpy="2.832811 -0.828349 0.718497"/><geometry><box size="0.014269 0.014269 0.023147"/></geometry></visual>
    <collision><origin xyz="0.008431 0.002700 -0.007455" rpy="2.832811 -0.828349 0.718497"/><geometry><box size="0.014269 0.014269 0.023147"/></geometry></collision>
    <inertial><origin xyz="0.008431 0.002700 -0.007455"/><mass value="0.01000"/><inertia ixx="5.3580e-07" ixy="0" ixz="0" iyy="5.3580e-07" iyz="0" izz="5.3580e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.011472" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008493" length="0.022943"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011472" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008493" length="0.022943"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011472"/><mass value="0.01000"/><inertia ixx="2.1055e-06" ixy="0" ixz="0" iyy="2.1055e-06" iyz="0" izz="2.1055e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.002855 0.004063 -0.009476" rpy="-2.666987 0.091460 -0.788363"/><geometry><box size="0.015628 0.015628 0.021397"/></geometry></visual>
    <collision><origin xyz="0.002855 0.004063 -0.009476" rpy="-2.666987 0.091460 -0.788363"/><geometry><box size="0.015628 0.015628 0.021397"/></geometry></collision>
    <inertial><origin xyz="0.002855 0.004063 -0.009476"/><mass value="0.01000"/><inertia ixx="4.5783e-07" ixy="0" ixz="0" iyy="4.5783e-07" iyz="0" izz="4.5783e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008302" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007134" length="0.016604"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008302" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007134" length="0.016604"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008302"/><mass value="0.01000"/><inertia ixx="1.1027e-06" ixy="0" ixz="0" iyy="1.1027e-06" iyz="0" izz="1.1027e-06"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="-0.000000 0.000000 0.007343" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007343"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007343" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007343"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007343"/><mass value="0.01000"/><inertia ixx="2.1567e-07" ixy="0" ixz="0" iyy="2.1567e-07" iyz="0" izz="2.1567e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.060502 -0.037587 -0.005353" rpy="2.148940 1.381920 -0.610829"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14828" upper="0.34059" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.048213" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.17554" upper="-0.05384" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.024333" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.11234" upper="0.93676" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.065302 -0.025420 0.013835" rpy="1.539874 0.529143 -1.315287"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.071906" rpy="1.733755 0.452729 1.285592"/>
    <axis xyz="-0.253009 -0.277124 -0.926924"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.070500 0.009920 0.005763" rpy="-1.069143 -0.771647 -1.159296"/>
    <axis xyz="-0.943049 0.318518 0.095940"/>
    <limit lower="-1.23518" upper="0.36024" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.022009 -0.048630 -0.054889" rpy="-2.391714 0.643185 0.343298"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.066761 0.010976 -0.022900" rpy="-1.506133 0.981648 -0.367049"/>
    <axis xyz="-0.904331 -0.130786 0.406301"/>
    <limit lower="-0.36541" upper="0.92763" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.007592 0.023950 -0.009189" rpy="1.525474 0.238577 -1.511699"/>
    <axis xyz="-0.021057 0.371348 0.928255"/>
    <limit lower="-0.11148" upper="1.05769" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.82687" offset="0.24066"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.020728 -0.014416 0.005297" rpy="0.981014 -0.500430 3.002148"/>
    <axis xyz="0.508960 0.445041 0.736816"/>
    <limit lower="-0.53312" upper="1.18015" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.24766" offset="-0.02722"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.016862 0.005400 -0.014910" rpy="2.832811 -0.828349 0.718497"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.060326 -0.016000 -0.034736" rpy="-1.954492 0.193220 1.720941"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32191" upper="0.73232" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.022943" rpy="2.736525 -0.270095 -0.754709"/>
    <axis xyz="-0.702060 0.706236 0.091332"/>
    <limit lower="-0.87654" upper="-0.07031" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.005709 0.008126 -0.018953" rpy="-2.666987 0.091460 -0.788363"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01213" upper="0.84717" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="0.000000 0.000000 0.016604" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.80670" upper="0.15846" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_tip"/>
    <origin xyz="0.000000 -0.000000 0.014686" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
</robot>
