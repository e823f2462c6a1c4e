<?xml version="1.0"?>
<robot name="proc_jaw_9000337">
  <link name="palm">
    <visual><origin xyz="-0.015488 -0.018150 -0.002450" rpy="-1.682934 -0.421009 2.481137"/><geometry><box size="0.150306 0.049298 0.047971"/></geometry></visual>
    <collision><origin xyz="-0.015488 -0.018150 -0.002450" rpy="-1.682934 -0.421009 2.481137"/><geometry><box size="0.150306 0.049298 0.047971"/></geometry></collision>
    <inertial><origin xyz="-0.015488 -0.018150 -0.002450"/><mass value="0.30000"/><inertia ixx="6.7776e-04" ixy="0" ixz="0" iyy="6.7776e-04" iyz="0" izz="6.7776e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.032597" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016051 0.012843 0.065195"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032597" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016051 0.012843 0.065195"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032597"/><mass value="0.03000"/><inertia ixx="1.2751e-05" ixy="0" ixz="0" iyy="1.2751e-05" iyz="0" izz="1.2751e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.013779 0.012975 -0.026540" rpy="-3.124869 -0.619274 2.357420"/><geometry><box size="0.016051 0.012843 0.065195"/></geometry></visual>
    <collision><origin xyz="-0.013779 0.012975 -0.026540" rpy="-3.124869 -0.619274 2.357420"/><geometry><box size="0.016051 0.012843 0.065195"/></geometry></collision>
    <inertial><origin xyz="-0.013779 0.012975 -0.026540"/><mass value="0.03000"/><inertia ixx="1.2751e-05" ixy="0" ixz="0" iyy="1.2751e-05" iyz="0" izz="1.2751e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.069347 -0.007751 0.016389" rpy="1.815685 -1.135973 -0.929329"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04392" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.006102 -0.066362 -0.026392" rpy="-2.044273 -0.284052 -0.281054"/>
    <axis xyz="-0.699269 -0.714729 0.013617"/>
    <limit lower="0.00000" upper="0.04392" effort="2" velocity="4"/>
  </joint>
</robot>
