<?xml version="1.0"?>
<robot name="proc_jaw_9000024">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.101930" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019987" length="0.203859"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.101930" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019987" length="0.203859"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.101930"/><mass value="0.50000"/><inertia ixx="8.3117e-03" ixy="0" ixz="0" iyy="8.3117e-03" iyz="0" izz="8.3117e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.002595 -0.019548 -0.002629" rpy="-1.745027 -0.703963 3.123069"/><geometry><box size="0.143189 0.055675 0.039787"/></geometry></visual>
    <collision><origin xyz="-0.002595 -0.019548 -0.002629" rpy="-1.745027 -0.703963 3.123069"/><geometry><box size="0.143189 0.055675 0.039787"/></geometry></collision>
    <inertial><origin xyz="-0.002595 -0.019548 -0.002629"/><mass value="0.30000"/><inertia ixx="6.1509e-04" ixy="0" ixz="0" iyy="6.1509e-04" iyz="0" izz="6.1509e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.003556 -0.024150 -0.031079" rpy="2.529723 0.281178 0.522787"/><geometry><box size="0.024424 0.013178 0.079039"/></geometry></visual>
    <collision><origin xyz="0.003556 -0.024150 -0.031079" rpy="2.529723 0.281178 0.522787"/><geometry><box size="0.024424 0.013178 0.079039"/></geometry></collision>
    <inertial><origin xyz="0.003556 -0.024150 -0.031079"/><mass value="0.03000"/><inertia ixx="1.8742e-05" ixy="0" ixz="0" iyy="1.8742e-05" iyz="0" izz="1.8742e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.039520" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024424 0.013178 0.079039"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039520" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024424 0.013178 0.079039"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039520"/><mass value="0.03000"/><inertia ixx="1.8742e-05" ixy="0" ixz="0" iyy="1.8742e-05" iyz="0" izz="1.8742e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="1.437118 -0.130796 0.876835"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.039138 -0.039451 0.023330" rpy="0.131109 -1.312987 -1.170496"/>
    <axis xyz="-0.546812 0.629657 -0.551842"/>
    <limit lower="0.00000" upper="0.03578" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.028499 -0.040705 -0.034110" rpy="-1.772190 0.849185 2.857544"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.03578" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
