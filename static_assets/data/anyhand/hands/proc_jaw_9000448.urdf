<?xml version="1.0"?>
<robot name="proc_jaw_9000448">
  <link name="post">
    <visual><origin xyz="0.051091 -0.006084 0.050433" rpy="-0.068830 0.793071 -0.214982"/><geometry><cylinder radius="0.020747" length="0.144095"/></geometry></visual>
    <collision><origin xyz="0.051091 -0.006084 0.050433" rpy="-0.068830 0.793071 -0.214982"/><geometry><cylinder radius="0.020747" length="0.144095"/></geometry></collision>
    <inertial><origin xyz="0.051091 -0.006084 0.050433"/><mass value="0.50000"/><inertia ixx="4.1527e-03" ixy="0" ixz="0" iyy="4.1527e-03" iyz="0" izz="4.1527e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.019523" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.116345 0.045371 0.039046"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019523" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.116345 0.045371 0.039046"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019523"/><mass value="0.30000"/><inertia ixx="4.0609e-04" ixy="0" ixz="0" iyy="4.0609e-04" iyz="0" izz="4.0609e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.039050" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028519 0.015311 0.078100"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039050" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028519 0.015311 0.078100"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039050"/><mass value="0.03000"/><inertia ixx="1.8299e-05" ixy="0" ixz="0" iyy="1.8299e-05" iyz="0" izz="1.8299e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.011984 -0.036523 0.006883" rpy="1.379350 0.386183 0.244177"/><geometry><box size="0.028519 0.015311 0.078100"/></geometry></visual>
    <collision><origin xyz="0.011984 -0.036523 0.006883" rpy="1.379350 0.386183 0.244177"/><geometry><box size="0.028519 0.015311 0.078100"/></geometry></collision>
    <inertial><origin xyz="0.011984 -0.036523 0.006883"/><mass value="0.03000"/><inertia ixx="1.8299e-05" ixy="0" ixz="0" iyy="1.8299e-05" iyz="0" izz="1.8299e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.068830 0.793071 -0.214982"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.035925 0.000000 0.040046" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.02627" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.009656 0.000000 0.040046" rpy="-1.384518 -0.311918 1.905683"/>
    <axis xyz="0.312803 0.274031 0.909429"/>
    <limit lower="0.00000" upper="0.02627" effort="2" velocity="4"/>
  </joint>
</robot>
