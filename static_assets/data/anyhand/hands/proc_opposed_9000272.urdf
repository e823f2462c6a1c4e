<?xml version="1.0"?>
<robot name="proc_opposed_9000272">
  <link name="palm">
    <visual><origin xyz="-0.012888 0.003289 0.010243" rpy="0.548099 0.774403 -2.673729"/><geometry><box size="0.085802 0.071190 0.033576"/></geometry></visual>
    <collision><origin xyz="-0.012888 0.003289 0.010243" rpy="0.548099 0.774403 -2.673729"/><geometry><box size="0.085802 0.071190 0.033576"/></geometry></collision>
    <inertial><origin xyz="-0.012888 0.003289 0.010243"/><mass value="0.30000"/><inertia ixx="2.2086e-04" ixy="0" ixz="0" iyy="2.2086e-04" iyz="0" izz="2.2086e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.001834 0.002973 0.006066" rpy="-0.515040 0.092186 0.714081"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.001834 0.002973 0.006066" rpy="-0.515040 0.092186 0.714081"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.001834 0.002973 0.006066"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007654"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007654"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1717e-07" ixy="0" ixz="0" iyy="1.1717e-07" iyz="0" izz="1.1717e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.021292 0.009708 -0.014388" rpy="-3.128053 1.019456 -0.411896"/><geometry><cylinder radius="0.007654" length="0.054941"/></geometry></visual>
    <collision><origin xyz="-0.021292 0.009708 -0.014388" rpy="-3.128053 1.019456 -0.411896"/><geometry><cylinder radius="0.007654" length="0.054941"/></geometry></collision>
    <inertial><origin xyz="-0.021292 0.009708 -0.014388"/><mass value="0.01000"/><inertia ixx="1.2074e-05" ixy="0" ixz="0" iyy="1.2074e-05" iyz="0" izz="1.2074e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.023831" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007042" length="0.047663"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023831" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007042" length="0.047663"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023831"/><mass value="0.01000"/><inertia ixx="9.0869e-06" ixy="0" ixz="0" iyy="9.0869e-06" iyz="0" izz="9.0869e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1717e-07" ixy="0" ixz="0" iyy="1.1717e-07" iyz="0" izz="1.1717e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.013480" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015308 0.015308 0.026961"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013480" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015308 0.015308 0.026961"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013480"/><mass value="0.01000"/><inertia ixx="7.2688e-07" ixy="0" ixz="0" iyy="7.2688e-07" iyz="0" izz="7.2688e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012563" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014084 0.014084 0.025126"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012563" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014084 0.014084 0.025126"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012563"/><mass value="0.01000"/><inertia ixx="6.3133e-07" ixy="0" ixz="0" iyy="6.3133e-07" iyz="0" izz="6.3133e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.005801 -0.008476 -0.005457" rpy="-2.688435 1.021783 2.689703"/><geometry><box size="0.012859 0.012859 0.023261"/></geometry></visual>
    <collision><origin xyz="0.005801 -0.008476 -0.005457" rpy="-2.688435 1.021783 2.689703"/><geometry><box size="0.012859 0.012859 0.023261"/></geometry></collision>
    <inertial><origin xyz="0.005801 -0.008476 -0.005457"/><mass value="0.01000"/><inertia ixx="5.4109e-07" ixy="0" ixz="0" iyy="5.4109e-07" iyz="0" izz="5.4109e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1717e-07" ixy="0" ixz="0" iyy="1.1717e-07" iyz="0" izz="1.1717e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.005640 -0.029062 -0.000884" rpy="-1.607191 -0.608353 2.970706"/><geometry><cylinder radius="0.007654" length="0.059235"/></geometry></visual>
    <collision><origin xyz="-0.005640 -0.029062 -0.000884" rpy="-1.607191 -0.608353 2.970706"/><geometry><cylinder radius="0.007654" length="0.059235"/></geometry></collision>
    <inertial><origin xyz="-0.005640 -0.029062 -0.000884"/><mass value="0.01000"/><inertia ixx="1.4035e-05" ixy="0" ixz="0" iyy="1.4035e-05" iyz="0" izz="1.4035e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.004690 -0.008492 0.002584" rpy="1.229408 0.693778 -0.727987"/><geometry><cylinder radius="0.007042" length="0.020078"/></geometry></visual>
    <collision><origin xyz="-0.004690 -0.008492 0.002584" rpy="1.229408 0.693778 -0.727987"/><geometry><cylinder radius="0.007042" length="0.020078"/></geometry></collision>
    <inertial><origin xyz="-0.004690 -0.008492 0.002584"/><mass value="0.01000"/><inertia ixx="1.6125e-06" ixy="0" ixz="0" iyy="1.6125e-06" iyz="0" izz="1.6125e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="2.799993 0.104185 -2.065798"/><geometry><sphere radius="0.007654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="2.799993 0.104185 -2.065798"/><geometry><sphere radius="0.007654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1717e-07" ixy="0" ixz="0" iyy="1.1717e-07" iyz="0" izz="1.1717e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.015893 0.018881 0.011519" rpy="1.130575 -0.122773 2.499527"/><geometry><cylinder radius="0.007654" length="0.054470"/></geometry></visual>
    <collision><origin xyz="0.015893 0.018881 0.011519" rpy="1.130575 -0.122773 2.499527"/><geometry><cylinder radius="0.007654" length="0.054470"/></geometry></collision>
    <inertial><origin xyz="0.015893 0.018881 0.011519"/><mass value="0.01000"/><inertia ixx="1.1868e-05" ixy="0" ixz="0" iyy="1.1868e-05" iyz="0" izz="1.1868e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017051" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014084 0.014084 0.034101"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017051" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014084 0.014084 0.034101"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017051"/><mass value="0.01000"/><inertia ixx="1.1629e-06" ixy="0" ixz="0" iyy="1.1629e-06" iyz="0" izz="1.1629e-06"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1717e-07" ixy="0" ixz="0" iyy="1.1717e-07" iyz="0" izz="1.1717e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.033765" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015308 0.015308 0.067530"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.033765" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015308 0.015308 0.067530"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.033765"/><mass value="0.01000"/><inertia ixx="4.5603e-06" ixy="0" ixz="0" iyy="4.5603e-06" iyz="0" izz="4.5603e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.018600 -0.003928 -0.000276" rpy="-1.636626 1.348648 1.714686"/><geometry><box size="0.014084 0.014084 0.038024"/></geometry></visual>
    <collision><origin xyz="-0.018600 -0.003928 -0.000276" rpy="-1.636626 1.348648 1.714686"/><geometry><box size="0.014084 0.014084 0.038024"/></geometry></collision>
    <inertial><origin xyz="-0.018600 -0.003928 -0.000276"/><mass value="0.01000"/><inertia ixx="1.4458e-06" ixy="0" ixz="0" iyy="1.4458e-06" iyz="0" izz="1.4458e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.066621 0.573921 2.422066"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.025567 -0.014351 -0.050584" rpy="2.861619 -0.512638 -0.804660"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.27215" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.548041 0.886853 -0.707948"/>
    <axis xyz="0.480018 -0.209714 -0.851823"/>
    <limit lower="-0.33905" upper="1.07929" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.042584 0.019416 -0.028777" rpy="-3.128053 1.019456 -0.411896"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.57144" upper="0.22582" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.19665" offset="-0.22990"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.047663" rpy="1.459086 -0.567637 1.764959"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.006687 -0.033973 -0.035258" rpy="3.025546 -0.512638 -0.804660"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.27215" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72234" upper="0.17181" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.026961" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00793" upper="0.76353" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.75094" offset="0.17109"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.025126" rpy="-2.142801 -0.522194 2.143199"/>
    <axis xyz="-0.469465 0.227873 -0.853040"/>
    <limit lower="-0.22948" upper="0.88515" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.13475" offset="0.01548"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.011602 -0.016952 -0.010914" rpy="-2.826241 -1.195861 -2.865563"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.012194 -0.053594 -0.019932" rpy="2.803934 -0.512638 -0.804660"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.27215" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.601216 0.191606 -2.538724"/>
    <axis xyz="0.808638 -0.139546 -0.571516"/>
    <limit lower="-1.07929" upper="0.33905" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.011280 -0.058124 -0.001769" rpy="-2.994514 0.211136 2.444248"/>
    <axis xyz="0.573948 -0.511559 -0.639446"/>
    <limit lower="-0.17550" upper="1.45364" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.009379 -0.016983 0.005168" rpy="-2.276850 0.190057 2.485840"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.010463 0.016875 -0.054992" rpy="0.221920 -0.521955 -2.068971"/>
    <axis xyz="-0.248237 0.245360 -0.937111"/>
    <limit lower="-0.27215" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.699818 0.546446 1.121032"/>
    <axis xyz="0.794832 -0.594344 -0.122465"/>
    <limit lower="-1.07929" upper="0.33905" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.031786 0.037762 0.023037" rpy="1.130575 -0.122773 2.499527"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05741" upper="1.17857" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f4_spread"/>
    <origin xyz="0.048224 -0.022369 -0.024340" rpy="-3.121040 0.512638 2.336933"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.27215" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.44537" upper="1.09060" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 -0.000000 0.067530" rpy="-1.640839 1.362193 1.723950"/>
    <axis xyz="0.031593 -0.218049 0.975426"/>
    <limit lower="-1.07202" upper="0.56015" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.99753" offset="0.06588"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="-0.037200 -0.007855 -0.000551" rpy="2.568846 -0.468260 0.558421"/>
  </joint>
</robot>
