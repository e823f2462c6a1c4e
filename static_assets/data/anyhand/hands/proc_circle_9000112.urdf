<?xml version="1.0"?>
<robot name="proc_circle_9000112">
  <link name="post">
    <visual><origin xyz="-0.001481 0.044146 0.002460" rpy="1.125734 -1.441286 -2.666243"/><geometry><cylinder radius="0.014176" length="0.088478"/></geometry></visual>
    <collision><origin xyz="-0.001481 0.044146 0.002460" rpy="1.125734 -1.441286 -2.666243"/><geometry><cylinder radius="0.014176" length="0.088478"/></geometry></collision>
    <inertial><origin xyz="-0.001481 0.044146 0.002460"/><mass value="0.50000"/><inertia ixx="1.5657e-03" ixy="0" ixz="0" iyy="1.5657e-03" iyz="0" izz="1.5657e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.007465 0.006342 0.010692" rpy="0.145882 0.729870 0.921155"/><geometry><box size="0.100629 0.100629 0.029002"/></geometry></visual>
    <collision><origin xyz="0.007465 0.006342 0.010692" rpy="0.145882 0.729870 0.921155"/><geometry><box size="0.100629 0.100629 0.029002"/></geometry></collision>
    <inertial><origin xyz="0.007465 0.006342 0.010692"/><mass value="0.30000"/><inertia ixx="3.0379e-04" ixy="0" ixz="0" iyy="3.0379e-04" iyz="0" izz="3.0379e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007288"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007288"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0622e-07" ixy="0" ixz="0" iyy="1.0622e-07" iyz="0" izz="1.0622e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.018109 -0.018351 -0.003846" rpy="-1.889821 1.081060 2.079219"/><geometry><cylinder radius="0.007288" length="0.052133"/></geometry></visual>
    <collision><origin xyz="-0.018109 -0.018351 -0.003846" rpy="-1.889821 1.081060 2.079219"/><geometry><cylinder radius="0.007288" length="0.052133"/></geometry></collision>
    <inertial><origin xyz="-0.018109 -0.018351 -0.003846"/><mass value="0.01000"/><inertia ixx="1.0872e-05" ixy="0" ixz="0" iyy="1.0872e-05" iyz="0" izz="1.0872e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012313" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006705" length="0.024626"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012313" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006705" length="0.024626"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012313"/><mass value="0.01000"/><inertia ixx="2.4258e-06" ixy="0" ixz="0" iyy="2.4258e-06" iyz="0" izz="2.4258e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.012259" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006122" length="0.024518"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012259" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006122" length="0.024518"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012259"/><mass value="0.01000"/><inertia ixx="2.4045e-06" ixy="0" ixz="0" iyy="2.4045e-06" iyz="0" izz="2.4045e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007288"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007288"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0622e-07" ixy="0" ixz="0" iyy="1.0622e-07" iyz="0" izz="1.0622e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.021212" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007288" length="0.042424"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021212" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007288" length="0.042424"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021212"/><mass value="0.01000"/><inertia ixx="7.1993e-06" ixy="0" ixz="0" iyy="7.1993e-06" iyz="0" izz="7.1993e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.015370" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013409 0.013409 0.030741"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015370" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013409 0.013409 0.030741"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015370"/><mass value="0.01000"/><inertia ixx="9.4499e-07" ixy="0" ixz="0" iyy="9.4499e-07" iyz="0" izz="9.4499e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.011066" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006122" length="0.022132"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011066" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006122" length="0.022132"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011066"/><mass value="0.01000"/><inertia ixx="1.9593e-06" ixy="0" ixz="0" iyy="1.9593e-06" iyz="0" izz="1.9593e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007288"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007288"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0622e-07" ixy="0" ixz="0" iyy="1.0622e-07" iyz="0" izz="1.0622e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.003451 0.018463 0.008729" rpy="-1.061496 -0.526882 -0.088986"/><geometry><box size="0.014575 0.014575 0.041423"/></geometry></visual>
    <collision><origin xyz="-0.003451 0.018463 0.008729" rpy="-1.061496 -0.526882 -0.088986"/><geometry><box size="0.014575 0.014575 0.041423"/></geometry></collision>
    <inertial><origin xyz="-0.003451 0.018463 0.008729"/><mass value="0.01000"/><inertia ixx="1.7159e-06" ixy="0" ixz="0" iyy="1.7159e-06" iyz="0" izz="1.7159e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.009930 -0.015990 -0.003750" rpy="-2.234879 -1.248248 -3.058755"/><geometry><box size="0.013409 0.013409 0.038384"/></geometry></visual>
    <collision><origin xyz="-0.009930 -0.015990 -0.003750" rpy="-2.234879 -1.248248 -3.058755"/><geometry><box size="0.013409 0.013409 0.038384"/></geometry></collision>
    <inertial><origin xyz="-0.009930 -0.015990 -0.003750"/><mass value="0.01000"/><inertia ixx="1.4733e-06" ixy="0" ixz="0" iyy="1.4733e-06" iyz="0" izz="1.4733e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.012150" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.012150"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012150" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.012150"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012150"/><mass value="0.01000"/><inertia ixx="5.9054e-07" ixy="0" ixz="0" iyy="5.9054e-07" iyz="0" izz="5.9054e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007288"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007288"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0622e-07" ixy="0" ixz="0" iyy="1.0622e-07" iyz="0" izz="1.0622e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.013265 0.010096 0.023433" rpy="-0.250189 -0.571596 -0.209262"/><geometry><box size="0.014575 0.014575 0.057515"/></geometry></visual>
    <collision><origin xyz="-0.013265 0.010096 0.023433" rpy="-0.250189 -0.571596 -0.209262"/><geometry><box size="0.014575 0.014575 0.057515"/></geometry></collision>
    <inertial><origin xyz="-0.013265 0.010096 0.023433"/><mass value="0.01000"/><inertia ixx="3.3080e-06" ixy="0" ixz="0" iyy="3.3080e-06" iyz="0" izz="3.3080e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.009619" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006705" length="0.019237"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.009619" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006705" length="0.019237"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.009619"/><mass value="0.01000"/><inertia ixx="1.4803e-06" ixy="0" ixz="0" iyy="1.4803e-06" iyz="0" izz="1.4803e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.007886" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006122" length="0.015772"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007886" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006122" length="0.015772"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007886"/><mass value="0.01000"/><inertia ixx="9.9500e-07" ixy="0" ixz="0" iyy="9.9500e-07" iyz="0" izz="9.9500e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003097" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006195"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003097" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006195"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003097"/><mass value="0.00400"/><inertia ixx="6.1396e-08" ixy="0" ixz="0" iyy="6.1396e-08" iyz="0" izz="6.1396e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000067 -0.001996 -0.000111" rpy="-1.663134 -0.697016 -2.305601"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.051358 0.004566 0.013363" rpy="-0.565026 -0.574225 -1.650589"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.25091" upper="0.25091" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.777372 0.768008 1.894784"/>
    <axis xyz="-0.228987 0.410895 -0.882457"/>
    <limit lower="-0.15207" upper="1.31343" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.036217 -0.036702 -0.007691" rpy="-1.889821 1.081060 2.079219"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08121" upper="0.81037" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.024626" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05229" upper="0.92867" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.024518" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.026692 0.045675 0.006200" rpy="-0.967058 0.325447 -0.489315"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.21111" upper="0.21111" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40834" upper="0.98367" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.042424" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.90457" upper="-0.02404" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.030741" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.94850" upper="0.08409" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.022132" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.010637 0.035382 0.038368" rpy="0.156569 0.665659 1.245484"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.29736" upper="0.29736" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.129164 0.167389 0.509142"/>
    <axis xyz="0.860959 -0.076816 0.502841"/>
    <limit lower="-0.26920" upper="0.83872" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.006901 0.036925 0.017457" rpy="-0.929722 -0.225205 -2.192875"/>
    <axis xyz="0.315898 0.026228 -0.948431"/>
    <limit lower="-1.21020" upper="0.19043" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.019859 -0.031980 -0.007499" rpy="-2.234879 -1.248248 -3.058755"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.26473" upper="-0.07705" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.024301" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.021399 -0.015570 0.046225" rpy="0.301022 -0.488444 2.893829"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.48917" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.406803 0.479420 0.383866"/>
    <axis xyz="-0.822691 0.174716 -0.540975"/>
    <limit lower="-1.02993" upper="0.18796" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.026530 0.020192 0.046867" rpy="-0.250189 -0.571596 -0.209262"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.99089" upper="0.12117" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 -0.000000 0.019237" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.29806" upper="0.05529" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.015772" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
