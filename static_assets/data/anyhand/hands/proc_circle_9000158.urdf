<?xml version="1.0"?>
<robot name="proc_circle_9000158">
  <link name="palm">
    <visual><origin xyz="0.000186 0.015630 -0.006894" rpy="-2.003846 -0.277782 0.114205"/><geometry><cylinder radius="0.049642" length="0.034168"/></geometry></visual>
    <collision><origin xyz="0.000186 0.015630 -0.006894" rpy="-2.003846 -0.277782 0.114205"/><geometry><cylinder radius="0.049642" length="0.034168"/></geometry></collision>
    <inertial><origin xyz="0.000186 0.015630 -0.006894"/><mass value="0.30000"/><inertia ixx="2.9572e-04" ixy="0" ixz="0" iyy="2.9572e-04" iyz="0" izz="2.9572e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007824"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007824"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2243e-07" ixy="0" ixz="0" iyy="1.2243e-07" iyz="0" izz="1.2243e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.028067" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015648 0.015648 0.056135"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.028067" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015648 0.015648 0.056135"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.028067"/><mass value="0.01000"/><inertia ixx="3.1511e-06" ixy="0" ixz="0" iyy="3.1511e-06" iyz="0" izz="3.1511e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013278" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013278"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013278" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013278"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013278"/><mass value="0.01000"/><inertia ixx="7.0518e-07" ixy="0" ixz="0" iyy="7.0518e-07" iyz="0" izz="7.0518e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007824"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007824"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.2243e-07" ixy="0" ixz="0" iyy="1.2243e-07" iyz="0" izz="1.2243e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016158" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007824" length="0.032316"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016158" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007824" length="0.032316"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016158"/><mass value="0.01000"/><inertia ixx="4.1773e-06" ixy="0" ixz="0" iyy="4.1773e-06" iyz="0" izz="4.1773e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.015405" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007198" length="0.030810"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015405" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007198" length="0.030810"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015405"/><mass value="0.01000"/><inertia ixx="3.7970e-06" ixy="0" ixz="0" iyy="3.7970e-06" iyz="0" izz="3.7970e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.007830 -0.007037 -0.008305" rpy="2.622610 -0.776648 -1.725665"/><geometry><cylinder radius="0.006572" length="0.026817"/></geometry></visual>
    <collision><origin xyz="-0.007830 -0.007037 -0.008305" rpy="2.622610 -0.776648 -1.725665"/><geometry><cylinder radius="0.006572" length="0.026817"/></geometry></collision>
    <inertial><origin xyz="-0.007830 -0.007037 -0.008305"/><mass value="0.01000"/><inertia ixx="2.8767e-06" ixy="0" ixz="0" iyy="2.8767e-06" iyz="0" izz="2.8767e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007824"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007824"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2243e-07" ixy="0" ixz="0" iyy="1.2243e-07" iyz="0" izz="1.2243e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.048632" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007824" length="0.097265"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.048632" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007824" length="0.097265"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.048632"/><mass value="0.01000"/><inertia ixx="3.7842e-05" ixy="0" ixz="0" iyy="3.7842e-05" iyz="0" izz="3.7842e-05"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003325" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006650"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003325" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006650"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003325"/><mass value="0.00400"/><inertia ixx="7.0766e-08" ixy="0" ixz="0" iyy="7.0766e-08" iyz="0" izz="7.0766e-08"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.007520 0.054417 0.014155" rpy="1.738145 0.210161 -3.059270"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.32560" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15486" upper="1.40676" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.056135" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02559" upper="1.38282" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.034337 0.035197 -0.028290" rpy="-2.794075 -1.047885 0.859390"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.32560" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08774" upper="0.48598" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.032316" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.31199" upper="0.14431" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.86184" offset="-0.32453"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.030810" rpy="-2.438632 0.623571 -1.706743"/>
    <axis xyz="-0.110021 -0.704730 0.700893"/>
    <limit lower="-0.41387" upper="1.69351" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.27556" offset="0.25602"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.015660 -0.014074 -0.016609" rpy="2.622610 -0.776648 -1.725665"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.023120 0.029609 -0.042508" rpy="-2.240647 0.642942 -0.348642"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.32560" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.40676" upper="0.15486" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="-0.000000 0.000000 0.097265" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
