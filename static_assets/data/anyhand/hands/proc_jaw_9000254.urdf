<?xml version="1.0"?>
<robot name="proc_jaw_9000254">
  <link name="palm">
    <visual><origin xyz="0.007115 0.006623 -0.003347" rpy="1.942925 0.461173 2.492347"/><geometry><box size="0.117005 0.030148 0.020560"/></geometry></visual>
    <collision><origin xyz="0.007115 0.006623 -0.003347" rpy="1.942925 0.461173 2.492347"/><geometry><box size="0.117005 0.030148 0.020560"/></geometry></collision>
    <inertial><origin xyz="0.007115 0.006623 -0.003347"/><mass value="0.30000"/><inertia ixx="4.1071e-04" ixy="0" ixz="0" iyy="4.1071e-04" iyz="0" izz="4.1071e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.035977" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015279 0.008696 0.071954"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035977" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015279 0.008696 0.071954"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035977"/><mass value="0.03000"/><inertia ixx="1.5532e-05" ixy="0" ixz="0" iyy="1.5532e-05" iyz="0" izz="1.5532e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.026989 -0.023589 0.003086" rpy="-1.466009 0.609310 -2.228963"/><geometry><box size="0.015279 0.008696 0.071954"/></geometry></visual>
    <collision><origin xyz="0.026989 -0.023589 0.003086" rpy="-1.466009 0.609310 -2.228963"/><geometry><box size="0.015279 0.008696 0.071954"/></geometry></collision>
    <inertial><origin xyz="0.026989 -0.023589 0.003086"/><mass value="0.03000"/><inertia ixx="1.5532e-05" ixy="0" ixz="0" iyy="1.5532e-05" iyz="0" izz="1.5532e-05"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.010394 0.017326 -0.009845" rpy="-2.202494 0.986747 -1.369271"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03244" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.019450 0.010452 -0.004196" rpy="-2.964032 0.490387 -0.023835"/>
    <axis xyz="0.430886 0.386295 -0.815545"/>
    <limit lower="0.00000" upper="0.03244" effort="2" velocity="4"/>
  </joint>
</robot>
