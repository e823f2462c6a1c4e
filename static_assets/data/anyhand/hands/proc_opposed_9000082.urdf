<?xml version="1.0"?>
<robot name="proc_opposed_9000082">
  <link name="post">
    <visual><origin xyz="-0.038578 -0.026714 0.056769" rpy="0.111160 0.683198 -2.360930"/><geometry><cylinder radius="0.019927" length="0.147305"/></geometry></visual>
    <collision><origin xyz="-0.038578 -0.026714 0.056769" rpy="0.111160 0.683198 -2.360930"/><geometry><cylinder radius="0.019927" length="0.147305"/></geometry></collision>
    <inertial><origin xyz="-0.038578 -0.026714 0.056769"/><mass value="0.50000"/><inertia ixx="4.3398e-03" ixy="0" ixz="0" iyy="4.3398e-03" iyz="0" izz="4.3398e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.010748 0.022200 0.000459" rpy="-1.536144 1.004123 -0.421640"/><geometry><box size="0.050534 0.086449 0.049338"/></geometry></visual>
    <collision><origin xyz="0.010748 0.022200 0.000459" rpy="-1.536144 1.004123 -0.421640"/><geometry><box size="0.050534 0.086449 0.049338"/></geometry></collision>
    <inertial><origin xyz="0.010748 0.022200 0.000459"/><mass value="0.30000"/><inertia ixx="2.2420e-04" ixy="0" ixz="0" iyy="2.2420e-04" iyz="0" izz="2.2420e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="2.937609 0.524045 -0.242315"/><geometry><sphere radius="0.007764"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="2.937609 0.524045 -0.242315"/><geometry><sphere radius="0.007764"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2055e-07" ixy="0" ixz="0" iyy="1.2055e-07" iyz="0" izz="1.2055e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.033084" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007764" length="0.066169"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033084" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007764" length="0.066169"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033084"/><mass value="0.01000"/><inertia ixx="1.7513e-05" ixy="0" ixz="0" iyy="1.7513e-05" iyz="0" izz="1.7513e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007764"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007764"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2055e-07" ixy="0" ixz="0" iyy="1.2055e-07" iyz="0" izz="1.2055e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.017453" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015527 0.015527 0.034905"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017453" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015527 0.015527 0.034905"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017453"/><mass value="0.01000"/><inertia ixx="1.2184e-06" ixy="0" ixz="0" iyy="1.2184e-06" iyz="0" izz="1.2184e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.005756 0.008854 0.008841" rpy="0.872862 -0.046675 -2.526044"/><geometry><box size="0.014285 0.014285 0.027545"/></geometry></visual>
    <collision><origin xyz="-0.005756 0.008854 0.008841" rpy="0.872862 -0.046675 -2.526044"/><geometry><box size="0.014285 0.014285 0.027545"/></geometry></collision>
    <inertial><origin xyz="-0.005756 0.008854 0.008841"/><mass value="0.01000"/><inertia ixx="7.5873e-07" ixy="0" ixz="0" iyy="7.5873e-07" iyz="0" izz="7.5873e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007764"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007764"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2055e-07" ixy="0" ixz="0" iyy="1.2055e-07" iyz="0" izz="1.2055e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.052943" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007764" length="0.105885"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052943" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007764" length="0.105885"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052943"/><mass value="0.01000"/><inertia ixx="4.4847e-05" ixy="0" ixz="0" iyy="4.4847e-05" iyz="0" izz="4.4847e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.001048 0.000725 -0.001542" rpy="-2.141409 1.024906 2.916582"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.004623 0.068004 -0.004387" rpy="1.115814 0.677735 -1.152120"/>
    <axis xyz="0.524303 0.079075 0.847852"/>
    <limit lower="-0.21501" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.937609 0.524045 -0.242315"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32692" upper="1.06970" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.066169" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.008606 0.062070 -0.027173" rpy="-1.729460 1.004123 -0.421640"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.21501" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32692" upper="1.06970" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.034905" rpy="0.786116 0.431145 2.685363"/>
    <axis xyz="0.815568 0.576778 -0.046658"/>
    <limit lower="-1.14112" upper="0.03237" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.011511 0.017708 0.017682" rpy="0.872862 -0.046675 -2.526044"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.049508 0.041335 0.017978" rpy="1.311466 -1.004123 2.719953"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.21501" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06970" upper="0.32692" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
</robot>
