<?xml version="1.0"?>
<robot name="proc_circle_9000032">
  <link name="palm">
    <visual><origin xyz="0.005246 -0.017134 -0.004619" rpy="-1.827383 -0.181404 -2.797166"/><geometry><cylinder radius="0.058836" length="0.037009"/></geometry></visual>
    <collision><origin xyz="0.005246 -0.017134 -0.004619" rpy="-1.827383 -0.181404 -2.797166"/><geometry><cylinder radius="0.058836" length="0.037009"/></geometry></collision>
    <inertial><origin xyz="0.005246 -0.017134 -0.004619"/><mass value="0.30000"/><inertia ixx="4.1540e-04" ixy="0" ixz="0" iyy="4.1540e-04" iyz="0" izz="4.1540e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.015921 0.001786 0.012615" rpy="-0.854629 0.341311 -1.175641"/><geometry><cylinder radius="0.008680" length="0.040783"/></geometry></visual>
    <collision><origin xyz="0.015921 0.001786 0.012615" rpy="-0.854629 0.341311 -1.175641"/><geometry><cylinder radius="0.008680" length="0.040783"/></geometry></collision>
    <inertial><origin xyz="0.015921 0.001786 0.012615"/><mass value="0.01000"/><inertia ixx="6.6529e-06" ixy="0" ixz="0" iyy="6.6529e-06" iyz="0" izz="6.6529e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012481" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007986" length="0.024962"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012481" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007986" length="0.024962"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012481"/><mass value="0.01000"/><inertia ixx="2.4924e-06" ixy="0" ixz="0" iyy="2.4924e-06" iyz="0" izz="2.4924e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.000910" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014582 0.014582 0.001821"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000910" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014582 0.014582 0.001821"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000910"/><mass value="0.01000"/><inertia ixx="2.1265e-07" ixy="0" ixz="0" iyy="2.1265e-07" iyz="0" izz="2.1265e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.010150 0.022221 -0.005197" rpy="-1.956174 -0.984187 -0.102686"/><geometry><box size="0.017360 0.017360 0.049952"/></geometry></visual>
    <collision><origin xyz="0.010150 0.022221 -0.005197" rpy="-1.956174 -0.984187 -0.102686"/><geometry><box size="0.017360 0.017360 0.049952"/></geometry></collision>
    <inertial><origin xyz="0.010150 0.022221 -0.005197"/><mass value="0.01000"/><inertia ixx="2.4952e-06" ixy="0" ixz="0" iyy="2.4952e-06" iyz="0" izz="2.4952e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.004485 0.000556 -0.006482" rpy="-2.730281 0.462454 0.650850"/><geometry><cylinder radius="0.007986" length="0.015804"/></geometry></visual>
    <collision><origin xyz="-0.004485 0.000556 -0.006482" rpy="-2.730281 0.462454 0.650850"/><geometry><cylinder radius="0.007986" length="0.015804"/></geometry></collision>
    <inertial><origin xyz="-0.004485 0.000556 -0.006482"/><mass value="0.01000"/><inertia ixx="9.9908e-07" ixy="0" ixz="0" iyy="9.9908e-07" iyz="0" izz="9.9908e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018392" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017360 0.017360 0.036784"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018392" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017360 0.017360 0.036784"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018392"/><mass value="0.01000"/><inertia ixx="1.3531e-06" ixy="0" ixz="0" iyy="1.3531e-06" iyz="0" izz="1.3531e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013385" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015971 0.015971 0.026771"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013385" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015971 0.015971 0.026771"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013385"/><mass value="0.01000"/><inertia ixx="7.1668e-07" ixy="0" ixz="0" iyy="7.1668e-07" iyz="0" izz="7.1668e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.012009" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014582 0.014582 0.024017"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.012009" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014582 0.014582 0.024017"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.012009"/><mass value="0.01000"/><inertia ixx="5.7683e-07" ixy="0" ixz="0" iyy="5.7683e-07" iyz="0" izz="5.7683e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.016562" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017360 0.017360 0.033123"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016562" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017360 0.017360 0.033123"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016562"/><mass value="0.01000"/><inertia ixx="1.0971e-06" ixy="0" ixz="0" iyy="1.0971e-06" iyz="0" izz="1.0971e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.015001" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007986" length="0.030001"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015001" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007986" length="0.030001"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015001"/><mass value="0.01000"/><inertia ixx="3.6002e-06" ixy="0" ixz="0" iyy="3.6002e-06" iyz="0" izz="3.6002e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.002552 0.003501 -0.004371" rpy="-2.873584 -0.742824 0.555242"/><geometry><box size="0.014582 0.014582 0.012309"/></geometry></visual>
    <collision><origin xyz="0.002552 0.003501 -0.004371" rpy="-2.873584 -0.742824 0.555242"/><geometry><box size="0.014582 0.014582 0.012309"/></geometry></collision>
    <inertial><origin xyz="0.002552 0.003501 -0.004371"/><mass value="0.01000"/><inertia ixx="2.1265e-07" ixy="0" ixz="0" iyy="2.1265e-07" iyz="0" izz="2.1265e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.010954 -0.041763 -0.048578" rpy="-1.473045 0.580041 -2.193032"/>
    <axis xyz="-0.362746 0.869699 0.334723"/>
    <limit lower="-0.92307" upper="0.17606" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.031843 0.003571 0.025229" rpy="-0.854629 0.341311 -1.175641"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05947" upper="0.01143" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.024962" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.14544" upper="1.16693" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.048712 -0.027719 -0.032906" rpy="3.125291 1.149315 -0.039186"/>
    <axis xyz="-0.550624 0.056741 -0.832822"/>
    <limit lower="-1.37450" upper="0.30625" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.020301 0.044442 -0.010394" rpy="1.590795 -0.522456 -1.007381"/>
    <axis xyz="0.712003 0.542223 -0.446146"/>
    <limit lower="-0.32518" upper="0.79147" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.60488" offset="-0.08994"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.008970 0.001111 -0.012964" rpy="-1.763995 0.939007 -2.917777"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.040850 -0.045134 0.022764" rpy="1.768625 0.602613 0.475415"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72612" upper="0.24634" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.036784" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.07923" upper="0.66995" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.026771" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.15646" upper="0.89941" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.024017" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.019865 -0.060756 0.011752" rpy="1.944336 -0.938451 -0.062378"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84408" upper="0.32831" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.033123" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04489" upper="0.39716" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.14471" offset="-0.02866"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.030001" rpy="2.466306 -0.427555 0.812306"/>
    <axis xyz="-0.625910 -0.388278 -0.676371"/>
    <limit lower="-0.48862" upper="0.32690" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.61031" offset="0.07653"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.005104 0.007002 -0.008743" rpy="2.689702 -0.588197 -0.787380"/>
  </joint>
</robot>
