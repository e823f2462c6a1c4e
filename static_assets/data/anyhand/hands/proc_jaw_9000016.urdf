<?xml version="1.0"?>
<robot name="proc_jaw_9000016">
  <link name="palm">
    <visual><origin xyz="-0.001707 -0.016671 -0.003684" rpy="1.900395 -0.845402 -0.352623"/><geometry><box size="0.116077 0.054566 0.034316"/></geometry></visual>
    <collision><origin xyz="-0.001707 -0.016671 -0.003684" rpy="1.900395 -0.845402 -0.352623"/><geometry><box size="0.116077 0.054566 0.034316"/></geometry></collision>
    <inertial><origin xyz="-0.001707 -0.016671 -0.003684"/><mass value="0.30000"/><inertia ixx="4.0422e-04" ixy="0" ixz="0" iyy="4.0422e-04" iyz="0" izz="4.0422e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.019559 0.003154 -0.021474" rpy="-2.453189 0.311976 -1.768010"/><geometry><box size="0.018850 0.008448 0.058435"/></geometry></visual>
    <collision><origin xyz="0.019559 0.003154 -0.021474" rpy="-2.453189 0.311976 -1.768010"/><geometry><box size="0.018850 0.008448 0.058435"/></geometry></collision>
    <inertial><origin xyz="0.019559 0.003154 -0.021474"/><mass value="0.03000"/><inertia ixx="1.0244e-05" ixy="0" ixz="0" iyy="1.0244e-05" iyz="0" izz="1.0244e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.020073 0.018829 -0.009810" rpy="2.287644 -1.034431 -2.967172"/><geometry><box size="0.018850 0.008448 0.058435"/></geometry></visual>
    <collision><origin xyz="-0.020073 0.018829 -0.009810" rpy="2.287644 -1.034431 -2.967172"/><geometry><box size="0.018850 0.008448 0.058435"/></geometry></collision>
    <inertial><origin xyz="-0.020073 0.018829 -0.009810"/><mass value="0.03000"/><inertia ixx="1.0244e-05" ixy="0" ixz="0" iyy="1.0244e-05" iyz="0" izz="1.0244e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.000362 -0.035739 -0.002926" rpy="1.694610 0.600113 -2.495750"/>
    <axis xyz="-0.719084 0.342536 -0.604638"/>
    <limit lower="0.00000" upper="0.03025" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.007389 -0.032887 -0.012240" rpy="-1.169572 0.595097 1.409946"/>
    <axis xyz="0.524166 0.759498 0.385244"/>
    <limit lower="0.00000" upper="0.03025" effort="2" velocity="4"/>
  </joint>
</robot>
