<?xml version="1.0"?>
<robot name="proc_circle_9000122">
  <link name="post">
    <visual><origin xyz="-0.028210 -0.025027 0.090088" rpy="-0.185071 0.352635 -2.912648"/><geometry><cylinder radius="0.018503" length="0.195325"/></geometry></visual>
    <collision><origin xyz="-0.028210 -0.025027 0.090088" rpy="-0.185071 0.352635 -2.912648"/><geometry><cylinder radius="0.018503" length="0.195325"/></geometry></collision>
    <inertial><origin xyz="-0.028210 -0.025027 0.090088"/><mass value="0.50000"/><inertia ixx="7.6304e-03" ixy="0" ixz="0" iyy="7.6304e-03" iyz="0" izz="7.6304e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.002784 -0.001793 -0.014445" rpy="-3.136981 0.225293 2.589974"/><geometry><box size="0.110527 0.110527 0.029638"/></geometry></visual>
    <collision><origin xyz="0.002784 -0.001793 -0.014445" rpy="-3.136981 0.225293 2.589974"/><geometry><box size="0.110527 0.110527 0.029638"/></geometry></collision>
    <inertial><origin xyz="0.002784 -0.001793 -0.014445"/><mass value="0.30000"/><inertia ixx="3.6649e-04" ixy="0" ixz="0" iyy="3.6649e-04" iyz="0" izz="3.6649e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.033496" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016894 0.016894 0.066993"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.033496" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016894 0.016894 0.066993"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.033496"/><mass value="0.01000"/><inertia ixx="4.4880e-06" ixy="0" ixz="0" iyy="4.4880e-06" iyz="0" izz="4.4880e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021451" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008447" length="0.042903"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021451" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008447" length="0.042903"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021451"/><mass value="0.01000"/><inertia ixx="7.3626e-06" ixy="0" ixz="0" iyy="7.3626e-06" iyz="0" izz="7.3626e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.015218" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007771" length="0.030437"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.015218" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007771" length="0.030437"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.015218"/><mass value="0.01000"/><inertia ixx="3.7056e-06" ixy="0" ixz="0" iyy="3.7056e-06" iyz="0" izz="3.7056e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.014468" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007095" length="0.028936"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014468" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007095" length="0.028936"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014468"/><mass value="0.01000"/><inertia ixx="3.3491e-06" ixy="0" ixz="0" iyy="3.3491e-06" iyz="0" izz="3.3491e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000578 0.000513 -0.001845" rpy="0.521718 0.135750 -0.679694"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.225295 -0.004495 -2.123445"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.036004 0.024334 -0.037207" rpy="2.979312 0.220500 2.358258"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.66784" upper="0.41144" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.066993" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.024475 -0.029999 -0.042118" rpy="2.923265 -0.212198 -0.920897"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.66784" upper="0.41144" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.042903" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.06127" upper="0.16124" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.030437" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.01414" upper="0.17331" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.028936" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
