<?xml version="1.0"?>
<robot name="proc_row_9000125">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.105261" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017710" length="0.210521"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.105261" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017710" length="0.210521"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.105261"/><mass value="0.50000"/><inertia ixx="8.8638e-03" ixy="0" ixz="0" iyy="8.8638e-03" iyz="0" izz="8.8638e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.013930 0.019667 0.035926" rpy="-0.567331 -0.175063 -0.883076"/><geometry><box size="0.079224 0.025015 0.086522"/></geometry></visual>
    <collision><origin xyz="0.013930 0.019667 0.035926" rpy="-0.567331 -0.175063 -0.883076"/><geometry><box size="0.079224 0.025015 0.086522"/></geometry></collision>
    <inertial><origin xyz="0.013930 0.019667 0.035926"/><mass value="0.30000"/><inertia ixx="2.2458e-04" ixy="0" ixz="0" iyy="2.2458e-04" iyz="0" izz="2.2458e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.022356" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021734 0.021734 0.044712"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022356" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021734 0.021734 0.044712"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022356"/><mass value="0.01000"/><inertia ixx="1.9991e-06" ixy="0" ixz="0" iyy="1.9991e-06" iyz="0" izz="1.9991e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015961" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019995 0.019995 0.031921"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015961" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019995 0.019995 0.031921"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015961"/><mass value="0.01000"/><inertia ixx="1.0190e-06" ixy="0" ixz="0" iyy="1.0190e-06" iyz="0" izz="1.0190e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004618" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009237"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004618" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009237"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004618"/><mass value="0.00400"/><inertia ixx="1.3651e-07" ixy="0" ixz="0" iyy="1.3651e-07" iyz="0" izz="1.3651e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009879"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009879"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9519e-07" ixy="0" ixz="0" iyy="1.9519e-07" iyz="0" izz="1.9519e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.051364" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019758 0.019758 0.102729"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051364" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019758 0.019758 0.102729"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051364"/><mass value="0.01000"/><inertia ixx="1.0553e-05" ixy="0" ixz="0" iyy="1.0553e-05" iyz="0" izz="1.0553e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.290630 -0.660823 -1.168222"/><geometry><sphere radius="0.009879"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.290630 -0.660823 -1.168222"/><geometry><sphere radius="0.009879"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9519e-07" ixy="0" ixz="0" iyy="1.9519e-07" iyz="0" izz="1.9519e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.052363" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009879" length="0.104726"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052363" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009879" length="0.104726"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052363"/><mass value="0.01000"/><inertia ixx="4.3870e-05" ixy="0" ixz="0" iyy="4.3870e-05" iyz="0" izz="4.3870e-05"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.207707 -0.729233 2.562850"/><geometry><sphere radius="0.009879"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.207707 -0.729233 2.562850"/><geometry><sphere radius="0.009879"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9519e-07" ixy="0" ixz="0" iyy="1.9519e-07" iyz="0" izz="1.9519e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.015250" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009879" length="0.030499"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015250" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009879" length="0.030499"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015250"/><mass value="0.01000"/><inertia ixx="3.7208e-06" ixy="0" ixz="0" iyy="3.7208e-06" iyz="0" izz="3.7208e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000674 0.002822 -0.012708" rpy="3.042256 -0.201639 2.266889"/><geometry><box size="0.018177 0.018177 0.026069"/></geometry></visual>
    <collision><origin xyz="-0.000674 0.002822 -0.012708" rpy="3.042256 -0.201639 2.266889"/><geometry><box size="0.018177 0.018177 0.026069"/></geometry></collision>
    <inertial><origin xyz="-0.000674 0.002822 -0.012708"/><mass value="0.01000"/><inertia ixx="6.7962e-07" ixy="0" ixz="0" iyy="6.7962e-07" iyz="0" izz="6.7962e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.001056 0.006458 0.000949" rpy="-1.282846 1.041058 0.412308"/><geometry><cylinder radius="0.008298" length="0.013224"/></geometry></visual>
    <collision><origin xyz="-0.001056 0.006458 0.000949" rpy="-1.282846 1.041058 0.412308"/><geometry><cylinder radius="0.008298" length="0.013224"/></geometry></collision>
    <inertial><origin xyz="-0.001056 0.006458 0.000949"/><mass value="0.01000"/><inertia ixx="6.9949e-07" ixy="0" ixz="0" iyy="6.9949e-07" iyz="0" izz="6.9949e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.003960" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007508" length="0.007921"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003960" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007508" length="0.007921"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003960"/><mass value="0.01000"/><inertia ixx="2.5096e-07" ixy="0" ixz="0" iyy="2.5096e-07" iyz="0" izz="2.5096e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009879"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009879"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9519e-07" ixy="0" ixz="0" iyy="1.9519e-07" iyz="0" izz="1.9519e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.023916" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019758 0.019758 0.047832"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023916" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019758 0.019758 0.047832"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023916"/><mass value="0.01000"/><inertia ixx="2.2879e-06" ixy="0" ixz="0" iyy="2.2879e-06" iyz="0" izz="2.2879e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.011997 -0.007010 0.006837" rpy="0.393785 1.072320 -2.170949"/><geometry><box size="0.018177 0.018177 0.030971"/></geometry></visual>
    <collision><origin xyz="-0.011997 -0.007010 0.006837" rpy="0.393785 1.072320 -2.170949"/><geometry><box size="0.018177 0.018177 0.030971"/></geometry></collision>
    <inertial><origin xyz="-0.011997 -0.007010 0.006837"/><mass value="0.01000"/><inertia ixx="9.5923e-07" ixy="0" ixz="0" iyy="9.5923e-07" iyz="0" izz="9.5923e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.011280 -0.003709 0.002349" rpy="0.990964 1.208795 -1.802658"/><geometry><cylinder radius="0.008298" length="0.024208"/></geometry></visual>
    <collision><origin xyz="-0.011280 -0.003709 0.002349" rpy="0.990964 1.208795 -1.802658"/><geometry><cylinder radius="0.008298" length="0.024208"/></geometry></collision>
    <inertial><origin xyz="-0.011280 -0.003709 0.002349"/><mass value="0.01000"/><inertia ixx="2.3441e-06" ixy="0" ixz="0" iyy="2.3441e-06" iyz="0" izz="2.3441e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.004199" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008397"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004199" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008397"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004199"/><mass value="0.00400"/><inertia ixx="1.1282e-07" ixy="0" ixz="0" iyy="1.1282e-07" iyz="0" izz="1.1282e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.025957 -0.014507" rpy="2.422776 -0.790999 -0.475677"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.040081 0.018583 0.022495" rpy="-1.327065 0.543816 1.402559"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13768" upper="-0.02662" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.044712" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.20104" upper="1.47492" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05653" offset="0.22292"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.000000 0.000000 0.031921" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.012607 0.059360 0.081108" rpy="-0.578235 -0.252841 -0.831771"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.20272" upper="0.20272" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.49809" upper="-0.07775" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.102729" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.021750 0.047282 0.084175" rpy="0.381136 0.447772 0.237940"/>
    <axis xyz="-0.950379 -0.213540 0.226232"/>
    <limit lower="-0.43983" upper="0.43983" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.290630 -0.660823 -1.168222"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18129" upper="0.03452" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.032971 0.036556 0.085696" rpy="0.550891 -0.706306 2.267154"/>
    <axis xyz="0.420189 0.894313 -0.153773"/>
    <limit lower="0.00000" upper="0.34136" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.207707 -0.729233 2.562850"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66164" upper="0.08485" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.030499" rpy="2.923051 0.051711 2.251158"/>
    <axis xyz="0.628233 -0.751806 -0.200276"/>
    <limit lower="-0.92003" upper="0.16173" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.001347 0.005644 -0.025415" rpy="-1.944131 -0.164438 -2.906760"/>
    <axis xyz="-0.462962 -0.202490 0.862939"/>
    <limit lower="-0.63581" upper="-0.03581" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.002112 0.012916 0.001898" rpy="-1.282846 1.041058 0.412308"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07302" upper="0.79856" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.007921" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.045076 0.026407 0.086558" rpy="-0.579036 -0.257545 -0.828595"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.32574" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04669" upper="1.04956" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.047832" rpy="-0.797878 0.886264 2.011991"/>
    <axis xyz="-0.270009 -0.394542 -0.878312"/>
    <limit lower="-0.12444" upper="0.89719" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.023994 -0.014019 0.013674" rpy="0.004863 0.278717 0.179138"/>
    <axis xyz="0.081379 0.344670 0.935190"/>
    <limit lower="-1.05430" upper="-0.04746" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="-0.88764" offset="-0.20791"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_pad"/>
    <origin xyz="-0.022560 -0.007418 0.004697" rpy="0.990964 1.208795 -1.802658"/>
  </joint>
</robot>
