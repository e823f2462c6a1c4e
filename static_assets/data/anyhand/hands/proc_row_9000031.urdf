<?xml version="1.0"?>
<robot name="proc_row_9000031">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.030353" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.060520 0.034464 0.060707"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030353" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.060520 0.034464 0.060707"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030353"/><mass value="0.30000"/><inertia ixx="1.1056e-04" ixy="0" ixz="0" iyy="1.1056e-04" iyz="0" izz="1.1056e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022705" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009214" length="0.045409"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022705" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009214" length="0.045409"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022705"/><mass value="0.01000"/><inertia ixx="8.2480e-06" ixy="0" ixz="0" iyy="8.2480e-06" iyz="0" izz="8.2480e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.008439" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008477" length="0.016878"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008439" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008477" length="0.016878"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008439"/><mass value="0.01000"/><inertia ixx="1.1394e-06" ixy="0" ixz="0" iyy="1.1394e-06" iyz="0" izz="1.1394e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.031777" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016753 0.016753 0.063555"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031777" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016753 0.016753 0.063555"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031777"/><mass value="0.01000"/><inertia ixx="4.0392e-06" ixy="0" ixz="0" iyy="4.0392e-06" iyz="0" izz="4.0392e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000291 -0.006986 -0.000921" rpy="-1.830000 -1.036182 -2.875657"/><geometry><cylinder radius="0.007706" length="0.014106"/></geometry></visual>
    <collision><origin xyz="0.000291 -0.006986 -0.000921" rpy="-1.830000 -1.036182 -2.875657"/><geometry><cylinder radius="0.007706" length="0.014106"/></geometry></collision>
    <inertial><origin xyz="0.000291 -0.006986 -0.000921"/><mass value="0.01000"/><inertia ixx="7.9587e-07" ixy="0" ixz="0" iyy="7.9587e-07" iyz="0" izz="7.9587e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.025109" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016753 0.016753 0.050217"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025109" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016753 0.016753 0.050217"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025109"/><mass value="0.01000"/><inertia ixx="2.5218e-06" ixy="0" ixz="0" iyy="2.5218e-06" iyz="0" izz="2.5218e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.005965 -0.012666 0.005903" rpy="-0.427150 -1.129747 1.596980"/><geometry><box size="0.015412 0.015412 0.030388"/></geometry></visual>
    <collision><origin xyz="-0.005965 -0.012666 0.005903" rpy="-0.427150 -1.129747 1.596980"/><geometry><box size="0.015412 0.015412 0.030388"/></geometry></collision>
    <inertial><origin xyz="-0.005965 -0.012666 0.005903"/><mass value="0.01000"/><inertia ixx="9.2341e-07" ixy="0" ixz="0" iyy="9.2341e-07" iyz="0" izz="9.2341e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.014625" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014072 0.014072 0.029250"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014625" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014072 0.014072 0.029250"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014625"/><mass value="0.01000"/><inertia ixx="8.5558e-07" ixy="0" ixz="0" iyy="8.5558e-07" iyz="0" izz="8.5558e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.024392 -0.036345 0.016013" rpy="-1.570796 -0.000000 2.481508"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.20416" upper="0.05959" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.045409" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00085" upper="1.14761" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.016878" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.016095 0.002743 0.071083" rpy="0.000000 0.020617 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09907" upper="1.30328" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.063555" rpy="-1.701875 -0.041251 -2.085201"/>
    <axis xyz="-0.491598 -0.133905 0.860465"/>
    <limit lower="0.07740" upper="1.97071" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.27879" offset="0.25409"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000582 -0.013973 -0.001842" rpy="1.763525 -0.127995 1.886868"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.016095 -0.010333 0.071083" rpy="0.000000 -0.038264 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68202" upper="-0.01014" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.050217" rpy="-1.134650 0.403444 -1.582948"/>
    <axis xyz="0.011176 -0.426742 -0.904304"/>
    <limit lower="-0.80229" upper="0.10140" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.011930 -0.025332 0.011807" rpy="-0.427150 -1.129747 1.596980"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81155" upper="0.03085" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.029250" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
