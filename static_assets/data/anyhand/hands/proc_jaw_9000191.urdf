<?xml version="1.0"?>
<robot name="proc_jaw_9000191">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.052659" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017488" length="0.105318"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052659" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017488" length="0.105318"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052659"/><mass value="0.50000"/><inertia ixx="2.2184e-03" ixy="0" ixz="0" iyy="2.2184e-03" iyz="0" izz="2.2184e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.004617 0.000282 -0.011872" rpy="3.019436 0.351778 -0.403321"/><geometry><box size="0.138346 0.049900 0.025483"/></geometry></visual>
    <collision><origin xyz="-0.004617 0.000282 -0.011872" rpy="3.019436 0.351778 -0.403321"/><geometry><box size="0.138346 0.049900 0.025483"/></geometry></collision>
    <inertial><origin xyz="-0.004617 0.000282 -0.011872"/><mass value="0.30000"/><inertia ixx="5.7419e-04" ixy="0" ixz="0" iyy="5.7419e-04" iyz="0" izz="5.7419e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.006012 0.028406 0.005420" rpy="-1.374324 0.348076 0.276359"/><geometry><box size="0.015685 0.010924 0.059074"/></geometry></visual>
    <collision><origin xyz="-0.006012 0.028406 0.005420" rpy="-1.374324 0.348076 0.276359"/><geometry><box size="0.015685 0.010924 0.059074"/></geometry></collision>
    <inertial><origin xyz="-0.006012 0.028406 0.005420"/><mass value="0.03000"/><inertia ixx="1.0469e-05" ixy="0" ixz="0" iyy="1.0469e-05" iyz="0" izz="1.0469e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="-0.005941 -0.025682 -0.013326" rpy="-2.495102 0.970085 2.084407"/><geometry><box size="0.015685 0.010924 0.059074"/></geometry></visual>
    <collision><origin xyz="-0.005941 -0.025682 -0.013326" rpy="-2.495102 0.970085 2.084407"/><geometry><box size="0.015685 0.010924 0.059074"/></geometry></collision>
    <inertial><origin xyz="-0.005941 -0.025682 -0.013326"/><mass value="0.03000"/><inertia ixx="1.0469e-05" ixy="0" ixz="0" iyy="1.0469e-05" iyz="0" izz="1.0469e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.641830 -1.027230 -2.538836"/>
    <axis xyz="-0.426050 0.032017 0.904133"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.586275 0.889105 0.477653"/>
    <axis xyz="-0.358185 0.618175 -0.699687"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.000135 0.001461 0.001360" rpy="-3.098886 -0.449961 -1.563062"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.003154 -0.002163 -0.027248" rpy="-1.379457 -0.217157 1.501866"/>
    <axis xyz="-0.375098 0.096526 -0.921946"/>
    <limit lower="0.00000" upper="0.05245" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.061329 0.022661 -0.004032" rpy="1.330702 -0.499892 2.389226"/>
    <axis xyz="0.939370 -0.040639 -0.340488"/>
    <limit lower="-0.05245" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="-0.05245"/>
  </joint>
</robot>
