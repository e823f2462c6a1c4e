<?xml version="1.0"?>
<robot name="proc_circle_9000526">
  <link name="palm">
    <visual><origin xyz="0.004016 0.007815 -0.005693" rpy="2.189030 0.353688 2.908449"/><geometry><box size="0.101793 0.101793 0.020940"/></geometry></visual>
    <collision><origin xyz="0.004016 0.007815 -0.005693" rpy="2.189030 0.353688 2.908449"/><geometry><box size="0.101793 0.101793 0.020940"/></geometry></collision>
    <inertial><origin xyz="0.004016 0.007815 -0.005693"/><mass value="0.30000"/><inertia ixx="3.1085e-04" ixy="0" ixz="0" iyy="3.1085e-04" iyz="0" izz="3.1085e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.010093 0.014620 0.000545" rpy="-1.540076 0.043293 0.605534"/><geometry><box size="0.016977 0.016977 0.035548"/></geometry></visual>
    <collision><origin xyz="-0.010093 0.014620 0.000545" rpy="-1.540076 0.043293 0.605534"/><geometry><box size="0.016977 0.016977 0.035548"/></geometry></collision>
    <inertial><origin xyz="-0.010093 0.014620 0.000545"/><mass value="0.01000"/><inertia ixx="1.2637e-06" ixy="0" ixz="0" iyy="1.2637e-06" iyz="0" izz="1.2637e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013781" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.013781"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013781" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.013781"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013781"/><mass value="0.01000"/><inertia ixx="7.5964e-07" ixy="0" ixz="0" iyy="7.5964e-07" iyz="0" izz="7.5964e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.014135" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016977 0.016977 0.028269"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014135" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016977 0.016977 0.028269"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014135"/><mass value="0.01000"/><inertia ixx="7.9914e-07" ixy="0" ixz="0" iyy="7.9914e-07" iyz="0" izz="7.9914e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.006798" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015619 0.015619 0.013597"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006798" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015619 0.015619 0.013597"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006798"/><mass value="0.01000"/><inertia ixx="2.4394e-07" ixy="0" ixz="0" iyy="2.4394e-07" iyz="0" izz="2.4394e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005522" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007130" length="0.011045"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005522" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007130" length="0.011045"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005522"/><mass value="0.01000"/><inertia ixx="4.8797e-07" ixy="0" ixz="0" iyy="4.8797e-07" iyz="0" izz="4.8797e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.004520" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006451"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004520" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006451"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004520"/><mass value="0.01000"/><inertia ixx="1.6647e-07" ixy="0" ixz="0" iyy="1.6647e-07" iyz="0" izz="1.6647e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.026306" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016977 0.016977 0.052613"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026306" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016977 0.016977 0.052613"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026306"/><mass value="0.01000"/><inertia ixx="2.7681e-06" ixy="0" ixz="0" iyy="2.7681e-06" iyz="0" izz="2.7681e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.002565 0.005860 0.002603" rpy="-1.154177 -0.372626 -0.572333"/><geometry><cylinder radius="0.007809" length="0.013811"/></geometry></visual>
    <collision><origin xyz="0.002565 0.005860 0.002603" rpy="-1.154177 -0.372626 -0.572333"/><geometry><cylinder radius="0.007809" length="0.013811"/></geometry></collision>
    <inertial><origin xyz="0.002565 0.005860 0.002603"/><mass value="0.01000"/><inertia ixx="7.6301e-07" ixy="0" ixz="0" iyy="7.6301e-07" iyz="0" izz="7.6301e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.006450 -0.021131 -0.010607" rpy="-2.035498 -0.262534 -2.715957"/><geometry><box size="0.016977 0.016977 0.049016"/></geometry></visual>
    <collision><origin xyz="0.006450 -0.021131 -0.010607" rpy="-2.035498 -0.262534 -2.715957"/><geometry><box size="0.016977 0.016977 0.049016"/></geometry></collision>
    <inertial><origin xyz="0.006450 -0.021131 -0.010607"/><mass value="0.01000"/><inertia ixx="2.4026e-06" ixy="0" ixz="0" iyy="2.4026e-06" iyz="0" izz="2.4026e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.021397" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015619 0.015619 0.042793"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021397" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015619 0.015619 0.042793"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021397"/><mass value="0.01000"/><inertia ixx="1.8313e-06" ixy="0" ixz="0" iyy="1.8313e-06" iyz="0" izz="1.8313e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.002926 0.001385 -0.001592" rpy="2.030250 0.097668 2.060983"/><geometry><sphere radius="0.007215"/></geometry></visual>
    <collision><origin xyz="0.002926 0.001385 -0.001592" rpy="2.030250 0.097668 2.060983"/><geometry><sphere radius="0.007215"/></geometry></collision>
    <inertial><origin xyz="0.002926 0.001385 -0.001592"/><mass value="0.00400"/><inertia ixx="8.3292e-08" ixy="0" ixz="0" iyy="8.3292e-08" iyz="0" izz="8.3292e-08"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.567195 0.870207 -1.350765"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.044917 0.016963 -0.002824" rpy="3.048059 -0.997317 2.861797"/>
    <axis xyz="-0.821428 -0.568668 0.043279"/>
    <limit lower="-1.00485" upper="0.17720" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.020185 0.029240 0.001091" rpy="-1.540076 0.043293 0.605534"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15976" upper="1.52051" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.019850 -0.000008 -0.043809" rpy="-2.362676 -0.419249 -0.181781"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17720" upper="1.00485" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.028269" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.60524" upper="0.09043" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.013597" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11471" upper="0.55205" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 -0.000000 0.011045" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19314" upper="0.56450" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.009040" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.020970 0.030525 -0.030688" rpy="-2.602332 0.850418 -1.304921"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.17720" upper="1.00485" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.052613" rpy="1.152790 -0.380539 0.567450"/>
    <axis xyz="-0.782950 0.504428 -0.364062"/>
    <limit lower="-1.10335" upper="0.04706" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.005130 0.011719 0.005206" rpy="-1.154177 -0.372626 -0.572333"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.006096 0.046557 0.010418" rpy="2.208930 0.120687 -0.186190"/>
    <axis xyz="0.879569 0.398752 -0.259529"/>
    <limit lower="-1.00485" upper="0.17720" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.012900 -0.042263 -0.021214" rpy="-2.035498 -0.262534 -2.715957"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13737" upper="-0.00647" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="-0.000000 0.000000 0.042793" rpy="2.425801 -0.946048 2.499894"/>
  </joint>
</robot>
