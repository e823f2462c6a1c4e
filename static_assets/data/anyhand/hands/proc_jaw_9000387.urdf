<?xml version="1.0"?>
<robot name="proc_jaw_9000387">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.065619" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016378" length="0.131239"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.065619" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016378" length="0.131239"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.065619"/><mass value="0.50000"/><inertia ixx="3.4447e-03" ixy="0" ixz="0" iyy="3.4447e-03" iyz="0" izz="3.4447e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.008517 0.017720 0.003651" rpy="1.310199 -0.783375 -2.507543"/><geometry><box size="0.138039 0.057767 0.039993"/></geometry></visual>
    <collision><origin xyz="-0.008517 0.017720 0.003651" rpy="1.310199 -0.783375 -2.507543"/><geometry><box size="0.138039 0.057767 0.039993"/></geometry></collision>
    <inertial><origin xyz="-0.008517 0.017720 0.003651"/><mass value="0.30000"/><inertia ixx="5.7164e-04" ixy="0" ixz="0" iyy="5.7164e-04" iyz="0" izz="5.7164e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.029492 0.021208 -0.016287" rpy="1.993467 -0.072604 -2.226857"/><geometry><box size="0.026428 0.013174 0.079620"/></geometry></visual>
    <collision><origin xyz="-0.029492 0.021208 -0.016287" rpy="1.993467 -0.072604 -2.226857"/><geometry><box size="0.026428 0.013174 0.079620"/></geometry></collision>
    <inertial><origin xyz="-0.029492 0.021208 -0.016287"/><mass value="0.03000"/><inertia ixx="1.9018e-05" ixy="0" ixz="0" iyy="1.9018e-05" iyz="0" izz="1.9018e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.027683 0.021767 0.018566" rpy="-1.012280 -0.494801 0.616030"/><geometry><box size="0.026428 0.013174 0.079620"/></geometry></visual>
    <collision><origin xyz="-0.027683 0.021767 0.018566" rpy="-1.012280 -0.494801 0.616030"/><geometry><box size="0.026428 0.013174 0.079620"/></geometry></collision>
    <inertial><origin xyz="-0.027683 0.021767 0.018566"/><mass value="0.03000"/><inertia ixx="1.9018e-05" ixy="0" ixz="0" iyy="1.9018e-05" iyz="0" izz="1.9018e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.773968 -0.439987 2.458866"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.036658 0.022209 0.031217" rpy="1.024873 -0.080462 -0.432202"/>
    <axis xyz="0.284686 -0.302643 -0.909594"/>
    <limit lower="0.00000" upper="0.02505" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.012559 0.039931 0.001424" rpy="-0.022913 -0.356436 -0.520102"/>
    <axis xyz="0.022482 0.665195 -0.746331"/>
    <limit lower="0.00000" upper="0.02505" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.02505"/>
  </joint>
</robot>
