<?xml version="1.0"?>
<robot name="proc_jaw_9000484">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.019444" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.139625 0.040203 0.038889"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019444" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.139625 0.040203 0.038889"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019444"/><mass value="0.30000"/><inertia ixx="5.8485e-04" ixy="0" ixz="0" iyy="5.8485e-04" iyz="0" izz="5.8485e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.031847" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017142 0.014586 0.063695"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031847" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017142 0.014586 0.063695"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031847"/><mass value="0.03000"/><inertia ixx="1.2171e-05" ixy="0" ixz="0" iyy="1.2171e-05" iyz="0" izz="1.2171e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.028175 0.012788 -0.007544" rpy="1.836989 0.449808 -1.878866"/><geometry><box size="0.017142 0.014586 0.063695"/></geometry></visual>
    <collision><origin xyz="-0.028175 0.012788 -0.007544" rpy="1.836989 0.449808 -1.878866"/><geometry><box size="0.017142 0.014586 0.063695"/></geometry></collision>
    <inertial><origin xyz="-0.028175 0.012788 -0.007544"/><mass value="0.03000"/><inertia ixx="1.2171e-05" ixy="0" ixz="0" iyy="1.2171e-05" iyz="0" izz="1.2171e-05"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.045110 0.066607 0.132873" rpy="-1.633379 -0.519092 -3.031720"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.009293 0.000000 0.039889" rpy="0.000000 -0.000000 -1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.04203" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.051322 0.000000 0.039889" rpy="2.103811 1.085801 -0.625750"/>
    <axis xyz="0.377869 0.319966 -0.868813"/>
    <limit lower="0.00000" upper="0.04203" effort="2" velocity="4"/>
  </joint>
</robot>
