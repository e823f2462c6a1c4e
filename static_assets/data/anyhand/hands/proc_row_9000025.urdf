<?xml version="1.0"?>
<robot name="proc_row_9000025">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.021764 0.031921 0.002729" rpy="-1.497739 -0.263763 0.579325"/><geometry><box size="0.093774 0.018462 0.077461"/></geometry></visual>
    <collision><origin xyz="-0.021764 0.031921 0.002729" rpy="-1.497739 -0.263763 0.579325"/><geometry><box size="0.093774 0.018462 0.077461"/></geometry></collision>
    <inertial><origin xyz="-0.021764 0.031921 0.002729"/><mass value="0.30000"/><inertia ixx="2.6380e-04" ixy="0" ixz="0" iyy="2.6380e-04" iyz="0" izz="2.6380e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009646"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009646"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8608e-07" ixy="0" ixz="0" iyy="1.8608e-07" iyz="0" izz="1.8608e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.026265" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009646" length="0.052530"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026265" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009646" length="0.052530"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026265"/><mass value="0.01000"/><inertia ixx="1.1038e-05" ixy="0" ixz="0" iyy="1.1038e-05" iyz="0" izz="1.1038e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.007934" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008874" length="0.015869"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007934" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008874" length="0.015869"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007934"/><mass value="0.01000"/><inertia ixx="1.0073e-06" ixy="0" ixz="0" iyy="1.0073e-06" iyz="0" izz="1.0073e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.038000 0.024856 0.023066" rpy="0.201567 -1.090260 -0.805734"/><geometry><box size="0.017538 0.017538 0.101859"/></geometry></visual>
    <collision><origin xyz="-0.038000 0.024856 0.023066" rpy="0.201567 -1.090260 -0.805734"/><geometry><box size="0.017538 0.017538 0.101859"/></geometry></collision>
    <inertial><origin xyz="-0.038000 0.024856 0.023066"/><mass value="0.01000"/><inertia ixx="1.0375e-05" ixy="0" ixz="0" iyy="1.0375e-05" iyz="0" izz="1.0375e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.015036" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017538 0.017538 0.030072"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015036" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017538 0.017538 0.030072"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015036"/><mass value="0.01000"/><inertia ixx="9.0431e-07" ixy="0" ixz="0" iyy="9.0431e-07" iyz="0" izz="9.0431e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.005267 -0.002776 -0.007218" rpy="-2.509468 -0.297077 2.436064"/><geometry><cylinder radius="0.008067" length="0.018712"/></geometry></visual>
    <collision><origin xyz="-0.005267 -0.002776 -0.007218" rpy="-2.509468 -0.297077 2.436064"/><geometry><cylinder radius="0.008067" length="0.018712"/></geometry></collision>
    <inertial><origin xyz="-0.005267 -0.002776 -0.007218"/><mass value="0.01000"/><inertia ixx="1.4006e-06" ixy="0" ixz="0" iyy="1.4006e-06" iyz="0" izz="1.4006e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.005806 0.003793 0.005334" rpy="-0.732522 0.609494 1.558958"/><geometry><box size="0.014732 0.014732 0.017498"/></geometry></visual>
    <collision><origin xyz="-0.005806 0.003793 0.005334" rpy="-0.732522 0.609494 1.558958"/><geometry><box size="0.014732 0.014732 0.017498"/></geometry></collision>
    <inertial><origin xyz="-0.005806 0.003793 0.005334"/><mass value="0.01000"/><inertia ixx="3.0618e-07" ixy="0" ixz="0" iyy="3.0618e-07" iyz="0" izz="3.0618e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.001118 0.005507 0.005255" rpy="0.734536 -0.401871 -2.532535"/><geometry><sphere radius="0.007694"/></geometry></visual>
    <collision><origin xyz="-0.001118 0.005507 0.005255" rpy="0.734536 -0.401871 -2.532535"/><geometry><sphere radius="0.007694"/></geometry></collision>
    <inertial><origin xyz="-0.001118 0.005507 0.005255"/><mass value="0.01000"/><inertia ixx="2.3680e-07" ixy="0" ixz="0" iyy="2.3680e-07" iyz="0" izz="2.3680e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.025804" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008769" length="0.051609"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025804" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008769" length="0.051609"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025804"/><mass value="0.01000"/><inertia ixx="1.0654e-05" ixy="0" ixz="0" iyy="1.0654e-05" iyz="0" izz="1.0654e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015843" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016135 0.016135 0.031686"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015843" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016135 0.016135 0.031686"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015843"/><mass value="0.01000"/><inertia ixx="1.0040e-06" ixy="0" ixz="0" iyy="1.0040e-06" iyz="0" izz="1.0040e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.027074" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008769" length="0.054148"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027074" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008769" length="0.054148"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027074"/><mass value="0.01000"/><inertia ixx="1.1728e-05" ixy="0" ixz="0" iyy="1.1728e-05" iyz="0" izz="1.1728e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011050" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016135 0.016135 0.022101"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011050" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016135 0.016135 0.022101"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011050"/><mass value="0.01000"/><inertia ixx="4.8844e-07" ixy="0" ixz="0" iyy="4.8844e-07" iyz="0" izz="4.8844e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.001191 0.002373 -0.002615" rpy="3.140183 0.792945 -1.107747"/><geometry><sphere radius="0.007454"/></geometry></visual>
    <collision><origin xyz="-0.001191 0.002373 -0.002615" rpy="3.140183 0.792945 -1.107747"/><geometry><sphere radius="0.007454"/></geometry></collision>
    <inertial><origin xyz="-0.001191 0.002373 -0.002615"/><mass value="0.00400"/><inertia ixx="8.8889e-08" ixy="0" ixz="0" iyy="8.8889e-08" iyz="0" izz="8.8889e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.097522 -0.052820 -0.072563" rpy="-2.286508 0.056607 2.928749"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.050314 -0.012688 0.015170" rpy="-0.243776 1.274532 -2.776735"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.77057" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.51027" upper="0.06529" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.052530" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.15536" upper="1.65886" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.89079" offset="0.26352"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.074097 0.056819 -0.003351" rpy="-1.371964 0.541584 -0.330327"/>
    <axis xyz="-0.320149 0.333443 -0.886747"/>
    <limit lower="-1.09855" upper="0.03616" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.076000 0.049711 0.046132" rpy="0.201567 -1.090260 -0.805734"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.057772 0.067394 0.003140" rpy="-1.471087 -0.255065 0.475509"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03727" upper="0.64892" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.030072" rpy="-2.774463 0.597914 2.648169"/>
    <axis xyz="0.727923 -0.620032 -0.292726"/>
    <limit lower="-0.70747" upper="0.12364" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.010533 -0.005551 -0.014435" rpy="2.799321 -1.215086 -1.357520"/>
    <axis xyz="0.009706 0.819880 -0.572453"/>
    <limit lower="-0.05019" upper="0.66483" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.011613 0.007585 0.010667" rpy="1.717089 0.007210 -1.970633"/>
    <axis xyz="-0.754844 -0.526517 0.391141"/>
    <limit lower="-0.13005" upper="0.50638" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.042187 0.077122 0.013644" rpy="-1.511405 -0.267097 0.631407"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.24759" upper="-0.01113" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.051609" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.59973" upper="-0.00999" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.031686" rpy="-1.657288 -0.566996 3.052294"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.025379 0.088250 0.017520" rpy="-1.523211 -0.269396 0.675945"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14690" upper="-0.03010" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.054148" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14604" upper="1.00491" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="-0.000000 0.000000 0.022101" rpy="2.404701 0.325186 -1.233653"/>
  </joint>
</robot>
