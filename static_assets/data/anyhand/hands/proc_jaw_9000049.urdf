<?xml version="1.0"?>
<robot name="proc_jaw_9000049">
  <link name="palm">
    <visual><origin xyz="0.002471 0.015338 -0.000507" rpy="-1.604847 -0.288733 -0.150034"/><geometry><box size="0.121658 0.046482 0.031087"/></geometry></visual>
    <collision><origin xyz="0.002471 0.015338 -0.000507" rpy="-1.604847 -0.288733 -0.150034"/><geometry><box size="0.121658 0.046482 0.031087"/></geometry></collision>
    <inertial><origin xyz="0.002471 0.015338 -0.000507"/><mass value="0.30000"/><inertia ixx="4.4402e-04" ixy="0" ixz="0" iyy="4.4402e-04" iyz="0" izz="4.4402e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.019177 -0.010950 0.003803" rpy="1.241976 1.017402 -1.334480"/><geometry><box size="0.016345 0.013613 0.044817"/></geometry></visual>
    <collision><origin xyz="-0.019177 -0.010950 0.003803" rpy="1.241976 1.017402 -1.334480"/><geometry><box size="0.016345 0.013613 0.044817"/></geometry></collision>
    <inertial><origin xyz="-0.019177 -0.010950 0.003803"/><mass value="0.03000"/><inertia ixx="6.0256e-06" ixy="0" ixz="0" iyy="6.0256e-06" iyz="0" izz="6.0256e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.019269 -0.003265 0.010963" rpy="-1.059532 0.013454 1.746215"/><geometry><box size="0.016345 0.013613 0.044817"/></geometry></visual>
    <collision><origin xyz="-0.019269 -0.003265 0.010963" rpy="-1.059532 0.013454 1.746215"/><geometry><box size="0.016345 0.013613 0.044817"/></geometry></collision>
    <inertial><origin xyz="-0.019269 -0.003265 0.010963"/><mass value="0.03000"/><inertia ixx="6.0256e-06" ixy="0" ixz="0" iyy="6.0256e-06" iyz="0" izz="6.0256e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.044801 0.025661 0.010879" rpy="-2.359158 -0.293063 -1.245232"/>
    <axis xyz="-0.502460 0.707183 -0.497419"/>
    <limit lower="0.00000" upper="0.03308" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.034599 0.037664 -0.012973" rpy="-1.307817 -0.338256 -1.280751"/>
    <axis xyz="0.479724 0.096943 0.872048"/>
    <limit lower="0.00000" upper="0.03308" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
