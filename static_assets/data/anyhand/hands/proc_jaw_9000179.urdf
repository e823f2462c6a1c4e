<?xml version="1.0"?>
<robot name="proc_jaw_9000179">
  <link name="palm">
    <visual><origin xyz="-0.005581 -0.011702 -0.009121" rpy="-2.859676 0.928499 1.472876"/><geometry><box size="0.139112 0.040105 0.031703"/></geometry></visual>
    <collision><origin xyz="-0.005581 -0.011702 -0.009121" rpy="-2.859676 0.928499 1.472876"/><geometry><box size="0.139112 0.040105 0.031703"/></geometry></collision>
    <inertial><origin xyz="-0.005581 -0.011702 -0.009121"/><mass value="0.30000"/><inertia ixx="5.8057e-04" ixy="0" ixz="0" iyy="5.8057e-04" iyz="0" izz="5.8057e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.038954" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019642 0.015924 0.077907"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038954" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019642 0.015924 0.077907"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038954"/><mass value="0.03000"/><inertia ixx="1.8209e-05" ixy="0" ixz="0" iyy="1.8209e-05" iyz="0" izz="1.8209e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.003365 0.013763 -0.036286" rpy="-2.801698 0.154850 -0.651067"/><geometry><box size="0.019642 0.015924 0.077907"/></geometry></visual>
    <collision><origin xyz="0.003365 0.013763 -0.036286" rpy="-2.801698 0.154850 -0.651067"/><geometry><box size="0.019642 0.015924 0.077907"/></geometry></collision>
    <inertial><origin xyz="0.003365 0.013763 -0.036286"/><mass value="0.03000"/><inertia ixx="1.8209e-05" ixy="0" ixz="0" iyy="1.8209e-05" iyz="0" izz="1.8209e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.010930 -0.018203 -0.026793" rpy="-2.193889 -0.167431 2.815788"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03137" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.012097 -0.030081 -0.010840" rpy="-1.157339 0.735463 0.071819"/>
    <axis xyz="-0.612265 -0.718768 -0.329399"/>
    <limit lower="0.00000" upper="0.03137" effort="2" velocity="4"/>
  </joint>
</robot>
