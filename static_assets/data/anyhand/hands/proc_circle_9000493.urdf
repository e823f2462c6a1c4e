<?xml version="1.0"?>
<robot name="proc_circle_9000493">
  <link name="post">
    <visual><origin xyz="0.021467 0.071383 -0.049249" rpy="2.898436 -0.966774 1.571410"/><geometry><cylinder radius="0.013422" length="0.178682"/></geometry></visual>
    <collision><origin xyz="0.021467 0.071383 -0.049249" rpy="2.898436 -0.966774 1.571410"/><geometry><cylinder radius="0.013422" length="0.178682"/></geometry></collision>
    <inertial><origin xyz="0.021467 0.071383 -0.049249"/><mass value="0.50000"/><inertia ixx="6.3855e-03" ixy="0" ixz="0" iyy="6.3855e-03" iyz="0" izz="6.3855e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.002402 0.024753 -0.002293" rpy="-1.789221 -1.133322 0.101684"/><geometry><cylinder radius="0.049673" length="0.049950"/></geometry></visual>
    <collision><origin xyz="0.002402 0.024753 -0.002293" rpy="-1.789221 -1.133322 0.101684"/><geometry><cylinder radius="0.049673" length="0.049950"/></geometry></collision>
    <inertial><origin xyz="0.002402 0.024753 -0.002293"/><mass value="0.30000"/><inertia ixx="2.9940e-04" ixy="0" ixz="0" iyy="2.9940e-04" iyz="0" izz="2.9940e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.062224 0.043446 3.089485"/><geometry><sphere radius="0.010262"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.062224 0.043446 3.089485"/><geometry><sphere radius="0.010262"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1064e-07" ixy="0" ixz="0" iyy="2.1064e-07" iyz="0" izz="2.1064e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.014507" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.020525 0.020525 0.029015"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014507" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.020525 0.020525 0.029015"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014507"/><mass value="0.01000"/><inertia ixx="8.4186e-07" ixy="0" ixz="0" iyy="8.4186e-07" iyz="0" izz="8.4186e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012742" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009441" length="0.025484"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012742" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009441" length="0.025484"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012742"/><mass value="0.01000"/><inertia ixx="2.5977e-06" ixy="0" ixz="0" iyy="2.5977e-06" iyz="0" izz="2.5977e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010984" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008620" length="0.021967"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010984" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008620" length="0.021967"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010984"/><mass value="0.01000"/><inertia ixx="1.9303e-06" ixy="0" ixz="0" iyy="1.9303e-06" iyz="0" izz="1.9303e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.478213 -0.112316 -0.719561"/><geometry><sphere radius="0.010262"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.478213 -0.112316 -0.719561"/><geometry><sphere radius="0.010262"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1064e-07" ixy="0" ixz="0" iyy="2.1064e-07" iyz="0" izz="2.1064e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.014044" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020525 0.020525 0.028087"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014044" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020525 0.020525 0.028087"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014044"/><mass value="0.01000"/><inertia ixx="7.8891e-07" ixy="0" ixz="0" iyy="7.8891e-07" iyz="0" izz="7.8891e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012731" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018883 0.018883 0.025462"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012731" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018883 0.018883 0.025462"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012731"/><mass value="0.01000"/><inertia ixx="6.4830e-07" ixy="0" ixz="0" iyy="6.4830e-07" iyz="0" izz="6.4830e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.007352" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008620"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007352" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008620"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007352"/><mass value="0.01000"/><inertia ixx="2.9725e-07" ixy="0" ixz="0" iyy="2.9725e-07" iyz="0" izz="2.9725e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.161316 -0.855726 2.424592"/><geometry><sphere radius="0.010262"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.161316 -0.855726 2.424592"/><geometry><sphere radius="0.010262"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1064e-07" ixy="0" ixz="0" iyy="2.1064e-07" iyz="0" izz="2.1064e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016498" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020525 0.020525 0.032996"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016498" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020525 0.020525 0.032996"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016498"/><mass value="0.01000"/><inertia ixx="1.0887e-06" ixy="0" ixz="0" iyy="1.0887e-06" iyz="0" izz="1.0887e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012746" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009441" length="0.025491"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012746" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009441" length="0.025491"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012746"/><mass value="0.01000"/><inertia ixx="2.5992e-06" ixy="0" ixz="0" iyy="2.5992e-06" iyz="0" izz="2.5992e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.006794 -0.009742 -0.004299" rpy="2.535439 1.143862 0.310943"/><geometry><box size="0.017241 0.017241 0.025262"/></geometry></visual>
    <collision><origin xyz="-0.006794 -0.009742 -0.004299" rpy="2.535439 1.143862 0.310943"/><geometry><box size="0.017241 0.017241 0.025262"/></geometry></collision>
    <inertial><origin xyz="-0.006794 -0.009742 -0.004299"/><mass value="0.01000"/><inertia ixx="6.3818e-07" ixy="0" ixz="0" iyy="6.3818e-07" iyz="0" izz="6.3818e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.004592" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007799" length="0.009183"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004592" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007799" length="0.009183"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004592"/><mass value="0.01000"/><inertia ixx="3.3733e-07" ixy="0" ixz="0" iyy="3.3733e-07" iyz="0" izz="3.3733e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.001254 -0.003660 0.002014" rpy="-1.090143 -0.046201 -2.835510"/><geometry><sphere radius="0.008723"/></geometry></visual>
    <collision><origin xyz="0.001254 -0.003660 0.002014" rpy="-1.090143 -0.046201 -2.835510"/><geometry><sphere radius="0.008723"/></geometry></collision>
    <inertial><origin xyz="0.001254 -0.003660 0.002014"/><mass value="0.00400"/><inertia ixx="1.2175e-07" ixy="0" ixz="0" iyy="1.2175e-07" iyz="0" izz="1.2175e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010262"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010262"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1064e-07" ixy="0" ixz="0" iyy="2.1064e-07" iyz="0" izz="2.1064e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.018856" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010262" length="0.037712"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.018856" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010262" length="0.037712"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.018856"/><mass value="0.01000"/><inertia ixx="5.6887e-06" ixy="0" ixz="0" iyy="5.6887e-06" iyz="0" izz="5.6887e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017243" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009441" length="0.034485"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017243" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009441" length="0.034485"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017243"/><mass value="0.01000"/><inertia ixx="4.7569e-06" ixy="0" ixz="0" iyy="4.7569e-06" iyz="0" izz="4.7569e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 -0.000000 0.011012" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017241 0.017241 0.022023"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011012" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017241 0.017241 0.022023"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011012"/><mass value="0.01000"/><inertia ixx="4.8502e-07" ixy="0" ixz="0" iyy="4.8502e-07" iyz="0" izz="4.8502e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000481 -0.001598 0.001103" rpy="1.318632 0.843228 -2.277640"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.037321 0.057614 -0.016567" rpy="1.094097 1.205537 -2.792299"/>
    <axis xyz="0.066612 0.871153 -0.486472"/>
    <limit lower="-0.36129" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.062224 0.043446 3.089485"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.19491" upper="0.27516" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.029015" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.98412" upper="-0.06975" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.025484" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86564" upper="0.00675" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.84473" offset="0.01567"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.011570 0.060732 -0.034124" rpy="-2.949198 0.786037 -1.041818"/>
    <axis xyz="-0.378131 -0.280529 0.882225"/>
    <limit lower="0.00000" upper="0.25008" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.478213 -0.112316 -0.719561"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.46228" upper="0.95037" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.028087" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.43618" upper="0.70594" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.73771" offset="-0.04515"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.025462" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.27367" upper="0.89647" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.75754" offset="0.12653"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.014703" rpy="-1.312822 0.095467 -0.808307"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.025674 0.065650 0.004196" rpy="-2.499887 -0.222723 0.540712"/>
    <axis xyz="-0.456204 0.610790 -0.647158"/>
    <limit lower="-0.33727" upper="0.33727" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.161316 -0.855726 2.424592"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.87215" upper="0.31224" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.032996" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04262" upper="0.64794" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.025491" rpy="-1.986338 0.567939 1.084178"/>
    <axis xyz="0.394225 0.126691 -0.910240"/>
    <limit lower="0.03486" upper="0.95427" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.013588 -0.019484 -0.008597" rpy="2.535439 1.143862 0.310943"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.09762" upper="-0.36329" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-0.68994" offset="-0.38924"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="0.000000 -0.000000 0.009183" rpy="-1.067597 -0.291662 3.036707"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.018903 0.063257 0.025059" rpy="1.550662 -0.388363 3.007132"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.44908" upper="0.44908" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.80021" upper="0.36053" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.037712" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02508" upper="0.77280" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.034485" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.91337" upper="0.12409" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="-1.17495" offset="0.04462"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.000000 -0.000000 0.022023" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
