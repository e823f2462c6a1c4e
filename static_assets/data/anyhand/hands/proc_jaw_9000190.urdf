<?xml version="1.0"?>
<robot name="proc_jaw_9000190">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.090050" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022067" length="0.180100"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.090050" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022067" length="0.180100"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.090050"/><mass value="0.50000"/><inertia ixx="6.4872e-03" ixy="0" ixz="0" iyy="6.4872e-03" iyz="0" izz="6.4872e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.004736 -0.005929 0.021180" rpy="0.209844 -0.274647 0.231088"/><geometry><box size="0.125417 0.055460 0.044996"/></geometry></visual>
    <collision><origin xyz="-0.004736 -0.005929 0.021180" rpy="0.209844 -0.274647 0.231088"/><geometry><box size="0.125417 0.055460 0.044996"/></geometry></collision>
    <inertial><origin xyz="-0.004736 -0.005929 0.021180"/><mass value="0.30000"/><inertia ixx="4.7188e-04" ixy="0" ixz="0" iyy="4.7188e-04" iyz="0" izz="4.7188e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.028142 0.005675 -0.010179" rpy="1.925512 -0.276057 -1.870391"/><geometry><box size="0.021347 0.010428 0.060920"/></geometry></visual>
    <collision><origin xyz="-0.028142 0.005675 -0.010179" rpy="1.925512 -0.276057 -1.870391"/><geometry><box size="0.021347 0.010428 0.060920"/></geometry></collision>
    <inertial><origin xyz="-0.028142 0.005675 -0.010179"/><mass value="0.03000"/><inertia ixx="1.1134e-05" ixy="0" ixz="0" iyy="1.1134e-05" iyz="0" izz="1.1134e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.025745 -0.014832 -0.006711" rpy="2.070968 -1.093476 0.596193"/><geometry><box size="0.021347 0.010428 0.060920"/></geometry></visual>
    <collision><origin xyz="0.025745 -0.014832 -0.006711" rpy="2.070968 -1.093476 0.596193"/><geometry><box size="0.021347 0.010428 0.060920"/></geometry></collision>
    <inertial><origin xyz="0.025745 -0.014832 -0.006711"/><mass value="0.03000"/><inertia ixx="1.1134e-05" ixy="0" ixz="0" iyy="1.1134e-05" iyz="0" izz="1.1134e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.631745 0.561385 0.220490"/>
    <axis xyz="0.826025 -0.062633 -0.560143"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.001065 0.000826 0.001478" rpy="0.338639 0.724540 1.644392"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.031153 -0.002513 0.055121" rpy="1.838690 1.080913 1.839669"/>
    <axis xyz="0.256418 -0.346717 -0.902240"/>
    <limit lower="0.00000" upper="0.03637" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.016441 -0.013711 0.041345" rpy="-2.226173 -1.341291 1.267208"/>
    <axis xyz="0.375674 0.834482 -0.403124"/>
    <limit lower="-0.03637" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
