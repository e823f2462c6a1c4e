<?xml version="1.0"?>
<robot name="proc_jaw_9000244">
  <link name="palm">
    <visual><origin xyz="-0.020480 0.012514 -0.003080" rpy="1.823627 -1.037020 -2.338165"/><geometry><box size="0.138265 0.055137 0.048395"/></geometry></visual>
    <collision><origin xyz="-0.020480 0.012514 -0.003080" rpy="1.823627 -1.037020 -2.338165"/><geometry><box size="0.138265 0.055137 0.048395"/></geometry></collision>
    <inertial><origin xyz="-0.020480 0.012514 -0.003080"/><mass value="0.30000"/><inertia ixx="5.7352e-04" ixy="0" ixz="0" iyy="5.7352e-04" iyz="0" izz="5.7352e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.035758" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015834 0.015712 0.071516"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035758" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015834 0.015712 0.071516"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035758"/><mass value="0.03000"/><inertia ixx="1.5344e-05" ixy="0" ixz="0" iyy="1.5344e-05" iyz="0" izz="1.5344e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.035758" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015834 0.015712 0.071516"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035758" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015834 0.015712 0.071516"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035758"/><mass value="0.03000"/><inertia ixx="1.5344e-05" ixy="0" ixz="0" iyy="1.5344e-05" iyz="0" izz="1.5344e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.059473 0.007230 0.036773" rpy="1.717570 0.515090 -2.046610"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04016" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.038325 0.029155 -0.014771" rpy="-1.717570 -0.515090 1.094982"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04016" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.04016"/>
  </joint>
</robot>
