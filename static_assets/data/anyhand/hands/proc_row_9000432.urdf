<?xml version="1.0"?>
<robot name="proc_row_9000432">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.041291 -0.001480 0.025966" rpy="-0.897601 0.548264 2.000553"/><geometry><box size="0.064400 0.023852 0.097598"/></geometry></visual>
    <collision><origin xyz="-0.041291 -0.001480 0.025966" rpy="-0.897601 0.548264 2.000553"/><geometry><box size="0.064400 0.023852 0.097598"/></geometry></collision>
    <inertial><origin xyz="-0.041291 -0.001480 0.025966"/><mass value="0.30000"/><inertia ixx="2.8576e-04" ixy="0" ixz="0" iyy="2.8576e-04" iyz="0" izz="2.8576e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010089"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010089"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0358e-07" ixy="0" ixz="0" iyy="2.0358e-07" iyz="0" izz="2.0358e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.004320 0.023402 -0.012498" rpy="-2.362993 -0.859115 0.837234"/><geometry><box size="0.020178 0.020178 0.053759"/></geometry></visual>
    <collision><origin xyz="-0.004320 0.023402 -0.012498" rpy="-2.362993 -0.859115 0.837234"/><geometry><box size="0.020178 0.020178 0.053759"/></geometry></collision>
    <inertial><origin xyz="-0.004320 0.023402 -0.012498"/><mass value="0.01000"/><inertia ixx="2.8901e-06" ixy="0" ixz="0" iyy="2.8901e-06" iyz="0" izz="2.8901e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012202" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.012202"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012202" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.012202"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012202"/><mass value="0.01000"/><inertia ixx="5.9555e-07" ixy="0" ixz="0" iyy="5.9555e-07" iyz="0" izz="5.9555e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009172"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009172"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6825e-07" ixy="0" ixz="0" iyy="1.6825e-07" iyz="0" izz="1.6825e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.040360 0.016293 0.007812" rpy="-1.390778 -0.163729 -1.216763"/><geometry><box size="0.018344 0.018344 0.088440"/></geometry></visual>
    <collision><origin xyz="0.040360 0.016293 0.007812" rpy="-1.390778 -0.163729 -1.216763"/><geometry><box size="0.018344 0.018344 0.088440"/></geometry></collision>
    <inertial><origin xyz="0.040360 0.016293 0.007812"/><mass value="0.01000"/><inertia ixx="7.8217e-06" ixy="0" ixz="0" iyy="7.8217e-06" iyz="0" izz="7.8217e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.009116" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016876 0.016876 0.018232"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009116" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016876 0.016876 0.018232"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009116"/><mass value="0.01000"/><inertia ixx="3.3239e-07" ixy="0" ixz="0" iyy="3.3239e-07" iyz="0" izz="3.3239e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="2.960844 -0.673726 -1.167062"/><geometry><sphere radius="0.009172"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="2.960844 -0.673726 -1.167062"/><geometry><sphere radius="0.009172"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6825e-07" ixy="0" ixz="0" iyy="1.6825e-07" iyz="0" izz="1.6825e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016420" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018344 0.018344 0.032840"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016420" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018344 0.018344 0.032840"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016420"/><mass value="0.01000"/><inertia ixx="1.0785e-06" ixy="0" ixz="0" iyy="1.0785e-06" iyz="0" izz="1.0785e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.009436" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008438" length="0.018872"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009436" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008438" length="0.018872"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009436"/><mass value="0.01000"/><inertia ixx="1.4246e-06" ixy="0" ixz="0" iyy="1.4246e-06" iyz="0" izz="1.4246e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.007822 0.002669 -0.002954" rpy="-1.919727 0.176588 1.178117"/><geometry><box size="0.015409 0.015409 0.017554"/></geometry></visual>
    <collision><origin xyz="-0.007822 0.002669 -0.002954" rpy="-1.919727 0.176588 1.178117"/><geometry><box size="0.015409 0.015409 0.017554"/></geometry></collision>
    <inertial><origin xyz="-0.007822 0.002669 -0.002954"/><mass value="0.01000"/><inertia ixx="3.0813e-07" ixy="0" ixz="0" iyy="3.0813e-07" iyz="0" izz="3.0813e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.008777" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008777"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008777" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008777"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008777"/><mass value="0.01000"/><inertia ixx="3.0812e-07" ixy="0" ixz="0" iyy="3.0812e-07" iyz="0" izz="3.0812e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.006621 -0.080357 0.025171" rpy="-0.288660 -0.855226 -2.086437"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.001568 -0.001389 0.047891" rpy="-0.561297 0.026128 -1.551386"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.60543" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.061299 0.161417 1.111823"/>
    <axis xyz="0.437269 0.485125 0.757265"/>
    <limit lower="-0.10539" upper="1.64690" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.008640 0.046804 -0.024995" rpy="-2.362993 -0.859115 0.837234"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05842" upper="1.15685" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.024404" rpy="-0.625757 -0.304356 1.446097"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.086885 -0.018078 0.065223" rpy="-0.941630 0.600128 1.919551"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.44207" upper="0.44207" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.123730 -1.149861 0.578855"/>
    <axis xyz="0.342047 -0.925438 0.162998"/>
    <limit lower="-0.03066" upper="1.14518" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.080720 0.032586 0.015623" rpy="-1.390778 -0.163729 -1.216763"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03060" upper="0.90152" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.70768" offset="0.04110"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.018232" rpy="-1.877260 -0.541070 1.828467"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.096262 0.012943 0.052081" rpy="2.806833 -0.519904 1.310494"/>
    <axis xyz="-0.948681 -0.283317 0.140487"/>
    <limit lower="-0.26241" upper="0.26241" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.960844 -0.673726 -1.167062"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74999" upper="-0.04138" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.032840" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.55553" upper="0.06960" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.018872" rpy="2.406816 1.099975 0.590855"/>
    <axis xyz="-0.376714 -0.909520 0.175672"/>
    <limit lower="-0.81324" upper="0.18748" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.015644 0.005338 -0.005908" rpy="-1.919727 0.176588 1.178117"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12408" upper="0.72043" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.017553" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
