<?xml version="1.0"?>
<robot name="proc_row_9000497">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.030195" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.092788 0.015320 0.060389"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030195" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.092788 0.015320 0.060389"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030195"/><mass value="0.30000"/><inertia ixx="2.5829e-04" ixy="0" ixz="0" iyy="2.5829e-04" iyz="0" izz="2.5829e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.018843" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007397" length="0.037686"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018843" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007397" length="0.037686"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018843"/><mass value="0.01000"/><inertia ixx="5.6810e-06" ixy="0" ixz="0" iyy="5.6810e-06" iyz="0" izz="5.6810e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.004060 0.002842 0.007880" rpy="-0.487695 -0.290020 0.465717"/><geometry><cylinder radius="0.006805" length="0.018618"/></geometry></visual>
    <collision><origin xyz="-0.004060 0.002842 0.007880" rpy="-0.487695 -0.290020 0.465717"/><geometry><cylinder radius="0.006805" length="0.018618"/></geometry></collision>
    <inertial><origin xyz="-0.004060 0.002842 0.007880"/><mass value="0.01000"/><inertia ixx="1.3866e-06" ixy="0" ixz="0" iyy="1.3866e-06" iyz="0" izz="1.3866e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.005619" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012426 0.012426 0.011237"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005619" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012426 0.012426 0.011237"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005619"/><mass value="0.01000"/><inertia ixx="1.5441e-07" ixy="0" ixz="0" iyy="1.5441e-07" iyz="0" izz="1.5441e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.920030 -1.027107 0.710136"/><geometry><sphere radius="0.006724"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.920030 -1.027107 0.710136"/><geometry><sphere radius="0.006724"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="9.0429e-08" ixy="0" ixz="0" iyy="9.0429e-08" iyz="0" izz="9.0429e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005363 -0.013348 0.003946" rpy="-0.352511 1.285045 -1.554860"/><geometry><cylinder radius="0.006724" length="0.029833"/></geometry></visual>
    <collision><origin xyz="0.005363 -0.013348 0.003946" rpy="-0.352511 1.285045 -1.554860"/><geometry><cylinder radius="0.006724" length="0.029833"/></geometry></collision>
    <inertial><origin xyz="0.005363 -0.013348 0.003946"/><mass value="0.01000"/><inertia ixx="3.5601e-06" ixy="0" ixz="0" iyy="3.5601e-06" iyz="0" izz="3.5601e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000347 -0.010668 0.009604" rpy="-0.797731 0.291569 -2.900720"/><geometry><box size="0.012372 0.012372 0.028717"/></geometry></visual>
    <collision><origin xyz="-0.000347 -0.010668 0.009604" rpy="-0.797731 0.291569 -2.900720"/><geometry><box size="0.012372 0.012372 0.028717"/></geometry></collision>
    <inertial><origin xyz="-0.000347 -0.010668 0.009604"/><mass value="0.01000"/><inertia ixx="8.2467e-07" ixy="0" ixz="0" iyy="8.2467e-07" iyz="0" izz="8.2467e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009807" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011297 0.011297 0.019615"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009807" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011297 0.011297 0.019615"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009807"/><mass value="0.01000"/><inertia ixx="3.8475e-07" ixy="0" ixz="0" iyy="3.8475e-07" iyz="0" izz="3.8475e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.007842" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010221 0.010221 0.015684"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007842" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010221 0.010221 0.015684"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007842"/><mass value="0.01000"/><inertia ixx="2.4598e-07" ixy="0" ixz="0" iyy="2.4598e-07" iyz="0" izz="2.4598e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.007660 0.018117" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.038079 -0.026353 0.018254" rpy="-1.570796 -0.000000 2.764238"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13277" upper="0.93744" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.037686" rpy="0.346068 0.451320 -0.312876"/>
    <axis xyz="0.856186 0.430310 0.285971"/>
    <limit lower="-0.09360" upper="0.63811" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.008120 0.005683 0.015761" rpy="-0.487695 -0.290020 0.465717"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80682" upper="0.16720" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.001400 0.069113" rpy="-1.148979 -0.167847 -1.179026"/>
    <axis xyz="0.911246 -0.015458 -0.411572"/>
    <limit lower="0.00000" upper="0.43113" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-2.688253 -0.524250 -2.759843"/>
    <axis xyz="0.004492 -0.281843 -0.959450"/>
    <limit lower="-0.04660" upper="0.59388" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.010727 -0.026696 0.007892" rpy="0.160100 -1.016681 0.895312"/>
    <axis xyz="0.930143 0.228482 0.287455"/>
    <limit lower="-0.69837" upper="-0.02026" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000695 -0.021337 0.019208" rpy="-0.797731 0.291569 -2.900720"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.62281" upper="-0.02281" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.019615" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.49299" upper="0.05345" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.74407" offset="0.02042"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.015684" rpy="-1.500578 0.839334 2.623696"/>
  </joint>
</robot>
