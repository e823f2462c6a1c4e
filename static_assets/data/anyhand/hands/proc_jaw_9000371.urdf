<?xml version="1.0"?>
<robot name="proc_jaw_9000371">
  <link name="palm">
    <visual><origin xyz="-0.001585 0.013779 -0.006642" rpy="2.468311 -0.985473 2.448668"/><geometry><box size="0.141945 0.047716 0.030757"/></geometry></visual>
    <collision><origin xyz="-0.001585 0.013779 -0.006642" rpy="2.468311 -0.985473 2.448668"/><geometry><box size="0.141945 0.047716 0.030757"/></geometry></collision>
    <inertial><origin xyz="-0.001585 0.013779 -0.006642"/><mass value="0.30000"/><inertia ixx="6.0445e-04" ixy="0" ixz="0" iyy="6.0445e-04" iyz="0" izz="6.0445e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.018803 -0.004921 0.012762" rpy="-0.988360 0.065827 1.870052"/><geometry><box size="0.023164 0.009883 0.046503"/></geometry></visual>
    <collision><origin xyz="-0.018803 -0.004921 0.012762" rpy="-0.988360 0.065827 1.870052"/><geometry><box size="0.023164 0.009883 0.046503"/></geometry></collision>
    <inertial><origin xyz="-0.018803 -0.004921 0.012762"/><mass value="0.03000"/><inertia ixx="6.4875e-06" ixy="0" ixz="0" iyy="6.4875e-06" iyz="0" izz="6.4875e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.023251" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.023164 0.009883 0.046503"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023251" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.023164 0.009883 0.046503"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023251"/><mass value="0.03000"/><inertia ixx="6.4875e-06" ixy="0" ixz="0" iyy="6.4875e-06" iyz="0" izz="6.4875e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.019997 0.042340 0.019081" rpy="-2.712407 -0.026000 -0.970859"/>
    <axis xyz="-0.509418 -0.214655 -0.833316"/>
    <limit lower="-0.03241" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.000322 0.026005 -0.019502" rpy="-2.048871 -0.351701 0.291139"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.03241" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
