<?xml version="1.0"?>
<robot name="proc_row_9000422">
  <link name="palm">
    <visual><origin xyz="0.014315 0.029533 0.004912" rpy="1.401105 0.502383 2.607940"/><geometry><cylinder radius="0.039175" length="0.066369"/></geometry></visual>
    <collision><origin xyz="0.014315 0.029533 0.004912" rpy="1.401105 0.502383 2.607940"/><geometry><cylinder radius="0.039175" length="0.066369"/></geometry></collision>
    <inertial><origin xyz="0.014315 0.029533 0.004912"/><mass value="0.30000"/><inertia ixx="5.2859e-04" ixy="0" ixz="0" iyy="5.2859e-04" iyz="0" izz="5.2859e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009673"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009673"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.8712e-07" ixy="0" ixz="0" iyy="1.8712e-07" iyz="0" izz="1.8712e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.017264 -0.008270 -0.006696" rpy="1.929290 0.345257 1.250196"/><geometry><box size="0.019345 0.019345 0.040559"/></geometry></visual>
    <collision><origin xyz="0.017264 -0.008270 -0.006696" rpy="1.929290 0.345257 1.250196"/><geometry><box size="0.019345 0.019345 0.040559"/></geometry></collision>
    <inertial><origin xyz="0.017264 -0.008270 -0.006696"/><mass value="0.01000"/><inertia ixx="1.6451e-06" ixy="0" ixz="0" iyy="1.6451e-06" iyz="0" izz="1.6451e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.008915 0.016433 0.001090" rpy="-1.478182 0.890100 0.569123"/><geometry><cylinder radius="0.008899" length="0.037455"/></geometry></visual>
    <collision><origin xyz="-0.008915 0.016433 0.001090" rpy="-1.478182 0.890100 0.569123"/><geometry><cylinder radius="0.008899" length="0.037455"/></geometry></collision>
    <inertial><origin xyz="-0.008915 0.016433 0.001090"/><mass value="0.01000"/><inertia ixx="5.6115e-06" ixy="0" ixz="0" iyy="5.6115e-06" iyz="0" izz="5.6115e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.003942 -0.013914 -0.008455" rpy="-2.619640 0.949279 2.462578"/><geometry><box size="0.017587 0.017587 0.033504"/></geometry></visual>
    <collision><origin xyz="0.003942 -0.013914 -0.008455" rpy="-2.619640 0.949279 2.462578"/><geometry><box size="0.017587 0.017587 0.033504"/></geometry></collision>
    <inertial><origin xyz="0.003942 -0.013914 -0.008455"/><mass value="0.01000"/><inertia ixx="1.1225e-06" ixy="0" ixz="0" iyy="1.1225e-06" iyz="0" izz="1.1225e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015325" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008090" length="0.030650"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015325" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008090" length="0.030650"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015325"/><mass value="0.01000"/><inertia ixx="3.7576e-06" ixy="0" ixz="0" iyy="3.7576e-06" iyz="0" izz="3.7576e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.011030" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014773 0.014773 0.022060"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011030" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014773 0.014773 0.022060"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011030"/><mass value="0.01000"/><inertia ixx="4.8667e-07" ixy="0" ixz="0" iyy="4.8667e-07" iyz="0" izz="4.8667e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.007687" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013366 0.013366 0.015374"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007687" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013366 0.013366 0.015374"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007687"/><mass value="0.01000"/><inertia ixx="2.3637e-07" ixy="0" ixz="0" iyy="2.3637e-07" iyz="0" izz="2.3637e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017206" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017587 0.017587 0.034411"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017206" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017587 0.017587 0.034411"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017206"/><mass value="0.01000"/><inertia ixx="1.1841e-06" ixy="0" ixz="0" iyy="1.1841e-06" iyz="0" izz="1.1841e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000706 0.013634 -0.008681" rpy="2.141291 -0.113632 3.120711"/><geometry><box size="0.016180 0.016180 0.032356"/></geometry></visual>
    <collision><origin xyz="-0.000706 0.013634 -0.008681" rpy="2.141291 -0.113632 3.120711"/><geometry><box size="0.016180 0.016180 0.032356"/></geometry></collision>
    <inertial><origin xyz="-0.000706 0.013634 -0.008681"/><mass value="0.01000"/><inertia ixx="1.0469e-06" ixy="0" ixz="0" iyy="1.0469e-06" iyz="0" izz="1.0469e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009699" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014773 0.014773 0.019398"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009699" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014773 0.014773 0.019398"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009699"/><mass value="0.01000"/><inertia ixx="3.7629e-07" ixy="0" ixz="0" iyy="3.7629e-07" iyz="0" izz="3.7629e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.063280 -0.003321 -0.026414" rpy="-0.812828 -1.365552 -2.790696"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.24572" upper="1.24572" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-2.251374 -1.018441 0.970161"/>
    <axis xyz="-0.296539 -0.893042 0.338438"/>
    <limit lower="-1.23943" upper="0.02619" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.034528 -0.016540 -0.013391" rpy="-1.984025 0.695198 2.372465"/>
    <axis xyz="-0.530135 -0.339144 0.777135"/>
    <limit lower="-1.71889" upper="-0.08873" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.20902" offset="-0.17039"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.017830 0.032867 0.002180" rpy="-1.478182 0.890100 0.569123"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.048954 0.060101 0.017285" rpy="0.843447 -1.532227 1.204512"/>
    <axis xyz="0.453117 -0.365681 0.812996"/>
    <limit lower="-0.56611" upper="0.03389" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.007884 -0.027828 -0.016911" rpy="-2.619640 0.949279 2.462578"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66289" upper="0.00386" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.030650" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.64570" upper="0.19812" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.022060" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68415" upper="0.10981" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.015374" rpy="-2.567097 0.840323 0.901532"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.018549 0.077060 0.003929" rpy="1.458180 0.516898 2.724826"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15184" upper="0.80187" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.034411" rpy="2.137765 0.043662 3.034600"/>
    <axis xyz="-0.993334 0.020746 0.113388"/>
    <limit lower="-0.15779" upper="0.83103" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.001412 0.027268 -0.017361" rpy="2.141291 -0.113632 3.120711"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06633" upper="-0.12663" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-0.84920" offset="-0.31062"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.019398" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
