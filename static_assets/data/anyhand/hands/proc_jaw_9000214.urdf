<?xml version="1.0"?>
<robot name="proc_jaw_9000214">
  <link name="palm">
    <visual><origin xyz="-0.003320 0.016924 0.014260" rpy="-0.860388 -0.214332 0.012745"/><geometry><box size="0.136197 0.031754 0.044755"/></geometry></visual>
    <collision><origin xyz="-0.003320 0.016924 0.014260" rpy="-0.860388 -0.214332 0.012745"/><geometry><box size="0.136197 0.031754 0.044755"/></geometry></collision>
    <inertial><origin xyz="-0.003320 0.016924 0.014260"/><mass value="0.30000"/><inertia ixx="5.5649e-04" ixy="0" ixz="0" iyy="5.5649e-04" iyz="0" izz="5.5649e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.032316" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.029268 0.010461 0.064632"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032316" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.029268 0.010461 0.064632"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032316"/><mass value="0.03000"/><inertia ixx="1.2532e-05" ixy="0" ixz="0" iyy="1.2532e-05" iyz="0" izz="1.2532e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.032316" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.029268 0.010461 0.064632"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032316" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.029268 0.010461 0.064632"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032316"/><mass value="0.03000"/><inertia ixx="1.2532e-05" ixy="0" ixz="0" iyy="1.2532e-05" iyz="0" izz="1.2532e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.026284 0.035025 0.036356" rpy="0.322157 -0.834185 -1.800442"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02662" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.039860 0.034182 0.021957" rpy="-0.322157 0.834185 1.341151"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02662" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
