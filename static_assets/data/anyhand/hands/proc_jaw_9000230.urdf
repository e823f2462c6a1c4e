<?xml version="1.0"?>
<robot name="proc_jaw_9000230">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.111617" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018690" length="0.223233"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.111617" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018690" length="0.223233"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.111617"/><mass value="0.50000"/><inertia ixx="9.9666e-03" ixy="0" ixz="0" iyy="9.9666e-03" iyz="0" izz="9.9666e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.007891 0.006207 0.014634" rpy="-0.257300 0.549723 2.008502"/><geometry><box size="0.153707 0.054547 0.035494"/></geometry></visual>
    <collision><origin xyz="-0.007891 0.006207 0.014634" rpy="-0.257300 0.549723 2.008502"/><geometry><box size="0.153707 0.054547 0.035494"/></geometry></collision>
    <inertial><origin xyz="-0.007891 0.006207 0.014634"/><mass value="0.30000"/><inertia ixx="7.0878e-04" ixy="0" ixz="0" iyy="7.0878e-04" iyz="0" izz="7.0878e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.038479" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026534 0.009831 0.076957"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038479" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026534 0.009831 0.076957"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038479"/><mass value="0.03000"/><inertia ixx="1.7767e-05" ixy="0" ixz="0" iyy="1.7767e-05" iyz="0" izz="1.7767e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.038479" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026534 0.009831 0.076957"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038479" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.026534 0.009831 0.076957"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038479"/><mass value="0.03000"/><inertia ixx="1.7767e-05" ixy="0" ixz="0" iyy="1.7767e-05" iyz="0" izz="1.7767e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-2.740436 -0.460770 0.415334"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.018726 0.018105 0.026480" rpy="-0.564746 -0.218719 0.574324"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.04084" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.013727 0.007423 0.033706" rpy="0.564746 0.218719 -2.567269"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.04084" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.00000"/>
  </joint>
</robot>
