<?xml version="1.0"?>
<robot name="proc_jaw_9000318">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.004073 0.022880 0.001471" rpy="-1.486272 0.725029 -0.120030"/><geometry><box size="0.122222 0.030684 0.046573"/></geometry></visual>
    <collision><origin xyz="0.004073 0.022880 0.001471" rpy="-1.486272 0.725029 -0.120030"/><geometry><box size="0.122222 0.030684 0.046573"/></geometry></collision>
    <inertial><origin xyz="0.004073 0.022880 0.001471"/><mass value="0.30000"/><inertia ixx="4.4815e-04" ixy="0" ixz="0" iyy="4.4815e-04" iyz="0" izz="4.4815e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.022730" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020789 0.012097 0.045460"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022730" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020789 0.012097 0.045460"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022730"/><mass value="0.03000"/><inertia ixx="6.1999e-06" ixy="0" ixz="0" iyy="6.1999e-06" iyz="0" izz="6.1999e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.018702 0.010967 0.006828" rpy="-1.254569 0.261774 -0.955963"/><geometry><box size="0.020789 0.012097 0.045460"/></geometry></visual>
    <collision><origin xyz="0.018702 0.010967 0.006828" rpy="-1.254569 0.261774 -0.955963"/><geometry><box size="0.020789 0.012097 0.045460"/></geometry></collision>
    <inertial><origin xyz="0.018702 0.010967 0.006828"/><mass value="0.03000"/><inertia ixx="6.1999e-06" ixy="0" ixz="0" iyy="6.1999e-06" iyz="0" izz="6.1999e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.033573 -0.084599 -0.014127" rpy="-2.554539 -0.854405 0.863765"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.014301 0.046022 -0.002331" rpy="-1.475798 -0.841747 -0.247103"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02680" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.017574 0.049867 0.026115" rpy="1.998212 0.293365 1.888819"/>
    <axis xyz="-0.112156 -0.380301 0.918037"/>
    <limit lower="0.00000" upper="0.02680" effort="2" velocity="4"/>
  </joint>
</robot>
