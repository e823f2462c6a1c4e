<?xml version="1.0"?>
<robot name="proc_circle_9000114">
  <link name="palm">
    <visual><origin xyz="0.009263 -0.008009 0.003709" rpy="-0.996194 -1.008212 -2.784797"/><geometry><box size="0.102260 0.102260 0.025590"/></geometry></visual>
    <collision><origin xyz="0.009263 -0.008009 0.003709" rpy="-0.996194 -1.008212 -2.784797"/><geometry><box size="0.102260 0.102260 0.025590"/></geometry></collision>
    <inertial><origin xyz="0.009263 -0.008009 0.003709"/><mass value="0.30000"/><inertia ixx="3.1372e-04" ixy="0" ixz="0" iyy="3.1372e-04" iyz="0" izz="3.1372e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.016271" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010051" length="0.032542"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016271" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010051" length="0.032542"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016271"/><mass value="0.01000"/><inertia ixx="4.2360e-06" ixy="0" ixz="0" iyy="4.2360e-06" iyz="0" izz="4.2360e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.010441 -0.005083 0.006963" rpy="-0.825754 0.709834 2.565078"/><geometry><cylinder radius="0.009247" length="0.027079"/></geometry></visual>
    <collision><origin xyz="-0.010441 -0.005083 0.006963" rpy="-0.825754 0.709834 2.565078"/><geometry><cylinder radius="0.009247" length="0.027079"/></geometry></collision>
    <inertial><origin xyz="-0.010441 -0.005083 0.006963"/><mass value="0.01000"/><inertia ixx="2.9330e-06" ixy="0" ixz="0" iyy="2.9330e-06" iyz="0" izz="2.9330e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010327" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016885 0.016885 0.020655"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010327" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016885 0.016885 0.020655"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010327"/><mass value="0.01000"/><inertia ixx="4.2661e-07" ixy="0" ixz="0" iyy="4.2661e-07" iyz="0" izz="4.2661e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 -0.000000 0.006225" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007638"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006225" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007638"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006225"/><mass value="0.01000"/><inertia ixx="2.3339e-07" ixy="0" ixz="0" iyy="2.3339e-07" iyz="0" izz="2.3339e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.001779 -0.003540 0.001596" rpy="1.027535 0.762647 0.070447"/><geometry><sphere radius="0.008543"/></geometry></visual>
    <collision><origin xyz="0.001779 -0.003540 0.001596" rpy="1.027535 0.762647 0.070447"/><geometry><sphere radius="0.008543"/></geometry></collision>
    <inertial><origin xyz="0.001779 -0.003540 0.001596"/><mass value="0.00400"/><inertia ixx="1.1677e-07" ixy="0" ixz="0" iyy="1.1677e-07" iyz="0" izz="1.1677e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017681" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010051" length="0.035363"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017681" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010051" length="0.035363"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017681"/><mass value="0.01000"/><inertia ixx="5.0021e-06" ixy="0" ixz="0" iyy="5.0021e-06" iyz="0" izz="5.0021e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012358" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018493 0.018493 0.024716"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012358" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018493 0.018493 0.024716"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012358"/><mass value="0.01000"/><inertia ixx="6.1087e-07" ixy="0" ixz="0" iyy="6.1087e-07" iyz="0" izz="6.1087e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000303 0.005959 -0.000127" rpy="1.667216 1.348052 -3.098377"/><geometry><sphere radius="0.008443"/></geometry></visual>
    <collision><origin xyz="0.000303 0.005959 -0.000127" rpy="1.667216 1.348052 -3.098377"/><geometry><sphere radius="0.008443"/></geometry></collision>
    <inertial><origin xyz="0.000303 0.005959 -0.000127"/><mass value="0.01000"/><inertia ixx="2.8511e-07" ixy="0" ixz="0" iyy="2.8511e-07" iyz="0" izz="2.8511e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023003" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020101 0.020101 0.046007"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023003" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020101 0.020101 0.046007"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023003"/><mass value="0.01000"/><inertia ixx="2.1166e-06" ixy="0" ixz="0" iyy="2.1166e-06" iyz="0" izz="2.1166e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005628 -0.002701 0.004686" rpy="0.898179 -0.270968 -0.913319"/><geometry><cylinder radius="0.009247" length="0.015611"/></geometry></visual>
    <collision><origin xyz="-0.005628 -0.002701 0.004686" rpy="0.898179 -0.270968 -0.913319"/><geometry><cylinder radius="0.009247" length="0.015611"/></geometry></collision>
    <inertial><origin xyz="-0.005628 -0.002701 0.004686"/><mass value="0.01000"/><inertia ixx="9.7485e-07" ixy="0" ixz="0" iyy="9.7485e-07" iyz="0" izz="9.7485e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.004289" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008443"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004289" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008443"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004289"/><mass value="0.01000"/><inertia ixx="2.8511e-07" ixy="0" ixz="0" iyy="2.8511e-07" iyz="0" izz="2.8511e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.016370" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010051" length="0.032740"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016370" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010051" length="0.032740"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016370"/><mass value="0.01000"/><inertia ixx="4.2876e-06" ixy="0" ixz="0" iyy="4.2876e-06" iyz="0" izz="4.2876e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.013405" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009247" length="0.026809"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013405" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009247" length="0.026809"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013405"/><mass value="0.01000"/><inertia ixx="2.8749e-06" ixy="0" ixz="0" iyy="2.8749e-06" iyz="0" izz="2.8749e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.011931 0.002511 0.004929" rpy="-1.179794 -0.182249 -1.437960"/><geometry><box size="0.016885 0.016885 0.026302"/></geometry></visual>
    <collision><origin xyz="0.011931 0.002511 0.004929" rpy="-1.179794 -0.182249 -1.437960"/><geometry><box size="0.016885 0.016885 0.026302"/></geometry></collision>
    <inertial><origin xyz="0.011931 0.002511 0.004929"/><mass value="0.01000"/><inertia ixx="6.9178e-07" ixy="0" ixz="0" iyy="6.9178e-07" iyz="0" izz="6.9178e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.002654 -0.000440 0.004680" rpy="-0.286823 0.442036 2.702294"/><geometry><sphere radius="0.007638"/></geometry></visual>
    <collision><origin xyz="-0.002654 -0.000440 0.004680" rpy="-0.286823 0.442036 2.702294"/><geometry><sphere radius="0.007638"/></geometry></collision>
    <inertial><origin xyz="-0.002654 -0.000440 0.004680"/><mass value="0.01000"/><inertia ixx="2.3339e-07" ixy="0" ixz="0" iyy="2.3339e-07" iyz="0" izz="2.3339e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="-0.004229 -0.013611 -0.026469" rpy="2.700957 0.230962 0.150713"/><geometry><box size="0.020101 0.020101 0.060126"/></geometry></visual>
    <collision><origin xyz="-0.004229 -0.013611 -0.026469" rpy="2.700957 0.230962 0.150713"/><geometry><box size="0.020101 0.020101 0.060126"/></geometry></collision>
    <inertial><origin xyz="-0.004229 -0.013611 -0.026469"/><mass value="0.01000"/><inertia ixx="3.6151e-06" ixy="0" ixz="0" iyy="3.6151e-06" iyz="0" izz="3.6151e-06"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.900960 -0.464212 1.010114"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.032113 -0.014118 -0.037641" rpy="3.140556 0.000000 -1.156590"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.39850" upper="0.80369" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.032542" rpy="-0.630566 0.880607 3.091261"/>
    <axis xyz="0.635877 -0.413446 0.651708"/>
    <limit lower="-0.58534" upper="0.01466" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.020881 -0.010165 0.013925" rpy="-0.825754 0.709834 2.565078"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.12357" upper="0.69666" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.020655" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.68030" upper="0.17392" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-0.91952" offset="0.01029"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.000000 -0.000000 0.012449" rpy="-1.147139 -0.429575 0.654598"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.023974 0.025609 -0.037641" rpy="3.099005 -0.000000 -2.389152"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.39850" upper="0.80369" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.035363" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.13350" upper="1.23568" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.024716" rpy="1.592092 -0.050824 -1.793622"/>
    <axis xyz="-0.220701 -0.009544 -0.975295"/>
    <limit lower="-0.13946" upper="1.32958" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="0.99990" offset="0.04402"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000606 0.011918 -0.000254" rpy="1.667216 1.348052 -3.098377"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.014667 0.031866 -0.037641" rpy="2.923442 0.000000 2.710244"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.39850" upper="0.80369" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.046007" rpy="-0.522888 0.805314 0.555163"/>
    <axis xyz="-0.588824 0.762655 -0.267664"/>
    <limit lower="-0.73105" upper="-0.07430" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.011257 -0.005402 0.009372" rpy="0.898179 -0.270968 -0.913319"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.03219" upper="0.92870" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.033270 -0.011122 -0.037641" rpy="2.962901 -0.000000 1.248188"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.39850" upper="0.80369" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.032740" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08723" upper="0.88847" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.026809" rpy="0.471119 -1.136661 1.255958"/>
    <axis xyz="0.130252 -0.974775 0.181242"/>
    <limit lower="0.03261" upper="0.76405" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.023862 0.005021 0.009858" rpy="1.069220 0.061274 2.309352"/>
    <axis xyz="-0.818059 0.384426 -0.427781"/>
    <limit lower="-0.00850" upper="0.84561" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="1.03101" offset="0.00788"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.005308 -0.000880 0.009360" rpy="-0.286823 0.442036 2.702294"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="finger_mount"/><child link="f4_l1"/>
    <origin xyz="-0.001967 -0.035024 -0.037641" rpy="0.388125 -0.161277 -0.279870"/>
    <axis xyz="-0.962412 -0.146156 0.228915"/>
    <limit lower="-0.80369" upper="0.39850" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
</robot>
