<?xml version="1.0"?>
<robot name="proc_jaw_9000310">
  <link name="post">
    <visual><origin xyz="0.059067 0.038359 0.004428" rpy="1.216620 -1.388876 2.495554"/><geometry><cylinder radius="0.019138" length="0.141137"/></geometry></visual>
    <collision><origin xyz="0.059067 0.038359 0.004428" rpy="1.216620 -1.388876 2.495554"/><geometry><cylinder radius="0.019138" length="0.141137"/></geometry></collision>
    <inertial><origin xyz="0.059067 0.038359 0.004428"/><mass value="0.50000"/><inertia ixx="3.9839e-03" ixy="0" ixz="0" iyy="3.9839e-03" iyz="0" izz="3.9839e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.018077 -0.014172 0.004570" rpy="-1.286890 -0.800168 -2.442059"/><geometry><box size="0.102223 0.036519 0.046840"/></geometry></visual>
    <collision><origin xyz="0.018077 -0.014172 0.004570" rpy="-1.286890 -0.800168 -2.442059"/><geometry><box size="0.102223 0.036519 0.046840"/></geometry></collision>
    <inertial><origin xyz="0.018077 -0.014172 0.004570"/><mass value="0.30000"/><inertia ixx="3.1349e-04" ixy="0" ixz="0" iyy="3.1349e-04" iyz="0" izz="3.1349e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.019019 -0.004947 0.005166" rpy="-0.087878 -1.312719 2.977977"/><geometry><box size="0.021592 0.014824 0.040639"/></geometry></visual>
    <collision><origin xyz="0.019019 -0.004947 0.005166" rpy="-0.087878 -1.312719 2.977977"/><geometry><box size="0.021592 0.014824 0.040639"/></geometry></collision>
    <inertial><origin xyz="0.019019 -0.004947 0.005166"/><mass value="0.03000"/><inertia ixx="4.9545e-06" ixy="0" ixz="0" iyy="4.9545e-06" iyz="0" izz="4.9545e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.007246 -0.006512 -0.017832" rpy="2.649987 -0.095380 -1.014715"/><geometry><box size="0.021592 0.014824 0.040639"/></geometry></visual>
    <collision><origin xyz="-0.007246 -0.006512 -0.017832" rpy="2.649987 -0.095380 -1.014715"/><geometry><box size="0.021592 0.014824 0.040639"/></geometry></collision>
    <inertial><origin xyz="-0.007246 -0.006512 -0.017832"/><mass value="0.03000"/><inertia ixx="4.9545e-06" ixy="0" ixz="0" iyy="4.9545e-06" iyz="0" izz="4.9545e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.216620 -1.388876 2.495554"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="1.882719 0.881756 0.994156"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.031909 -0.033170 0.016087" rpy="-0.810381 0.162964 -0.681613"/>
    <axis xyz="-0.245983 -0.969015 -0.022399"/>
    <limit lower="0.00000" upper="0.03030" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.041942 -0.024727 0.002582" rpy="2.186094 -0.133674 -2.640251"/>
    <axis xyz="-0.772479 -0.427169 0.469896"/>
    <limit lower="0.00000" upper="0.03030" effort="2" velocity="4"/>
  </joint>
</robot>
