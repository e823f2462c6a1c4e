<?xml version="1.0"?>
<robot name="proc_circle_9000081">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.054215" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015722" length="0.108429"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054215" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015722" length="0.108429"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054215"/><mass value="0.50000"/><inertia ixx="2.3514e-03" ixy="0" ixz="0" iyy="2.3514e-03" iyz="0" izz="2.3514e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020524" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053832" length="0.041047"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020524" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053832" length="0.041047"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020524"/><mass value="0.30000"/><inertia ixx="3.4775e-04" ixy="0" ixz="0" iyy="3.4775e-04" iyz="0" izz="3.4775e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.418892 -0.688461 -1.810703"/><geometry><sphere radius="0.009138"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.418892 -0.688461 -1.810703"/><geometry><sphere radius="0.009138"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6701e-07" ixy="0" ixz="0" iyy="1.6701e-07" iyz="0" izz="1.6701e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005748 0.012349 -0.015608" rpy="2.462783 0.253525 3.007385"/><geometry><box size="0.018276 0.018276 0.041432"/></geometry></visual>
    <collision><origin xyz="0.005748 0.012349 -0.015608" rpy="2.462783 0.253525 3.007385"/><geometry><box size="0.018276 0.018276 0.041432"/></geometry></collision>
    <inertial><origin xyz="0.005748 0.012349 -0.015608"/><mass value="0.01000"/><inertia ixx="1.7166e-06" ixy="0" ixz="0" iyy="1.7166e-06" iyz="0" izz="1.7166e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011121" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008407" length="0.022241"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011121" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008407" length="0.022241"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011121"/><mass value="0.01000"/><inertia ixx="1.9787e-06" ixy="0" ixz="0" iyy="1.9787e-06" iyz="0" izz="1.9787e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.010249" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015352 0.015352 0.020499"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010249" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015352 0.015352 0.020499"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010249"/><mass value="0.01000"/><inertia ixx="4.2019e-07" ixy="0" ixz="0" iyy="4.2019e-07" iyz="0" izz="4.2019e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.009458" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006945" length="0.018917"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009458" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006945" length="0.018917"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009458"/><mass value="0.01000"/><inertia ixx="1.4313e-06" ixy="0" ixz="0" iyy="1.4313e-06" iyz="0" izz="1.4313e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009138"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009138"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6701e-07" ixy="0" ixz="0" iyy="1.6701e-07" iyz="0" izz="1.6701e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.025233" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009138" length="0.050466"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.025233" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009138" length="0.050466"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.025233"/><mass value="0.01000"/><inertia ixx="1.0187e-05" ixy="0" ixz="0" iyy="1.0187e-05" iyz="0" izz="1.0187e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.010276 -0.019125 0.000571" rpy="-1.419206 -1.395843 -2.797853"/><geometry><box size="0.016814 0.016814 0.043438"/></geometry></visual>
    <collision><origin xyz="0.010276 -0.019125 0.000571" rpy="-1.419206 -1.395843 -2.797853"/><geometry><box size="0.016814 0.016814 0.043438"/></geometry></collision>
    <inertial><origin xyz="0.010276 -0.019125 0.000571"/><mass value="0.01000"/><inertia ixx="1.8868e-06" ixy="0" ixz="0" iyy="1.8868e-06" iyz="0" izz="1.8868e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.006575 -0.002836 0.001340" rpy="-1.374660 0.335918 2.043449"/><geometry><sphere radius="0.007676"/></geometry></visual>
    <collision><origin xyz="-0.006575 -0.002836 0.001340" rpy="-1.374660 0.335918 2.043449"/><geometry><sphere radius="0.007676"/></geometry></collision>
    <inertial><origin xyz="-0.006575 -0.002836 0.001340"/><mass value="0.01000"/><inertia ixx="2.3569e-07" ixy="0" ixz="0" iyy="2.3569e-07" iyz="0" izz="2.3569e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.023813 0.030498 -0.052186" rpy="2.983379 1.329494 0.032398"/>
    <axis xyz="-0.983019 0.141487 -0.116854"/>
    <limit lower="-0.24612" upper="0.24612" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.574633 0.567413 1.009454"/>
    <axis xyz="-0.959329 0.129528 -0.250818"/>
    <limit lower="-0.23408" upper="0.91949" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.011496 0.024698 -0.031217" rpy="2.462783 0.253525 3.007385"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76319" upper="0.04467" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.022241" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78145" upper="0.12980" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 -0.000000 0.020499" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87132" upper="0.01575" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 -0.000000 0.018917" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.019202 -0.033593 -0.052186" rpy="3.056413 -0.000000 -0.519277"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.24612" upper="0.24612" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91949" upper="0.23408" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.050466" rpy="-1.540956 -0.492864 -1.757906"/>
    <axis xyz="-0.163880 -0.058661 0.984735"/>
    <limit lower="-0.04971" upper="0.75202" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.020553 -0.038251 0.001142" rpy="1.750660 0.458315 1.952204"/>
    <axis xyz="0.429805 -0.840600 0.329636"/>
    <limit lower="-1.17429" upper="-0.01855" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.013150 -0.005672 0.002681" rpy="-1.374660 0.335918 2.043449"/>
  </joint>
</robot>
