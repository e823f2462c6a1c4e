<?xml version="1.0"?>
<robot name="proc_jaw_9000071">
  <link name="post">
    <visual><origin xyz="0.029792 0.033079 -0.022528" rpy="2.330683 -0.855979 1.785953"/><geometry><cylinder radius="0.019120" length="0.099785"/></geometry></visual>
    <collision><origin xyz="0.029792 0.033079 -0.022528" rpy="2.330683 -0.855979 1.785953"/><geometry><cylinder radius="0.019120" length="0.099785"/></geometry></collision>
    <inertial><origin xyz="0.029792 0.033079 -0.022528"/><mass value="0.50000"/><inertia ixx="1.9914e-03" ixy="0" ixz="0" iyy="1.9914e-03" iyz="0" izz="1.9914e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.001155 0.022097 0.000384" rpy="-1.550246 0.566236 -0.041218"/><geometry><box size="0.131146 0.049712 0.044261"/></geometry></visual>
    <collision><origin xyz="0.001155 0.022097 0.000384" rpy="-1.550246 0.566236 -0.041218"/><geometry><box size="0.131146 0.049712 0.044261"/></geometry></collision>
    <inertial><origin xyz="0.001155 0.022097 0.000384"/><mass value="0.30000"/><inertia ixx="5.1597e-04" ixy="0" ixz="0" iyy="5.1597e-04" iyz="0" izz="5.1597e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.037488" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028053 0.012561 0.074975"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037488" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028053 0.012561 0.074975"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037488"/><mass value="0.03000"/><inertia ixx="1.6864e-05" ixy="0" ixz="0" iyy="1.6864e-05" iyz="0" izz="1.6864e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.000000 0.000000 0.037488" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028053 0.012561 0.074975"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037488" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.028053 0.012561 0.074975"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037488"/><mass value="0.03000"/><inertia ixx="1.6864e-05" ixy="0" ixz="0" iyy="1.6864e-05" iyz="0" izz="1.6864e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001194 -0.001326 0.000903" rpy="0.450396 -0.026985 2.453308"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.009345 0.044905 -0.003657" rpy="-1.538482 -1.004228 -0.079511"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03704" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.004619 0.045481 0.005227" rpy="1.538482 1.004228 3.062081"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.03704" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="0.00000"/>
  </joint>
</robot>
