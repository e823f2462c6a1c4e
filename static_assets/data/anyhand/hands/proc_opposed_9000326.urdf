<?xml version="1.0"?>
<robot name="proc_opposed_9000326">
  <link name="post">
    <visual><origin xyz="0.059076 0.002483 0.095780" rpy="0.542226 -0.114877 1.800816"/><geometry><cylinder radius="0.019380" length="0.225122"/></geometry></visual>
    <collision><origin xyz="0.059076 0.002483 0.095780" rpy="0.542226 -0.114877 1.800816"/><geometry><cylinder radius="0.019380" length="0.225122"/></geometry></collision>
    <inertial><origin xyz="0.059076 0.002483 0.095780"/><mass value="0.50000"/><inertia ixx="1.0136e-02" ixy="0" ixz="0" iyy="1.0136e-02" iyz="0" izz="1.0136e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012334" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.058051 0.092074 0.024667"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012334" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.058051 0.092074 0.024667"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012334"/><mass value="0.30000"/><inertia ixx="2.5433e-04" ixy="0" ixz="0" iyy="2.5433e-04" iyz="0" izz="2.5433e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.025432" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007224" length="0.050863"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.025432" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007224" length="0.050863"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.025432"/><mass value="0.01000"/><inertia ixx="1.0348e-05" ixy="0" ixz="0" iyy="1.0348e-05" iyz="0" izz="1.0348e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.014812" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006646" length="0.029624"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014812" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006646" length="0.029624"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014812"/><mass value="0.01000"/><inertia ixx="3.5104e-06" ixy="0" ixz="0" iyy="3.5104e-06" iyz="0" izz="3.5104e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.001796 0.010383 0.003665" rpy="-0.779143 1.090829 0.903071"/><geometry><box size="0.012136 0.012136 0.022313"/></geometry></visual>
    <collision><origin xyz="-0.001796 0.010383 0.003665" rpy="-0.779143 1.090829 0.903071"/><geometry><box size="0.012136 0.012136 0.022313"/></geometry></collision>
    <inertial><origin xyz="-0.001796 0.010383 0.003665"/><mass value="0.01000"/><inertia ixx="4.9787e-07" ixy="0" ixz="0" iyy="4.9787e-07" iyz="0" izz="4.9787e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.002878 -0.001022 -0.000312" rpy="-1.681565 0.402599 -1.955627"/><geometry><sphere radius="0.006140"/></geometry></visual>
    <collision><origin xyz="0.002878 -0.001022 -0.000312" rpy="-1.681565 0.402599 -1.955627"/><geometry><sphere radius="0.006140"/></geometry></collision>
    <inertial><origin xyz="0.002878 -0.001022 -0.000312"/><mass value="0.00400"/><inertia ixx="6.0321e-08" ixy="0" ixz="0" iyy="6.0321e-08" iyz="0" izz="6.0321e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.048743" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007224" length="0.097487"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.048743" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007224" length="0.097487"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.048743"/><mass value="0.01000"/><inertia ixx="3.8015e-05" ixy="0" ixz="0" iyy="3.8015e-05" iyz="0" izz="3.8015e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001050 -0.000044 -0.001702" rpy="-3.007692 0.538260 0.298967"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.034813 0.033891" rpy="-0.183197 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.31782" upper="1.18984" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.050863" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01889" upper="1.05275" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.029624" rpy="1.231436 0.161671 -1.276889"/>
    <axis xyz="0.285916 0.362581 -0.887010"/>
    <limit lower="-0.10706" upper="0.78821" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="-0.003592 0.020766 0.007331" rpy="0.701875 -0.643706 1.943088"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.034813 0.033891" rpy="-0.151893 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40739" upper="1.68644" effort="2" velocity="4"/>
  </joint>
</robot>
