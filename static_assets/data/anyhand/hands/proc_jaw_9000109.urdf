<?xml version="1.0"?>
<robot name="proc_jaw_9000109">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017139" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.111564 0.053595 0.034279"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017139" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.111564 0.053595 0.034279"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017139"/><mass value="0.30000"/><inertia ixx="3.7339e-04" ixy="0" ixz="0" iyy="3.7339e-04" iyz="0" izz="3.7339e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.020126 -0.008232 -0.010886" rpy="2.157663 -0.629280 0.809477"/><geometry><box size="0.028370 0.011893 0.048635"/></geometry></visual>
    <collision><origin xyz="0.020126 -0.008232 -0.010886" rpy="2.157663 -0.629280 0.809477"/><geometry><box size="0.028370 0.011893 0.048635"/></geometry></collision>
    <inertial><origin xyz="0.020126 -0.008232 -0.010886"/><mass value="0.03000"/><inertia ixx="7.0960e-06" ixy="0" ixz="0" iyy="7.0960e-06" iyz="0" izz="7.0960e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.011116 0.017184 -0.013133" rpy="-2.293109 -0.614775 -0.103971"/><geometry><box size="0.028370 0.011893 0.048635"/></geometry></visual>
    <collision><origin xyz="0.011116 0.017184 -0.013133" rpy="-2.293109 -0.614775 -0.103971"/><geometry><box size="0.028370 0.011893 0.048635"/></geometry></collision>
    <inertial><origin xyz="0.011116 0.017184 -0.013133"/><mass value="0.03000"/><inertia ixx="7.0960e-06" ixy="0" ixz="0" iyy="7.0960e-06" iyz="0" izz="7.0960e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.035184 0.000000 0.035279" rpy="-2.494183 -0.974896 -1.458705"/>
    <axis xyz="0.062780 -0.736808 0.673181"/>
    <limit lower="-0.02724" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.007947 0.000000 0.035279" rpy="2.223367 -0.474761 1.989723"/>
    <axis xyz="0.361791 -0.702463 -0.612905"/>
    <limit lower="0.00000" upper="0.02724" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.02724"/>
  </joint>
</robot>
