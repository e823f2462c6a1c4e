<?xml version="1.0"?>
<robot name="proc_jaw_9000186">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017967" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.135730 0.045666 0.035933"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017967" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.135730 0.045666 0.035933"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017967"/><mass value="0.30000"/><inertia ixx="5.5268e-04" ixy="0" ixz="0" iyy="5.5268e-04" iyz="0" izz="5.5268e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.025778 0.005947 0.002303" rpy="-1.303053 -1.236788 1.090468"/><geometry><box size="0.020076 0.014520 0.053110"/></geometry></visual>
    <collision><origin xyz="-0.025778 0.005947 0.002303" rpy="-1.303053 -1.236788 1.090468"/><geometry><box size="0.020076 0.014520 0.053110"/></geometry></collision>
    <inertial><origin xyz="-0.025778 0.005947 0.002303"/><mass value="0.03000"/><inertia ixx="8.4619e-06" ixy="0" ixz="0" iyy="8.4619e-06" iyz="0" izz="8.4619e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.003802 0.009703 0.024424" rpy="-0.324375 0.244026 0.996524"/><geometry><box size="0.020076 0.014520 0.053110"/></geometry></visual>
    <collision><origin xyz="-0.003802 0.009703 0.024424" rpy="-0.324375 0.244026 0.996524"/><geometry><box size="0.020076 0.014520 0.053110"/></geometry></collision>
    <inertial><origin xyz="-0.003802 0.009703 0.024424"/><mass value="0.03000"/><inertia ixx="8.4619e-06" ixy="0" ixz="0" iyy="8.4619e-06" iyz="0" izz="8.4619e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.009260 0.000000 0.036933" rpy="1.201313 1.328265 -0.682521"/>
    <axis xyz="0.186361 0.930225 -0.316152"/>
    <limit lower="0.00000" upper="0.03227" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.009260 0.000000 0.036933" rpy="0.378163 0.143680 0.561691"/>
    <axis xyz="0.837635 -0.450242 0.309274"/>
    <limit lower="-0.03227" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
</robot>
