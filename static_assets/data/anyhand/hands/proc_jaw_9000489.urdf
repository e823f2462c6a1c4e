<?xml version="1.0"?>
<robot name="proc_jaw_9000489">
  <link name="palm">
    <visual><origin xyz="0.002345 0.003852 -0.013019" rpy="2.991318 -0.298824 1.499110"/><geometry><box size="0.100205 0.055608 0.027555"/></geometry></visual>
    <collision><origin xyz="0.002345 0.003852 -0.013019" rpy="2.991318 -0.298824 1.499110"/><geometry><box size="0.100205 0.055608 0.027555"/></geometry></collision>
    <inertial><origin xyz="0.002345 0.003852 -0.013019"/><mass value="0.30000"/><inertia ixx="3.0123e-04" ixy="0" ixz="0" iyy="3.0123e-04" iyz="0" izz="3.0123e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.025292" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028731 0.008133 0.050585"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025292" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028731 0.008133 0.050585"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025292"/><mass value="0.03000"/><inertia ixx="7.6765e-06" ixy="0" ixz="0" iyy="7.6765e-06" iyz="0" izz="7.6765e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.025292" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028731 0.008133 0.050585"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025292" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028731 0.008133 0.050585"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025292"/><mass value="0.03000"/><inertia ixx="7.6765e-06" ixy="0" ixz="0" iyy="7.6765e-06" iyz="0" izz="7.6765e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.005275 0.013767 -0.025196" rpy="2.839565 0.143568 3.025359"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.02658" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.004444 0.002202 -0.028768" rpy="-2.839565 -0.143568 -0.116234"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02658" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.00000"/>
  </joint>
</robot>
