<?xml version="1.0"?>
<robot name="proc_jaw_9000184">
  <link name="palm">
    <visual><origin xyz="-0.012017 -0.001082 -0.005592" rpy="2.052888 0.434717 -1.264081"/><geometry><box size="0.128551 0.030273 0.026598"/></geometry></visual>
    <collision><origin xyz="-0.012017 -0.001082 -0.005592" rpy="2.052888 0.434717 -1.264081"/><geometry><box size="0.128551 0.030273 0.026598"/></geometry></collision>
    <inertial><origin xyz="-0.012017 -0.001082 -0.005592"/><mass value="0.30000"/><inertia ixx="4.9576e-04" ixy="0" ixz="0" iyy="4.9576e-04" iyz="0" izz="4.9576e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.028059" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019763 0.013916 0.056117"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028059" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019763 0.013916 0.056117"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028059"/><mass value="0.03000"/><inertia ixx="9.4474e-06" ixy="0" ixz="0" iyy="9.4474e-06" iyz="0" izz="9.4474e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.021650 0.010443 0.014474" rpy="1.028800 -0.001389 -2.019379"/><geometry><box size="0.019763 0.013916 0.056117"/></geometry></visual>
    <collision><origin xyz="-0.021650 0.010443 0.014474" rpy="1.028800 -0.001389 -2.019379"/><geometry><box size="0.019763 0.013916 0.056117"/></geometry></collision>
    <inertial><origin xyz="-0.021650 0.010443 0.014474"/><mass value="0.03000"/><inertia ixx="9.4474e-06" ixy="0" ixz="0" iyy="9.4474e-06" iyz="0" izz="9.4474e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.014352 -0.035671 -0.027886" rpy="-2.355430 0.933348 0.984405"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02970" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.027392 0.005500 -0.007833" rpy="-1.423077 -0.172784 0.762049"/>
    <axis xyz="-0.465327 0.222645 -0.856680"/>
    <limit lower="-0.02970" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="-0.02970"/>
  </joint>
</robot>
