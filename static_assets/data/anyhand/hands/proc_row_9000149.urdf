<?xml version="1.0"?>
<robot name="proc_row_9000149">
  <link name="post">
    <visual><origin xyz="0.050633 0.020309 -0.045112" rpy="2.316784 0.351226 2.260082"/><geometry><cylinder radius="0.016618" length="0.141581"/></geometry></visual>
    <collision><origin xyz="0.050633 0.020309 -0.045112" rpy="2.316784 0.351226 2.260082"/><geometry><cylinder radius="0.016618" length="0.141581"/></geometry></collision>
    <inertial><origin xyz="0.050633 0.020309 -0.045112"/><mass value="0.50000"/><inertia ixx="4.0091e-03" ixy="0" ixz="0" iyy="4.0091e-03" iyz="0" izz="4.0091e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.038316" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.065001 0.017196 0.076633"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038316" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.065001 0.017196 0.076633"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038316"/><mass value="0.30000"/><inertia ixx="1.7618e-04" ixy="0" ixz="0" iyy="1.7618e-04" iyz="0" izz="1.7618e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.004834 0.005007 0.000753" rpy="-1.410081 0.833864 0.887324"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.004834 0.005007 0.000753" rpy="-1.410081 0.833864 0.887324"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.004834 0.005007 0.000753"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.304133 -0.042233 1.850210"/><geometry><sphere radius="0.009473"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.304133 -0.042233 1.850210"/><geometry><sphere radius="0.009473"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7947e-07" ixy="0" ixz="0" iyy="1.7947e-07" iyz="0" izz="1.7947e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.014638" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009473" length="0.029277"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014638" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009473" length="0.029277"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014638"/><mass value="0.01000"/><inertia ixx="3.4286e-06" ixy="0" ixz="0" iyy="3.4286e-06" iyz="0" izz="3.4286e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.009888" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017430 0.017430 0.019776"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009888" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017430 0.017430 0.019776"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009888"/><mass value="0.01000"/><inertia ixx="3.9110e-07" ixy="0" ixz="0" iyy="3.9110e-07" iyz="0" izz="3.9110e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.006859 0.000444 0.005799" rpy="0.869664 0.024608 -1.656203"/><geometry><sphere radius="0.008993"/></geometry></visual>
    <collision><origin xyz="-0.006859 0.000444 0.005799" rpy="0.869664 0.024608 -1.656203"/><geometry><sphere radius="0.008993"/></geometry></collision>
    <inertial><origin xyz="-0.006859 0.000444 0.005799"/><mass value="0.01000"/><inertia ixx="3.2350e-07" ixy="0" ixz="0" iyy="3.2350e-07" iyz="0" izz="3.2350e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.039408" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008612" length="0.078816"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039408" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008612" length="0.078816"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039408"/><mass value="0.01000"/><inertia ixx="2.4848e-05" ixy="0" ixz="0" iyy="2.4848e-05" iyz="0" izz="2.4848e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.009000 0.001514 0.001360" rpy="-0.255899 -1.417889 0.092122"/><geometry><sphere radius="0.009227"/></geometry></visual>
    <collision><origin xyz="-0.009000 0.001514 0.001360" rpy="-0.255899 -1.417889 0.092122"/><geometry><sphere radius="0.009227"/></geometry></collision>
    <inertial><origin xyz="-0.009000 0.001514 0.001360"/><mass value="0.01000"/><inertia ixx="3.4058e-07" ixy="0" ixz="0" iyy="3.4058e-07" iyz="0" izz="3.4058e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.316784 0.351226 2.260082"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.022990 -0.010598" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.008598 0.022990" rpy="0.612135 -0.625734 -1.019757"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="0.017487 -0.038498 0.015756" rpy="2.171826 -0.130708 -0.687687"/>
    <axis xyz="0.242062 0.111824 -0.963795"/>
    <limit lower="-0.63686" upper="0.63686" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.304133 -0.042233 1.850210"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94135" upper="-0.08825" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.029277" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78176" upper="0.19012" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.019776" rpy="0.076402 0.867448 1.703031"/>
    <axis xyz="-0.085277 -0.996053 -0.024605"/>
    <limit lower="0.03862" upper="1.14925" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-1.03987" offset="0.28632"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.013718 0.000888 0.011599" rpy="0.869664 0.024608 -1.656203"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.046552 0.020689 0.041235" rpy="0.145384 0.734292 0.865641"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.078816" rpy="0.839073 1.348432 0.812460"/>
    <axis xyz="0.151666 0.014011 0.988332"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
</robot>
