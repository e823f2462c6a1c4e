<?xml version="1.0"?>
<robot name="proc_row_9000535">
  <link name="post">
    <visual><origin xyz="-0.006344 0.009191 0.042837" rpy="0.066503 -0.246389 -1.233179"/><geometry><cylinder radius="0.014999" length="0.088538"/></geometry></visual>
    <collision><origin xyz="-0.006344 0.009191 0.042837" rpy="0.066503 -0.246389 -1.233179"/><geometry><cylinder radius="0.014999" length="0.088538"/></geometry></collision>
    <inertial><origin xyz="-0.006344 0.009191 0.042837"/><mass value="0.50000"/><inertia ixx="1.5678e-03" ixy="0" ixz="0" iyy="1.5678e-03" iyz="0" izz="1.5678e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.042210" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.037714" length="0.084421"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042210" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.037714" length="0.084421"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042210"/><mass value="0.30000"/><inertia ixx="8.5522e-04" ixy="0" ixz="0" iyy="8.5522e-04" iyz="0" izz="8.5522e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.005847 0.000049 -0.003848" rpy="3.054689 -0.986228 0.112457"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.005847 0.000049 -0.003848" rpy="3.054689 -0.986228 0.112457"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.005847 0.000049 -0.003848"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.911753 0.185419 2.479965"/><geometry><sphere radius="0.008149"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.911753 0.185419 2.479965"/><geometry><sphere radius="0.008149"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3282e-07" ixy="0" ixz="0" iyy="1.3282e-07" iyz="0" izz="1.3282e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021006" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008149" length="0.042012"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021006" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008149" length="0.042012"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021006"/><mass value="0.01000"/><inertia ixx="7.0600e-06" ixy="0" ixz="0" iyy="7.0600e-06" iyz="0" izz="7.0600e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.010079" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014995 0.014995 0.020158"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010079" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014995 0.014995 0.020158"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010079"/><mass value="0.01000"/><inertia ixx="4.0634e-07" ixy="0" ixz="0" iyy="4.0634e-07" iyz="0" izz="4.0634e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007487" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007487"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007487" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007487"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007487"/><mass value="0.01000"/><inertia ixx="2.2424e-07" ixy="0" ixz="0" iyy="2.2424e-07" iyz="0" izz="2.2424e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007409"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007409"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0977e-07" ixy="0" ixz="0" iyy="1.0977e-07" iyz="0" izz="1.0977e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.013423" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014817 0.014817 0.026846"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013423" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014817 0.014817 0.026846"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013423"/><mass value="0.01000"/><inertia ixx="7.2073e-07" ixy="0" ixz="0" iyy="7.2073e-07" iyz="0" izz="7.2073e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.004106 0.002297 0.007745" rpy="-0.515345 0.188736 1.380554"/><geometry><box size="0.013632 0.013632 0.018123"/></geometry></visual>
    <collision><origin xyz="-0.004106 0.002297 0.007745" rpy="-0.515345 0.188736 1.380554"/><geometry><box size="0.013632 0.013632 0.018123"/></geometry></collision>
    <inertial><origin xyz="-0.004106 0.002297 0.007745"/><mass value="0.01000"/><inertia ixx="3.2846e-07" ixy="0" ixz="0" iyy="3.2846e-07" iyz="0" izz="3.2846e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.006939" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006223" length="0.013878"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006939" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006223" length="0.013878"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006939"/><mass value="0.01000"/><inertia ixx="7.7034e-07" ixy="0" ixz="0" iyy="7.7034e-07" iyz="0" izz="7.7034e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.001832" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005630"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.001832" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005630"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.001832"/><mass value="0.01000"/><inertia ixx="1.2681e-07" ixy="0" ixz="0" iyy="1.2681e-07" iyz="0" izz="1.2681e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.029399 0.000513 -0.036797" rpy="1.637300 -0.246389 -1.233179"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.037714 0.025326" rpy="1.618749 0.039883 0.989880"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.095355 -0.003283 0.027592" rpy="-1.217481 -1.087412 -3.045725"/>
    <axis xyz="0.068365 0.370580 0.926281"/>
    <limit lower="-1.28906" upper="1.28906" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.911753 0.185419 2.479965"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77861" upper="-0.04651" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.042012" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11740" upper="0.89471" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.020158" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78796" upper="0.16202" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.014975" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.038111 0.068074 0.020004" rpy="-1.639773 -0.987154 0.090967"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.41992" upper="0.41992" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81287" upper="-0.08837" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.026846" rpy="0.288338 0.470210 -1.360909"/>
    <axis xyz="0.185739 0.964521 -0.187618"/>
    <limit lower="-0.03890" upper="0.73595" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.008211 0.004594 0.015490" rpy="-0.515345 0.188736 1.380554"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03478" upper="0.62468" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.013878" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.58789" upper="0.01211" effort="2" velocity="4"/>
  </joint>
</robot>
