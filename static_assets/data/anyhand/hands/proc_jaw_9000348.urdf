<?xml version="1.0"?>
<robot name="proc_jaw_9000348">
  <link name="post">
    <visual><origin xyz="0.024150 0.030045 -0.080481" rpy="2.957386 0.409281 -2.685720"/><geometry><cylinder radius="0.020902" length="0.178473"/></geometry></visual>
    <collision><origin xyz="0.024150 0.030045 -0.080481" rpy="2.957386 0.409281 -2.685720"/><geometry><cylinder radius="0.020902" length="0.178473"/></geometry></collision>
    <inertial><origin xyz="0.024150 0.030045 -0.080481"/><mass value="0.50000"/><inertia ixx="6.3705e-03" ixy="0" ixz="0" iyy="6.3705e-03" iyz="0" izz="6.3705e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.008788 -0.007796 -0.003207" rpy="2.182521 -1.094328 0.287706"/><geometry><box size="0.135945 0.058854 0.024356"/></geometry></visual>
    <collision><origin xyz="0.008788 -0.007796 -0.003207" rpy="2.182521 -1.094328 0.287706"/><geometry><box size="0.135945 0.058854 0.024356"/></geometry></collision>
    <inertial><origin xyz="0.008788 -0.007796 -0.003207"/><mass value="0.30000"/><inertia ixx="5.5443e-04" ixy="0" ixz="0" iyy="5.5443e-04" iyz="0" izz="5.5443e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.021444 -0.007680 0.011565" rpy="-0.437204 1.047526 2.990706"/><geometry><box size="0.017286 0.014748 0.051091"/></geometry></visual>
    <collision><origin xyz="-0.021444 -0.007680 0.011565" rpy="-0.437204 1.047526 2.990706"/><geometry><box size="0.017286 0.014748 0.051091"/></geometry></collision>
    <inertial><origin xyz="-0.021444 -0.007680 0.011565"/><mass value="0.03000"/><inertia ixx="7.8310e-06" ixy="0" ixz="0" iyy="7.8310e-06" iyz="0" izz="7.8310e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.025546" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017286 0.014748 0.051091"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025546" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017286 0.014748 0.051091"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025546"/><mass value="0.03000"/><inertia ixx="7.8310e-06" ixy="0" ixz="0" iyy="7.8310e-06" iyz="0" izz="7.8310e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.957386 0.409281 -2.685720"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="1.180489 0.806166 -0.688383"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.037293 -0.010612 0.031704" rpy="-1.548161 -0.653274 2.896290"/>
    <axis xyz="0.226408 -0.950774 -0.211584"/>
    <limit lower="-0.03382" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.000698 -0.021854 -0.045061" rpy="-1.858950 -0.384907 -2.185635"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03382" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.00000"/>
  </joint>
</robot>
