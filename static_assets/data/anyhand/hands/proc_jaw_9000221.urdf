<?xml version="1.0"?>
<robot name="proc_jaw_9000221">
  <link name="palm">
    <visual><origin xyz="0.005559 -0.016935 0.005045" rpy="0.627007 -1.227796 1.232209"/><geometry><box size="0.143807 0.041515 0.037049"/></geometry></visual>
    <collision><origin xyz="0.005559 -0.016935 0.005045" rpy="0.627007 -1.227796 1.232209"/><geometry><box size="0.143807 0.041515 0.037049"/></geometry></collision>
    <inertial><origin xyz="0.005559 -0.016935 0.005045"/><mass value="0.30000"/><inertia ixx="6.2041e-04" ixy="0" ixz="0" iyy="6.2041e-04" iyz="0" izz="6.2041e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.024478 -0.008664 -0.013312" rpy="-2.163794 0.615783 -2.282194"/><geometry><box size="0.027337 0.008369 0.058360"/></geometry></visual>
    <collision><origin xyz="0.024478 -0.008664 -0.013312" rpy="-2.163794 0.615783 -2.282194"/><geometry><box size="0.027337 0.008369 0.058360"/></geometry></collision>
    <inertial><origin xyz="0.024478 -0.008664 -0.013312"/><mass value="0.03000"/><inertia ixx="1.0218e-05" ixy="0" ixz="0" iyy="1.0218e-05" iyz="0" izz="1.0218e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.029180" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.027337 0.008369 0.058360"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029180" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.027337 0.008369 0.058360"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029180"/><mass value="0.03000"/><inertia ixx="1.0218e-05" ixy="0" ixz="0" iyy="1.0218e-05" iyz="0" izz="1.0218e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.012110 -0.032823 0.016187" rpy="2.299028 -0.231559 -1.847085"/>
    <axis xyz="-0.110575 0.727676 -0.676950"/>
    <limit lower="0.00000" upper="0.04921" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.010728 -0.036747 0.004538" rpy="-1.289288 -0.198627 -2.881408"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.04921" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
