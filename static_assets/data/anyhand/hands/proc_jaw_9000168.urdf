<?xml version="1.0"?>
<robot name="proc_jaw_9000168">
  <link name="palm">
    <visual><origin xyz="0.008645 -0.007963 -0.007406" rpy="-2.258742 -0.574204 -1.895285"/><geometry><box size="0.134520 0.048609 0.027784"/></geometry></visual>
    <collision><origin xyz="0.008645 -0.007963 -0.007406" rpy="-2.258742 -0.574204 -1.895285"/><geometry><box size="0.134520 0.048609 0.027784"/></geometry></collision>
    <inertial><origin xyz="0.008645 -0.007963 -0.007406"/><mass value="0.30000"/><inertia ixx="5.4287e-04" ixy="0" ixz="0" iyy="5.4287e-04" iyz="0" izz="5.4287e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.015644 -0.014234 0.029143" rpy="-0.051334 -0.625988 0.825729"/><geometry><box size="0.016143 0.011737 0.072018"/></geometry></visual>
    <collision><origin xyz="-0.015644 -0.014234 0.029143" rpy="-0.051334 -0.625988 0.825729"/><geometry><box size="0.016143 0.011737 0.072018"/></geometry></collision>
    <inertial><origin xyz="-0.015644 -0.014234 0.029143"/><mass value="0.03000"/><inertia ixx="1.5560e-05" ixy="0" ixz="0" iyy="1.5560e-05" iyz="0" izz="1.5560e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.024868 -0.017340 0.019431" rpy="-0.731449 0.759659 2.834161"/><geometry><box size="0.016143 0.011737 0.072018"/></geometry></visual>
    <collision><origin xyz="-0.024868 -0.017340 0.019431" rpy="-0.731449 0.759659 2.834161"/><geometry><box size="0.016143 0.011737 0.072018"/></geometry></collision>
    <inertial><origin xyz="-0.024868 -0.017340 0.019431"/><mass value="0.03000"/><inertia ixx="1.5560e-05" ixy="0" ixz="0" iyy="1.5560e-05" iyz="0" izz="1.5560e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.003396 -0.059650 0.014107" rpy="1.646404 -0.201733 1.232785"/>
    <axis xyz="-0.713690 0.699226 -0.041582"/>
    <limit lower="-0.04636" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.032427 0.026653 -0.044798" rpy="0.937791 -0.776285 1.379475"/>
    <axis xyz="-0.213226 0.848515 0.484310"/>
    <limit lower="0.00000" upper="0.04636" effort="2" velocity="4"/>
  </joint>
</robot>
