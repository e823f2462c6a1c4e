<?xml version="1.0"?>
<robot name="proc_opposed_9000276">
  <link name="palm">
    <visual><origin xyz="-0.006765 -0.016805 0.008003" rpy="-1.154779 0.012159 2.764251"/><geometry><box size="0.082527 0.076917 0.039609"/></geometry></visual>
    <collision><origin xyz="-0.006765 -0.016805 0.008003" rpy="-1.154779 0.012159 2.764251"/><geometry><box size="0.082527 0.076917 0.039609"/></geometry></collision>
    <inertial><origin xyz="-0.006765 -0.016805 0.008003"/><mass value="0.30000"/><inertia ixx="2.0432e-04" ixy="0" ixz="0" iyy="2.0432e-04" iyz="0" izz="2.0432e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.002484 0.001103 0.002935" rpy="0.630166 -0.431897 2.509630"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.002484 0.001103 0.002935" rpy="0.630166 -0.431897 2.509630"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.002484 0.001103 0.002935"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.004706 -0.003578 0.003748" rpy="-0.996115 -0.172614 -2.331662"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.004706 -0.003578 0.003748" rpy="-0.996115 -0.172614 -2.331662"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.004706 -0.003578 0.003748"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008596"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008596"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4777e-07" ixy="0" ixz="0" iyy="1.4777e-07" iyz="0" izz="1.4777e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.018173" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008596" length="0.036346"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018173" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008596" length="0.036346"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018173"/><mass value="0.01000"/><inertia ixx="5.2841e-06" ixy="0" ixz="0" iyy="5.2841e-06" iyz="0" izz="5.2841e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.010518" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007908" length="0.021036"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010518" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007908" length="0.021036"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010518"/><mass value="0.01000"/><inertia ixx="1.7701e-06" ixy="0" ixz="0" iyy="1.7701e-06" iyz="0" izz="1.7701e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007394" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014440 0.014440 0.014788"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007394" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014440 0.014440 0.014788"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007394"/><mass value="0.01000"/><inertia ixx="2.1868e-07" ixy="0" ixz="0" iyy="2.1868e-07" iyz="0" izz="2.1868e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.005838" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013065 0.013065 0.011677"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005838" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013065 0.013065 0.011677"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005838"/><mass value="0.01000"/><inertia ixx="1.7070e-07" ixy="0" ixz="0" iyy="1.7070e-07" iyz="0" izz="1.7070e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008596"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008596"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4777e-07" ixy="0" ixz="0" iyy="1.4777e-07" iyz="0" izz="1.4777e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.019313 0.006104 -0.023254" rpy="-2.829767 -0.656295 2.349450"/><geometry><cylinder radius="0.008596" length="0.061677"/></geometry></visual>
    <collision><origin xyz="-0.019313 0.006104 -0.023254" rpy="-2.829767 -0.656295 2.349450"/><geometry><cylinder radius="0.008596" length="0.061677"/></geometry></collision>
    <inertial><origin xyz="-0.019313 0.006104 -0.023254"/><mass value="0.01000"/><inertia ixx="1.5216e-05" ixy="0" ixz="0" iyy="1.5216e-05" iyz="0" izz="1.5216e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.008295 -0.005096 -0.008151" rpy="-2.522601 -0.662972 2.834256"/><geometry><box size="0.015816 0.015816 0.025395"/></geometry></visual>
    <collision><origin xyz="-0.008295 -0.005096 -0.008151" rpy="-2.522601 -0.662972 2.834256"/><geometry><box size="0.015816 0.015816 0.025395"/></geometry></collision>
    <inertial><origin xyz="-0.008295 -0.005096 -0.008151"/><mass value="0.01000"/><inertia ixx="6.4488e-07" ixy="0" ixz="0" iyy="6.4488e-07" iyz="0" izz="6.4488e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.324612 1.179835 1.969818"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.723076 1.096030 0.462717"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.016183 0.044116 -0.031326" rpy="-3.023016 -0.973558 2.121470"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.35307" upper="0.35307" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.54384" upper="0.35567" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.036346" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06224" upper="0.69585" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.021036" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02566" upper="0.69876" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.014788" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69028" upper="-0.09028" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.011677" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.051320 0.007210 -0.022442" rpy="2.696772 0.973558 -1.020123"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.31559" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.884871 0.676767 2.365597"/>
    <axis xyz="0.556420 -0.563977 -0.610185"/>
    <limit lower="-1.12245" upper="0.37200" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.038627 0.012209 -0.046508" rpy="0.235765 -0.057110 -0.680741"/>
    <axis xyz="-0.751235 0.238437 0.615462"/>
    <limit lower="-0.22351" upper="0.98690" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.74302" offset="0.10290"/>
  </joint>
</robot>
