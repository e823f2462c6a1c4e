<?xml version="1.0"?>
<robot name="proc_jaw_9000528">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.007946 -0.008848 0.005482" rpy="-1.134545 0.135781 -2.346869"/><geometry><box size="0.108408 0.053493 0.026190"/></geometry></visual>
    <collision><origin xyz="0.007946 -0.008848 0.005482" rpy="-1.134545 0.135781 -2.346869"/><geometry><box size="0.108408 0.053493 0.026190"/></geometry></collision>
    <inertial><origin xyz="0.007946 -0.008848 0.005482"/><mass value="0.30000"/><inertia ixx="3.5257e-04" ixy="0" ixz="0" iyy="3.5257e-04" iyz="0" izz="3.5257e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.001910 -0.021289 -0.006822" rpy="2.491439 -1.178833 -0.792775"/><geometry><box size="0.021607 0.008403 0.044874"/></geometry></visual>
    <collision><origin xyz="0.001910 -0.021289 -0.006822" rpy="2.491439 -1.178833 -0.792775"/><geometry><box size="0.021607 0.008403 0.044874"/></geometry></collision>
    <inertial><origin xyz="0.001910 -0.021289 -0.006822"/><mass value="0.03000"/><inertia ixx="6.0410e-06" ixy="0" ixz="0" iyy="6.0410e-06" iyz="0" izz="6.0410e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.006235 -0.015718 0.014748" rpy="-0.850077 0.089405 -2.685713"/><geometry><box size="0.021607 0.008403 0.044874"/></geometry></visual>
    <collision><origin xyz="0.006235 -0.015718 0.014748" rpy="-0.850077 0.089405 -2.685713"/><geometry><box size="0.021607 0.008403 0.044874"/></geometry></collision>
    <inertial><origin xyz="0.006235 -0.015718 0.014748"/><mass value="0.03000"/><inertia ixx="6.0410e-06" ixy="0" ixz="0" iyy="6.0410e-06" iyz="0" izz="6.0410e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.149895 -0.021270 0.009518" rpy="-1.414276 -0.044094 0.126110"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.012194 -0.022757 0.010544" rpy="-0.745611 -0.418418 0.834261"/>
    <axis xyz="-0.959616 -0.160219 0.231230"/>
    <limit lower="0.00000" upper="0.03425" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.044572 0.010230 0.016859" rpy="0.095252 -1.312725 1.311197"/>
    <axis xyz="-0.350766 0.562996 0.748330"/>
    <limit lower="0.00000" upper="0.03425" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="-1.00000" offset="0.03425"/>
  </joint>
</robot>
