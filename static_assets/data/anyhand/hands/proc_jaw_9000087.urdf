<?xml version="1.0"?>
<robot name="proc_jaw_9000087">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.085383" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023759" length="0.170765"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.085383" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023759" length="0.170765"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.085383"/><mass value="0.50000"/><inertia ixx="5.8322e-03" ixy="0" ixz="0" iyy="5.8322e-03" iyz="0" izz="5.8322e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.016453" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.149843 0.033790 0.032906"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016453" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.149843 0.033790 0.032906"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016453"/><mass value="0.30000"/><inertia ixx="6.7359e-04" ixy="0" ixz="0" iyy="6.7359e-04" iyz="0" izz="6.7359e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.008787 0.014873 0.020765" rpy="-0.312353 0.630296 1.603196"/><geometry><box size="0.015224 0.010102 0.054022"/></geometry></visual>
    <collision><origin xyz="-0.008787 0.014873 0.020765" rpy="-0.312353 0.630296 1.603196"/><geometry><box size="0.015224 0.010102 0.054022"/></geometry></collision>
    <inertial><origin xyz="-0.008787 0.014873 0.020765"/><mass value="0.03000"/><inertia ixx="8.7552e-06" ixy="0" ixz="0" iyy="8.7552e-06" iyz="0" izz="8.7552e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.014392 0.008136 0.021361" rpy="0.570923 0.348496 -2.573986"/><geometry><box size="0.015224 0.010102 0.054022"/></geometry></visual>
    <collision><origin xyz="-0.014392 0.008136 0.021361" rpy="0.570923 0.348496 -2.573986"/><geometry><box size="0.015224 0.010102 0.054022"/></geometry></collision>
    <inertial><origin xyz="-0.014392 0.008136 0.021361"/><mass value="0.03000"/><inertia ixx="8.7552e-06" ixy="0" ixz="0" iyy="8.7552e-06" iyz="0" izz="8.7552e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.348331 -0.758316 -0.574116"/>
    <axis xyz="-0.609599 0.443387 0.657113"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="1.591948 0.056533 1.402947"/>
    <axis xyz="0.516807 -0.718513 -0.465457"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.001605 -0.000435 -0.001111" rpy="-2.248956 -0.484150 2.194341"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.007051 0.000000 0.033906" rpy="0.621540 0.331336 3.113915"/>
    <axis xyz="0.945247 0.211848 0.248253"/>
    <limit lower="-0.05846" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.065516 0.000000 0.033906" rpy="0.363903 0.561909 -1.929078"/>
    <axis xyz="0.296747 -0.808675 0.507924"/>
    <limit lower="-0.05846" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="-0.05846"/>
  </joint>
</robot>
