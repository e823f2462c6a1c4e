<?xml version="1.0"?>
<robot name="proc_jaw_9000216">
  <link name="post">
    <visual><origin xyz="0.039843 0.034541 0.034693" rpy="-0.860586 -0.567952 -1.289796"/><geometry><cylinder radius="0.017263" length="0.126241"/></geometry></visual>
    <collision><origin xyz="0.039843 0.034541 0.034693" rpy="-0.860586 -0.567952 -1.289796"/><geometry><cylinder radius="0.017263" length="0.126241"/></geometry></collision>
    <inertial><origin xyz="0.039843 0.034541 0.034693"/><mass value="0.50000"/><inertia ixx="3.1873e-03" ixy="0" ixz="0" iyy="3.1873e-03" iyz="0" izz="3.1873e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000115 0.012530 -0.007941" rpy="2.168439 0.313350 -2.943952"/><geometry><box size="0.136853 0.050843 0.029669"/></geometry></visual>
    <collision><origin xyz="0.000115 0.012530 -0.007941" rpy="2.168439 0.313350 -2.943952"/><geometry><box size="0.136853 0.050843 0.029669"/></geometry></collision>
    <inertial><origin xyz="0.000115 0.012530 -0.007941"/><mass value="0.30000"/><inertia ixx="5.6186e-04" ixy="0" ixz="0" iyy="5.6186e-04" iyz="0" izz="5.6186e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.022578" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026695 0.008853 0.045156"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022578" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026695 0.008853 0.045156"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022578"/><mass value="0.03000"/><inertia ixx="6.1173e-06" ixy="0" ixz="0" iyy="6.1173e-06" iyz="0" izz="6.1173e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.011691 -0.016577 0.009914" rpy="-0.471062 1.055553 -2.714575"/><geometry><box size="0.026695 0.008853 0.045156"/></geometry></visual>
    <collision><origin xyz="-0.011691 -0.016577 0.009914" rpy="-0.471062 1.055553 -2.714575"/><geometry><box size="0.026695 0.008853 0.045156"/></geometry></collision>
    <inertial><origin xyz="-0.011691 -0.016577 0.009914"/><mass value="0.03000"/><inertia ixx="6.1173e-06" ixy="0" ixz="0" iyy="6.1173e-06" iyz="0" izz="6.1173e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001262 -0.001094 -0.001099" rpy="-1.935474 0.418788 -0.569955"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.036514 0.018544 -0.028562" rpy="-2.619124 0.904977 -0.947934"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03297" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.036989 0.033264 -0.004272" rpy="3.108272 -0.149594 -0.561244"/>
    <axis xyz="0.728503 -0.647515 -0.223625"/>
    <limit lower="-0.03297" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="-0.00000"/>
  </joint>
</robot>
