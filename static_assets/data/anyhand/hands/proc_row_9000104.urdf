<?xml version="1.0"?>
<robot name="proc_row_9000104">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.092034" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012017" length="0.184069"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.092034" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012017" length="0.184069"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.092034"/><mass value="0.50000"/><inertia ixx="6.7762e-03" ixy="0" ixz="0" iyy="6.7762e-03" iyz="0" izz="6.7762e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.024291 -0.017834 0.011791" rpy="0.137464 1.194096 -0.485615"/><geometry><box size="0.069121 0.027235 0.064719"/></geometry></visual>
    <collision><origin xyz="0.024291 -0.017834 0.011791" rpy="0.137464 1.194096 -0.485615"/><geometry><box size="0.069121 0.027235 0.064719"/></geometry></collision>
    <inertial><origin xyz="0.024291 -0.017834 0.011791"/><mass value="0.30000"/><inertia ixx="1.4333e-04" ixy="0" ixz="0" iyy="1.4333e-04" iyz="0" izz="1.4333e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019198" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007024" length="0.038395"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019198" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007024" length="0.038395"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019198"/><mass value="0.01000"/><inertia ixx="5.8968e-06" ixy="0" ixz="0" iyy="5.8968e-06" iyz="0" izz="5.8968e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.007880" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012925 0.012925 0.015761"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007880" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012925 0.012925 0.015761"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007880"/><mass value="0.01000"/><inertia ixx="2.4839e-07" ixy="0" ixz="0" iyy="2.4839e-07" iyz="0" izz="2.4839e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.003474" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011801 0.011801 0.006948"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003474" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011801 0.011801 0.006948"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003474"/><mass value="0.01000"/><inertia ixx="1.3926e-07" ixy="0" ixz="0" iyy="1.3926e-07" iyz="0" izz="1.3926e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.241147 0.468365 -1.928953"/><geometry><sphere radius="0.006386"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.241147 0.468365 -1.928953"/><geometry><sphere radius="0.006386"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.1555e-08" ixy="0" ixz="0" iyy="8.1555e-08" iyz="0" izz="8.1555e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019412" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012771 0.012771 0.038825"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019412" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012771 0.012771 0.038825"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019412"/><mass value="0.01000"/><inertia ixx="1.5074e-06" ixy="0" ixz="0" iyy="1.5074e-06" iyz="0" izz="1.5074e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.010526 0.008402 -0.002881" rpy="-2.150436 -1.178927 -0.353004"/><geometry><box size="0.011750 0.011750 0.027545"/></geometry></visual>
    <collision><origin xyz="0.010526 0.008402 -0.002881" rpy="-2.150436 -1.178927 -0.353004"/><geometry><box size="0.011750 0.011750 0.027545"/></geometry></collision>
    <inertial><origin xyz="0.010526 0.008402 -0.002881"/><mass value="0.01000"/><inertia ixx="7.5875e-07" ixy="0" ixz="0" iyy="7.5875e-07" iyz="0" izz="7.5875e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.002714" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005428"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002714" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005428"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002714"/><mass value="0.00400"/><inertia ixx="4.7139e-08" ixy="0" ixz="0" iyy="4.7139e-08" iyz="0" izz="4.7139e-08"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.019416 -0.015617" rpy="1.509144 -0.612655 -1.161844"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.015022 -0.029212 0.030367" rpy="-0.655345 -0.929908 1.489700"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75328" upper="-0.07351" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.038395" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81571" upper="-0.07603" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.015761" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15012" upper="1.14065" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.006948" rpy="2.022405 -0.637517 2.697594"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.055149 -0.039904 0.026662" rpy="1.297590 -0.040936 -2.966496"/>
    <axis xyz="-0.705842 -0.113512 0.699216"/>
    <limit lower="-0.24824" upper="0.24824" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.241147 0.468365 -1.928953"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.28677" upper="-0.09883" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.038825" rpy="1.901121 -0.869860 0.981634"/>
    <axis xyz="-0.358367 0.132036 -0.924197"/>
    <limit lower="-1.38338" upper="-0.02492" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05937" offset="0.02978"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.021051 0.016805 -0.005762" rpy="-2.150436 -1.178927 -0.353004"/>
  </joint>
</robot>
