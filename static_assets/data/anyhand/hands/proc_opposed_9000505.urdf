<?xml version="1.0"?>
<robot name="proc_opposed_9000505">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.011363" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.058847 0.076215 0.022727"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011363" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.058847 0.076215 0.022727"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011363"/><mass value="0.30000"/><inertia ixx="1.7426e-04" ixy="0" ixz="0" iyy="1.7426e-04" iyz="0" izz="1.7426e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.003780 0.005646 -0.001682" rpy="1.874244 0.636887 -2.367519"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.003780 0.005646 -0.001682" rpy="1.874244 0.636887 -2.367519"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.003780 0.005646 -0.001682"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.034983" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014507 0.014507 0.069965"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.034983" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014507 0.014507 0.069965"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.034983"/><mass value="0.01000"/><inertia ixx="4.8951e-06" ixy="0" ixz="0" iyy="4.8951e-06" iyz="0" izz="4.8951e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.021579" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007254" length="0.043158"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021579" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007254" length="0.043158"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021579"/><mass value="0.01000"/><inertia ixx="7.4506e-06" ixy="0" ixz="0" iyy="7.4506e-06" iyz="0" izz="7.4506e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.003086 0.005003 -0.001875" rpy="2.791455 -1.241319 1.386503"/><geometry><cylinder radius="0.006673" length="0.012341"/></geometry></visual>
    <collision><origin xyz="0.003086 0.005003 -0.001875" rpy="2.791455 -1.241319 1.386503"/><geometry><cylinder radius="0.006673" length="0.012341"/></geometry></collision>
    <inertial><origin xyz="0.003086 0.005003 -0.001875"/><mass value="0.01000"/><inertia ixx="6.0916e-07" ixy="0" ixz="0" iyy="6.0916e-07" iyz="0" izz="6.0916e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000969 0.002909 0.003119" rpy="-0.506570 0.617197 1.128113"/><geometry><box size="0.012186 0.012186 0.008747"/></geometry></visual>
    <collision><origin xyz="-0.000969 0.002909 0.003119" rpy="-0.506570 0.617197 1.128113"/><geometry><box size="0.012186 0.012186 0.008747"/></geometry></collision>
    <inertial><origin xyz="-0.000969 0.002909 0.003119"/><mass value="0.01000"/><inertia ixx="1.4850e-07" ixy="0" ixz="0" iyy="1.4850e-07" iyz="0" izz="1.4850e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.001045 -0.000476 0.001197" rpy="0.276542 -0.722499 0.021946"/><geometry><sphere radius="0.005513"/></geometry></visual>
    <collision><origin xyz="-0.001045 -0.000476 0.001197" rpy="0.276542 -0.722499 0.021946"/><geometry><sphere radius="0.005513"/></geometry></collision>
    <inertial><origin xyz="-0.001045 -0.000476 0.001197"/><mass value="0.01000"/><inertia ixx="1.2156e-07" ixy="0" ixz="0" iyy="1.2156e-07" iyz="0" izz="1.2156e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003083" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006166"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003083" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006166"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003083"/><mass value="0.00400"/><inertia ixx="6.0824e-08" ixy="0" ixz="0" iyy="6.0824e-08" iyz="0" izz="6.0824e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.047968" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007254" length="0.095936"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.047968" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007254" length="0.095936"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.047968"/><mass value="0.01000"/><inertia ixx="3.6815e-05" ixy="0" ixz="0" iyy="3.6815e-05" iyz="0" izz="3.6815e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.009989 -0.005657 -0.014493" rpy="-2.473856 0.058516 -2.160139"/><geometry><cylinder radius="0.007254" length="0.036976"/></geometry></visual>
    <collision><origin xyz="0.009989 -0.005657 -0.014493" rpy="-2.473856 0.058516 -2.160139"/><geometry><cylinder radius="0.007254" length="0.036976"/></geometry></collision>
    <inertial><origin xyz="0.009989 -0.005657 -0.014493"/><mass value="0.01000"/><inertia ixx="5.4690e-06" ixy="0" ixz="0" iyy="5.4690e-06" iyz="0" izz="5.4690e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.016794" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013347 0.013347 0.033587"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016794" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013347 0.013347 0.033587"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016794"/><mass value="0.01000"/><inertia ixx="1.1281e-06" ixy="0" ixz="0" iyy="1.1281e-06" iyz="0" izz="1.1281e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.002095 0.005237 0.012491" rpy="0.110398 0.410358 1.461246"/><geometry><box size="0.012186 0.012186 0.027411"/></geometry></visual>
    <collision><origin xyz="0.002095 0.005237 0.012491" rpy="0.110398 0.410358 1.461246"/><geometry><box size="0.012186 0.012186 0.027411"/></geometry></collision>
    <inertial><origin xyz="0.002095 0.005237 0.012491"/><mass value="0.01000"/><inertia ixx="7.5135e-07" ixy="0" ixz="0" iyy="7.5135e-07" iyz="0" izz="7.5135e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.025461" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014507 0.014507 0.050921"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025461" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014507 0.014507 0.050921"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025461"/><mass value="0.01000"/><inertia ixx="2.5930e-06" ixy="0" ixz="0" iyy="2.5930e-06" iyz="0" izz="2.5930e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.016665" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006673" length="0.033330"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016665" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006673" length="0.033330"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016665"/><mass value="0.01000"/><inertia ixx="4.4435e-06" ixy="0" ixz="0" iyy="4.4435e-06" iyz="0" izz="4.4435e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.011611" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006093" length="0.023222"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011611" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006093" length="0.023222"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011611"/><mass value="0.01000"/><inertia ixx="2.1570e-06" ixy="0" ixz="0" iyy="2.1570e-06" iyz="0" izz="2.1570e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.281339 -0.570492 0.751932"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.021540 -0.014030 0.037593" rpy="1.012710 0.874495 0.289438"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.19560" upper="0.19821" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.032709 -0.010704 0.023652" rpy="1.028312 0.874495 0.289438"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67718" upper="0.32280" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.043158" rpy="1.929387 -0.523706 1.502275"/>
    <axis xyz="0.059291 0.318069 0.946212"/>
    <limit lower="-0.12461" upper="0.66560" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.006171 0.010007 -0.003751" rpy="2.580002 -0.301401 2.733921"/>
    <axis xyz="0.349334 0.736894 -0.578751"/>
    <limit lower="0.04803" upper="0.90466" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.001939 0.005818 0.006237" rpy="-1.485257 0.933182 0.184605"/>
    <axis xyz="0.749975 0.016461 0.661261"/>
    <limit lower="0.31683" upper="1.05836" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.74890" offset="0.33086"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="-0.002091 -0.000952 0.002395" rpy="0.276542 -0.722499 0.021946"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.043877 -0.007378 0.009712" rpy="1.124481 0.874495 0.289438"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01325" upper="0.17771" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.095936" rpy="-2.614999 -0.044256 1.094239"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="-0.009336 -0.044214 0.005653" rpy="-1.314181 -0.036281 -0.140261"/>
    <axis xyz="-0.554864 -0.829883 -0.058482"/>
    <limit lower="-0.32344" upper="0.72207" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.019978 -0.011314 -0.028985" rpy="-2.473856 0.058516 -2.160139"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13607" upper="0.15622" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.14039" offset="-0.26263"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.033587" rpy="0.396975 -0.153466 -1.469175"/>
    <axis xyz="0.100255 0.911481 -0.398938"/>
    <limit lower="-0.07824" upper="0.69967" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.64840" offset="0.18147"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.004190 0.010473 0.024982" rpy="0.110398 0.410358 1.461246"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="finger_mount"/><child link="f4_l1"/>
    <origin xyz="0.013002 -0.037562 -0.022227" rpy="-1.306570 -0.874495 -2.852154"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40937" upper="1.05313" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.050921" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.12549" upper="0.37631" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.95850" offset="-0.06607"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.033330" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.16658" upper="0.52033" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.08506" offset="0.02614"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.023222" rpy="-0.610555 0.593383 -0.150136"/>
  </joint>
</robot>
