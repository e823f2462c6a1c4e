<?xml version="1.0"?>
<robot name="proc_opposed_9000463">
  <link name="post">
    <visual><origin xyz="0.024629 0.058937 0.018231" rpy="1.185916 -0.751028 3.015452"/><geometry><cylinder radius="0.020692" length="0.132853"/></geometry></visual>
    <collision><origin xyz="0.024629 0.058937 0.018231" rpy="1.185916 -0.751028 3.015452"/><geometry><cylinder radius="0.020692" length="0.132853"/></geometry></collision>
    <inertial><origin xyz="0.024629 0.058937 0.018231"/><mass value="0.50000"/><inertia ixx="3.5300e-03" ixy="0" ixz="0" iyy="3.5300e-03" iyz="0" izz="3.5300e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018127" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.066729 0.090165 0.036254"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018127" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.066729 0.090165 0.036254"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018127"/><mass value="0.30000"/><inertia ixx="2.4389e-04" ixy="0" ixz="0" iyy="2.4389e-04" iyz="0" izz="2.4389e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.023035" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015173 0.015173 0.046069"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023035" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015173 0.015173 0.046069"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023035"/><mass value="0.01000"/><inertia ixx="2.1224e-06" ixy="0" ixz="0" iyy="2.1224e-06" iyz="0" izz="2.1224e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.018465" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013959 0.013959 0.036930"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.018465" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013959 0.013959 0.036930"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.018465"/><mass value="0.01000"/><inertia ixx="1.3638e-06" ixy="0" ixz="0" iyy="1.3638e-06" iyz="0" izz="1.3638e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.021368" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015173 0.015173 0.042736"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.021368" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015173 0.015173 0.042736"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.021368"/><mass value="0.01000"/><inertia ixx="1.8264e-06" ixy="0" ixz="0" iyy="1.8264e-06" iyz="0" izz="1.8264e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.013967" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013959 0.013959 0.027935"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013967" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013959 0.013959 0.027935"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013967"/><mass value="0.01000"/><inertia ixx="7.8036e-07" ixy="0" ixz="0" iyy="7.8036e-07" iyz="0" izz="7.8036e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.011307" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012745 0.012745 0.022615"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011307" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012745 0.012745 0.022615"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011307"/><mass value="0.01000"/><inertia ixx="5.1143e-07" ixy="0" ixz="0" iyy="5.1143e-07" iyz="0" izz="5.1143e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.020755" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015173 0.015173 0.041510"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020755" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015173 0.015173 0.041510"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020755"/><mass value="0.01000"/><inertia ixx="1.7231e-06" ixy="0" ixz="0" iyy="1.7231e-06" iyz="0" izz="1.7231e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.017498" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013959 0.013959 0.034995"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017498" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013959 0.013959 0.034995"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017498"/><mass value="0.01000"/><inertia ixx="1.2247e-06" ixy="0" ixz="0" iyy="1.2247e-06" iyz="0" izz="1.2247e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017121" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007586" length="0.034242"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017121" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007586" length="0.034242"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017121"/><mass value="0.01000"/><inertia ixx="4.6900e-06" ixy="0" ixz="0" iyy="4.6900e-06" iyz="0" izz="4.6900e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.001300 -0.003455 0.007614" rpy="0.387755 0.237234 -0.882126"/><geometry><box size="0.013959 0.013959 0.016924"/></geometry></visual>
    <collision><origin xyz="-0.001300 -0.003455 0.007614" rpy="0.387755 0.237234 -0.882126"/><geometry><box size="0.013959 0.013959 0.016924"/></geometry></collision>
    <inertial><origin xyz="-0.001300 -0.003455 0.007614"/><mass value="0.01000"/><inertia ixx="2.8641e-07" ixy="0" ixz="0" iyy="2.8641e-07" iyz="0" izz="2.8641e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.001032 0.001128 -0.006131" rpy="-2.977545 0.181834 -0.088565"/><geometry><box size="0.012745 0.012745 0.012637"/></geometry></visual>
    <collision><origin xyz="-0.001032 0.001128 -0.006131" rpy="-2.977545 0.181834 -0.088565"/><geometry><box size="0.012745 0.012745 0.012637"/></geometry></collision>
    <inertial><origin xyz="-0.001032 0.001128 -0.006131"/><mass value="0.01000"/><inertia ixx="1.6244e-07" ixy="0" ixz="0" iyy="1.6244e-07" iyz="0" izz="1.6244e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000853 -0.000130 0.005566" rpy="-0.144777 0.052097 2.064651"/><geometry><box size="0.011531 0.011531 0.011266"/></geometry></visual>
    <collision><origin xyz="-0.000853 -0.000130 0.005566" rpy="-0.144777 0.052097 2.064651"/><geometry><box size="0.011531 0.011531 0.011266"/></geometry></collision>
    <inertial><origin xyz="-0.000853 -0.000130 0.005566"/><mass value="0.01000"/><inertia ixx="1.3297e-07" ixy="0" ixz="0" iyy="1.3297e-07" iyz="0" izz="1.3297e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000742 -0.001774 -0.000549" rpy="-1.953186 0.744374 2.479734"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.033496 0.021778 -0.045841" rpy="3.069051 -0.000000 -1.570796"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.36073" upper="1.25860" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.046069" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.79066" upper="0.35734" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.26472" offset="-0.14889"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.036930" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.033496 -0.021778 -0.045841" rpy="3.139918 -0.000000 -1.570796"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29563" upper="0.74429" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.042736" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86810" upper="-0.11903" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.62416" offset="-0.35355"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.027935" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.09632" upper="0.09943" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05369" offset="-0.26207"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.022615" rpy="0.338946 -0.700932 -0.803897"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.033496 0.021778 -0.045841" rpy="2.996663 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.10505" upper="0.17814" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.041510" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.47942" upper="0.14222" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.034995" rpy="2.924929 -0.776235 -1.160695"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.033496 -0.021778 -0.045841" rpy="3.102963 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89928" upper="0.30169" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.034242" rpy="-0.425947 0.154281 0.895489"/>
    <axis xyz="-0.617712 0.750467 0.235015"/>
    <limit lower="-0.74841" upper="0.05147" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.002601 -0.006910 0.015228" rpy="-2.942842 0.433471 -0.933151"/>
    <axis xyz="0.979659 -0.086991 -0.180833"/>
    <limit lower="-0.04183" upper="0.70619" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.002063 0.002255 -0.012262" rpy="-3.076616 -0.381100 1.943230"/>
    <axis xyz="0.473380 -0.879318 0.052073"/>
    <limit lower="-0.73032" upper="0.15427" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="-1.04888" offset="0.06039"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.001706 -0.000259 0.011133" rpy="2.466623 0.659507 0.981201"/>
  </joint>
</robot>
