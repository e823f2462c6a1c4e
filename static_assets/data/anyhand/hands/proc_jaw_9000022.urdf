<?xml version="1.0"?>
<robot name="proc_jaw_9000022">
  <link name="palm">
    <visual><origin xyz="-0.015825 0.010771 0.013472" rpy="0.507696 -0.851855 -1.234258"/><geometry><box size="0.109034 0.039925 0.046816"/></geometry></visual>
    <collision><origin xyz="-0.015825 0.010771 0.013472" rpy="0.507696 -0.851855 -1.234258"/><geometry><box size="0.109034 0.039925 0.046816"/></geometry></collision>
    <inertial><origin xyz="-0.015825 0.010771 0.013472"/><mass value="0.30000"/><inertia ixx="3.5665e-04" ixy="0" ixz="0" iyy="3.5665e-04" iyz="0" izz="3.5665e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.026072" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024473 0.014591 0.052144"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026072" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024473 0.014591 0.052144"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026072"/><mass value="0.03000"/><inertia ixx="8.1570e-06" ixy="0" ixz="0" iyy="8.1570e-06" iyz="0" izz="8.1570e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.012553 -0.004568 -0.022390" rpy="-2.907770 0.489029 0.818216"/><geometry><box size="0.024473 0.014591 0.052144"/></geometry></visual>
    <collision><origin xyz="-0.012553 -0.004568 -0.022390" rpy="-2.907770 0.489029 0.818216"/><geometry><box size="0.024473 0.014591 0.052144"/></geometry></collision>
    <inertial><origin xyz="-0.012553 -0.004568 -0.022390"/><mass value="0.03000"/><inertia ixx="8.1570e-06" ixy="0" ixz="0" iyy="8.1570e-06" iyz="0" izz="8.1570e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.022712 -0.005478 0.060784" rpy="0.917887 0.325922 -2.408577"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03491" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.034347 0.027781 0.020524" rpy="2.206081 0.597096 0.737508"/>
    <axis xyz="-0.635667 0.744373 0.204540"/>
    <limit lower="-0.03491" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="-0.03491"/>
  </joint>
</robot>
