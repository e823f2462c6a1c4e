<?xml version="1.0"?>
<robot name="proc_jaw_9000273">
  <link name="palm">
    <visual><origin xyz="0.000569 0.009572 -0.009578" rpy="2.937657 -0.764602 1.801752"/><geometry><box size="0.132675 0.038133 0.027106"/></geometry></visual>
    <collision><origin xyz="0.000569 0.009572 -0.009578" rpy="2.937657 -0.764602 1.801752"/><geometry><box size="0.132675 0.038133 0.027106"/></geometry></collision>
    <inertial><origin xyz="0.000569 0.009572 -0.009578"/><mass value="0.30000"/><inertia ixx="5.2808e-04" ixy="0" ixz="0" iyy="5.2808e-04" iyz="0" izz="5.2808e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.013873 -0.019206 -0.003659" rpy="1.997735 -1.193253 0.225460"/><geometry><box size="0.018329 0.013755 0.047947"/></geometry></visual>
    <collision><origin xyz="0.013873 -0.019206 -0.003659" rpy="1.997735 -1.193253 0.225460"/><geometry><box size="0.018329 0.013755 0.047947"/></geometry></collision>
    <inertial><origin xyz="0.013873 -0.019206 -0.003659"/><mass value="0.03000"/><inertia ixx="6.8967e-06" ixy="0" ixz="0" iyy="6.8967e-06" iyz="0" izz="6.8967e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.023973" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018329 0.013755 0.047947"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023973" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018329 0.013755 0.047947"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023973"/><mass value="0.03000"/><inertia ixx="6.8967e-06" ixy="0" ixz="0" iyy="6.8967e-06" iyz="0" izz="6.8967e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.000287 0.026086 -0.013717" rpy="0.613286 1.318294 -2.560476"/>
    <axis xyz="0.732147 0.592763 -0.335548"/>
    <limit lower="-0.03073" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.002646 0.013614 -0.026008" rpy="-2.366526 -0.146679 0.088757"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03073" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.00000"/>
  </joint>
</robot>
