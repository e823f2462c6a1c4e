<?xml version="1.0"?>
<robot name="proc_jaw_9000102">
  <link name="post">
    <visual><origin xyz="-0.020536 -0.048341 -0.020628" rpy="1.990264 -0.456558 -0.595830"/><geometry><cylinder radius="0.020028" length="0.112855"/></geometry></visual>
    <collision><origin xyz="-0.020536 -0.048341 -0.020628" rpy="1.990264 -0.456558 -0.595830"/><geometry><cylinder radius="0.020028" length="0.112855"/></geometry></collision>
    <inertial><origin xyz="-0.020536 -0.048341 -0.020628"/><mass value="0.50000"/><inertia ixx="2.5473e-03" ixy="0" ixz="0" iyy="2.5473e-03" iyz="0" izz="2.5473e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018772" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.107042 0.057053 0.037544"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018772" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.107042 0.057053 0.037544"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018772"/><mass value="0.30000"/><inertia ixx="3.4374e-04" ixy="0" ixz="0" iyy="3.4374e-04" iyz="0" izz="3.4374e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.001469 0.007631 -0.020295" rpy="3.038637 0.351524 -2.052420"/><geometry><box size="0.024622 0.013857 0.043465"/></geometry></visual>
    <collision><origin xyz="0.001469 0.007631 -0.020295" rpy="3.038637 0.351524 -2.052420"/><geometry><box size="0.024622 0.013857 0.043465"/></geometry></collision>
    <inertial><origin xyz="0.001469 0.007631 -0.020295"/><mass value="0.03000"/><inertia ixx="5.6676e-06" ixy="0" ixz="0" iyy="5.6676e-06" iyz="0" izz="5.6676e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.021732" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024622 0.013857 0.043465"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021732" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.024622 0.013857 0.043465"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021732"/><mass value="0.03000"/><inertia ixx="5.6676e-06" ixy="0" ixz="0" iyy="5.6676e-06" iyz="0" izz="5.6676e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000728 0.001713 0.000731" rpy="-0.878506 0.960993 0.195288"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.008928 0.000000 0.038544" rpy="2.781934 -0.067624 2.690567"/>
    <axis xyz="0.897943 -0.429404 -0.096489"/>
    <limit lower="-0.02701" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.008928 0.000000 0.038544" rpy="0.000000 -0.000000 1.570796"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.02701" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="-0.00000"/>
  </joint>
</robot>
