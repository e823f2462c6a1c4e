<?xml version="1.0"?>
<robot name="proc_row_9000532">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.026923" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019121" length="0.053845"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026923" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019121" length="0.053845"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026923"/><mass value="0.50000"/><inertia ixx="5.7986e-04" ixy="0" ixz="0" iyy="5.7986e-04" iyz="0" izz="5.7986e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.035088" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.080493 0.019288 0.070176"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035088" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.080493 0.019288 0.070176"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035088"/><mass value="0.30000"/><inertia ixx="1.9437e-04" ixy="0" ixz="0" iyy="1.9437e-04" iyz="0" izz="1.9437e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.018817" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008065" length="0.037633"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018817" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008065" length="0.037633"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018817"/><mass value="0.01000"/><inertia ixx="5.6650e-06" ixy="0" ixz="0" iyy="5.6650e-06" iyz="0" izz="5.6650e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.011148" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014840 0.014840 0.022296"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011148" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014840 0.014840 0.022296"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011148"/><mass value="0.01000"/><inertia ixx="4.9711e-07" ixy="0" ixz="0" iyy="4.9711e-07" iyz="0" izz="4.9711e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000598 -0.008492 -0.001942" rpy="1.799320 0.191588 0.114615"/><geometry><box size="0.013550 0.013550 0.017463"/></geometry></visual>
    <collision><origin xyz="0.000598 -0.008492 -0.001942" rpy="1.799320 0.191588 0.114615"/><geometry><box size="0.013550 0.013550 0.017463"/></geometry></collision>
    <inertial><origin xyz="0.000598 -0.008492 -0.001942"/><mass value="0.01000"/><inertia ixx="3.0494e-07" ixy="0" ixz="0" iyy="3.0494e-07" iyz="0" izz="3.0494e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.006466 -0.003415 0.018986" rpy="0.242304 -0.279270 1.924682"/><geometry><box size="0.014664 0.014664 0.040692"/></geometry></visual>
    <collision><origin xyz="0.006466 -0.003415 0.018986" rpy="0.242304 -0.279270 1.924682"/><geometry><box size="0.014664 0.014664 0.040692"/></geometry></collision>
    <inertial><origin xyz="0.006466 -0.003415 0.018986"/><mass value="0.01000"/><inertia ixx="1.6558e-06" ixy="0" ixz="0" iyy="1.6558e-06" iyz="0" izz="1.6558e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004620 -0.005809 0.013514" rpy="0.429598 -0.268725 1.197055"/><geometry><cylinder radius="0.006746" length="0.030837"/></geometry></visual>
    <collision><origin xyz="0.004620 -0.005809 0.013514" rpy="0.429598 -0.268725 1.197055"/><geometry><cylinder radius="0.006746" length="0.030837"/></geometry></collision>
    <inertial><origin xyz="0.004620 -0.005809 0.013514"/><mass value="0.01000"/><inertia ixx="3.8036e-06" ixy="0" ixz="0" iyy="3.8036e-06" iyz="0" izz="3.8036e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.006011 0.004412 -0.008540" rpy="-2.629690 -0.527529 -0.207132"/><geometry><box size="0.012318 0.012318 0.022675"/></geometry></visual>
    <collision><origin xyz="0.006011 0.004412 -0.008540" rpy="-2.629690 -0.527529 -0.207132"/><geometry><box size="0.012318 0.012318 0.022675"/></geometry></collision>
    <inertial><origin xyz="0.006011 0.004412 -0.008540"/><mass value="0.01000"/><inertia ixx="5.1415e-07" ixy="0" ixz="0" iyy="5.1415e-07" iyz="0" izz="5.1415e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.334404 -0.416159 2.782286"/>
    <axis xyz="0.856240 0.207943 -0.472878"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.002064 -0.023094 -0.006418" rpy="1.768392 -0.492554 -2.903349"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.033680 -0.028104 0.016700" rpy="-1.570796 -0.000000 2.567145"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87596" upper="-0.06401" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.037633" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.32742" upper="-0.07298" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.022296" rpy="-1.795604 -0.068591 0.212244"/>
    <axis xyz="0.975262 0.112272 -0.190418"/>
    <limit lower="0.08733" upper="1.44395" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-1.00173" offset="0.06423"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.002165 0.079508" rpy="-0.256732 -0.350222 -1.903753"/>
    <axis xyz="0.333119 -0.901691 -0.275654"/>
    <limit lower="-1.27732" upper="-0.06744" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.012932 -0.006831 0.037973" rpy="-0.052178 -0.172971 0.681335"/>
    <axis xyz="-0.351998 -0.897556 -0.265503"/>
    <limit lower="-1.25423" upper="-0.10840" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.86441" offset="-0.10010"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.009239 -0.011619 0.027029" rpy="-3.042738 -0.795418 0.959895"/>
    <axis xyz="-0.845584 0.177696 -0.503400"/>
    <limit lower="-1.19867" upper="0.08331" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.97694" offset="0.09920"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.012023 0.008823 -0.017081" rpy="-0.105707 -0.012051 -1.897863"/>
  </joint>
</robot>
