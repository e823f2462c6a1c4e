<?xml version="1.0"?>
<robot name="proc_circle_9000359">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.009699 -0.003739 0.003968" rpy="0.796025 1.035808 0.502889"/><geometry><box size="0.098333 0.098333 0.022253"/></geometry></visual>
    <collision><origin xyz="0.009699 -0.003739 0.003968" rpy="0.796025 1.035808 0.502889"/><geometry><box size="0.098333 0.098333 0.022253"/></geometry></collision>
    <inertial><origin xyz="0.009699 -0.003739 0.003968"/><mass value="0.30000"/><inertia ixx="2.9008e-04" ixy="0" ixz="0" iyy="2.9008e-04" iyz="0" izz="2.9008e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.046653" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009500" length="0.093306"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.046653" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009500" length="0.093306"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.046653"/><mass value="0.01000"/><inertia ixx="3.4824e-05" ixy="0" ixz="0" iyy="3.4824e-05" iyz="0" izz="3.4824e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.010217 0.000162 -0.017594" rpy="-2.623712 0.097726 -1.724520"/><geometry><box size="0.018999 0.018999 0.040692"/></geometry></visual>
    <collision><origin xyz="0.010217 0.000162 -0.017594" rpy="-2.623712 0.097726 -1.724520"/><geometry><box size="0.018999 0.018999 0.040692"/></geometry></collision>
    <inertial><origin xyz="0.010217 0.000162 -0.017594"/><mass value="0.01000"/><inertia ixx="1.6558e-06" ixy="0" ixz="0" iyy="1.6558e-06" iyz="0" izz="1.6558e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016048" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017479 0.017479 0.032096"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016048" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017479 0.017479 0.032096"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016048"/><mass value="0.01000"/><inertia ixx="1.0301e-06" ixy="0" ixz="0" iyy="1.0301e-06" iyz="0" izz="1.0301e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.014954" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007980" length="0.029908"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014954" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007980" length="0.029908"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014954"/><mass value="0.01000"/><inertia ixx="3.5781e-06" ixy="0" ixz="0" iyy="3.5781e-06" iyz="0" izz="3.5781e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.133221 0.003403 -0.070419" rpy="-2.952382 0.342483 1.546346"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.015484 -0.015237 0.042436" rpy="1.163066 -0.242320 1.297330"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.39822" upper="0.38950" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.093306" rpy="1.335896 -0.510994 -2.245580"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.041761 -0.012557 -0.019263" rpy="-0.198884 -1.104385 -0.174816"/>
    <axis xyz="0.152389 0.983493 0.097571"/>
    <limit lower="-0.72827" upper="0.37857" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.020435 0.000325 -0.035187" rpy="-2.623712 0.097726 -1.724520"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.80607" upper="0.11746" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.032096" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18984" upper="0.97852" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-1.15683" offset="-0.00396"/>
  </joint>
</robot>
