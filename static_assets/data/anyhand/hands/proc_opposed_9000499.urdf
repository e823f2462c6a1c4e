<?xml version="1.0"?>
<robot name="proc_opposed_9000499">
  <link name="post">
    <visual><origin xyz="-0.054601 -0.034833 -0.062712" rpy="-2.941876 0.781679 0.847659"/><geometry><cylinder radius="0.015770" length="0.180304"/></geometry></visual>
    <collision><origin xyz="-0.054601 -0.034833 -0.062712" rpy="-2.941876 0.781679 0.847659"/><geometry><cylinder radius="0.015770" length="0.180304"/></geometry></collision>
    <inertial><origin xyz="-0.054601 -0.034833 -0.062712"/><mass value="0.50000"/><inertia ixx="6.5019e-03" ixy="0" ixz="0" iyy="6.5019e-03" iyz="0" izz="6.5019e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012193" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081040 0.077524 0.024386"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012193" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081040 0.077524 0.024386"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012193"/><mass value="0.30000"/><inertia ixx="1.9702e-04" ixy="0" ixz="0" iyy="1.9702e-04" iyz="0" izz="1.9702e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003501 -0.000642 -0.001826" rpy="2.045734 -0.058349 1.359517"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003501 -0.000642 -0.001826" rpy="2.045734 -0.058349 1.359517"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003501 -0.000642 -0.001826"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.017331 -0.001711 -0.003989" rpy="2.279677 -1.220692 -2.150536"/><geometry><cylinder radius="0.007903" length="0.035732"/></geometry></visual>
    <collision><origin xyz="-0.017331 -0.001711 -0.003989" rpy="2.279677 -1.220692 -2.150536"/><geometry><cylinder radius="0.007903" length="0.035732"/></geometry></collision>
    <inertial><origin xyz="-0.017331 -0.001711 -0.003989"/><mass value="0.01000"/><inertia ixx="5.1070e-06" ixy="0" ixz="0" iyy="5.1070e-06" iyz="0" izz="5.1070e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.006549 -0.009067 0.010371" rpy="0.809162 -0.172107 0.787415"/><geometry><box size="0.014541 0.014541 0.030507"/></geometry></visual>
    <collision><origin xyz="0.006549 -0.009067 0.010371" rpy="0.809162 -0.172107 0.787415"/><geometry><box size="0.014541 0.014541 0.030507"/></geometry></collision>
    <inertial><origin xyz="0.006549 -0.009067 0.010371"/><mass value="0.01000"/><inertia ixx="9.3069e-07" ixy="0" ixz="0" iyy="9.3069e-07" iyz="0" izz="9.3069e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.010398 -0.000375 -0.001042" rpy="-1.746293 0.963681 1.462258"/><geometry><cylinder radius="0.006638" length="0.020914"/></geometry></visual>
    <collision><origin xyz="-0.010398 -0.000375 -0.001042" rpy="-1.746293 0.963681 1.462258"/><geometry><cylinder radius="0.006638" length="0.020914"/></geometry></collision>
    <inertial><origin xyz="-0.010398 -0.000375 -0.001042"/><mass value="0.01000"/><inertia ixx="1.7496e-06" ixy="0" ixz="0" iyy="1.7496e-06" iyz="0" izz="1.7496e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.029903 0.015545 0.000992" rpy="-1.510859 -1.057195 1.039162"/><geometry><cylinder radius="0.007903" length="0.067433"/></geometry></visual>
    <collision><origin xyz="-0.029903 0.015545 0.000992" rpy="-1.510859 -1.057195 1.039162"/><geometry><cylinder radius="0.007903" length="0.067433"/></geometry></collision>
    <inertial><origin xyz="-0.029903 0.015545 0.000992"/><mass value="0.01000"/><inertia ixx="1.8189e-05" ixy="0" ixz="0" iyy="1.8189e-05" iyz="0" izz="1.8189e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.006809" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014541 0.014541 0.013618"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006809" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014541 0.014541 0.013618"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006809"/><mass value="0.01000"/><inertia ixx="2.1144e-07" ixy="0" ixz="0" iyy="2.1144e-07" iyz="0" izz="2.1144e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.022115" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007903" length="0.044229"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022115" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007903" length="0.044229"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022115"/><mass value="0.01000"/><inertia ixx="7.8248e-06" ixy="0" ixz="0" iyy="7.8248e-06" iyz="0" izz="7.8248e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.006140 -0.006363 0.007374" rpy="0.426297 0.790630 -0.234638"/><geometry><cylinder radius="0.007271" length="0.023026"/></geometry></visual>
    <collision><origin xyz="0.006140 -0.006363 0.007374" rpy="0.426297 0.790630 -0.234638"/><geometry><cylinder radius="0.007271" length="0.023026"/></geometry></collision>
    <inertial><origin xyz="0.006140 -0.006363 0.007374"/><mass value="0.01000"/><inertia ixx="2.1209e-06" ixy="0" ixz="0" iyy="2.1209e-06" iyz="0" izz="2.1209e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.001715 0.002980 0.004097" rpy="0.677452 -0.184452 -2.395235"/><geometry><sphere radius="0.006638"/></geometry></visual>
    <collision><origin xyz="-0.001715 0.002980 0.004097" rpy="0.677452 -0.184452 -2.395235"/><geometry><sphere radius="0.006638"/></geometry></collision>
    <inertial><origin xyz="-0.001715 0.002980 0.004097"/><mass value="0.01000"/><inertia ixx="1.7627e-07" ixy="0" ixz="0" iyy="1.7627e-07" iyz="0" izz="1.7627e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.007828 0.011277 -0.008483" rpy="2.162198 -0.339607 -2.754887"/><geometry><box size="0.015805 0.015805 0.032276"/></geometry></visual>
    <collision><origin xyz="-0.007828 0.011277 -0.008483" rpy="2.162198 -0.339607 -2.754887"/><geometry><box size="0.015805 0.015805 0.032276"/></geometry></collision>
    <inertial><origin xyz="-0.007828 0.011277 -0.008483"/><mass value="0.01000"/><inertia ixx="1.0417e-06" ixy="0" ixz="0" iyy="1.0417e-06" iyz="0" izz="1.0417e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.009355 -0.000146 0.004264" rpy="1.140868 -0.101235 -1.508859"/><geometry><box size="0.014541 0.014541 0.020564"/></geometry></visual>
    <collision><origin xyz="-0.009355 -0.000146 0.004264" rpy="1.140868 -0.101235 -1.508859"/><geometry><box size="0.014541 0.014541 0.020564"/></geometry></collision>
    <inertial><origin xyz="-0.009355 -0.000146 0.004264"/><mass value="0.01000"/><inertia ixx="4.2289e-07" ixy="0" ixz="0" iyy="4.2289e-07" iyz="0" izz="4.2289e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000564 0.001272 -0.004111" rpy="-3.060672 -0.316520 1.732984"/><geometry><sphere radius="0.006638"/></geometry></visual>
    <collision><origin xyz="-0.000564 0.001272 -0.004111" rpy="-3.060672 -0.316520 1.732984"/><geometry><sphere radius="0.006638"/></geometry></collision>
    <inertial><origin xyz="-0.000564 0.001272 -0.004111"/><mass value="0.01000"/><inertia ixx="1.7627e-07" ixy="0" ixz="0" iyy="1.7627e-07" iyz="0" izz="1.7627e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.012889" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007903" length="0.025777"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012889" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007903" length="0.025777"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012889"/><mass value="0.01000"/><inertia ixx="2.6578e-06" ixy="0" ixz="0" iyy="2.6578e-06" iyz="0" izz="2.6578e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.002265 -0.003918 0.010441" rpy="-0.403950 0.065978 2.770433"/><geometry><cylinder radius="0.007271" length="0.022759"/></geometry></visual>
    <collision><origin xyz="-0.002265 -0.003918 0.010441" rpy="-0.403950 0.065978 2.770433"/><geometry><cylinder radius="0.007271" length="0.022759"/></geometry></collision>
    <inertial><origin xyz="-0.002265 -0.003918 0.010441"/><mass value="0.01000"/><inertia ixx="2.0719e-06" ixy="0" ixz="0" iyy="2.0719e-06" iyz="0" izz="2.0719e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.006467" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006638" length="0.012934"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006467" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006638" length="0.012934"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006467"/><mass value="0.01000"/><inertia ixx="6.6913e-07" ixy="0" ixz="0" iyy="6.6913e-07" iyz="0" izz="6.6913e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="-0.000824 0.000571 0.004444" rpy="-0.030314 0.219748 2.397078"/><geometry><box size="0.012012 0.012012 0.009111"/></geometry></visual>
    <collision><origin xyz="-0.000824 0.000571 0.004444" rpy="-0.030314 0.219748 2.397078"/><geometry><box size="0.012012 0.012012 0.009111"/></geometry></collision>
    <inertial><origin xyz="-0.000824 0.000571 0.004444"/><mass value="0.01000"/><inertia ixx="1.4429e-07" ixy="0" ixz="0" iyy="1.4429e-07" iyz="0" izz="1.4429e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.852647 0.779774 -0.024822"/>
    <axis xyz="0.819795 -0.324181 -0.472063"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.759046 0.491629 -0.376571"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.337942 1.065721 -2.694148"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.028617 0.026859 0.034289" rpy="-2.329584 1.165613 -2.067654"/>
    <axis xyz="-0.187895 -0.286952 0.939337"/>
    <limit lower="-0.43658" upper="0.70098" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.034661 -0.003421 -0.007978" rpy="1.355981 -0.419304 -2.096520"/>
    <axis xyz="0.695254 0.698064 0.171258"/>
    <limit lower="-0.38720" upper="1.10771" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.22623" offset="0.19814"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.013099 -0.018135 0.020742" rpy="-2.440541 0.648771 2.146097"/>
    <axis xyz="0.061800 0.567144 -0.821297"/>
    <limit lower="-0.47718" upper="0.88960" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.11360" offset="0.05899"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.020796 -0.000751 -0.002083" rpy="-1.746293 0.963681 1.462258"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.026859 0.034289" rpy="1.260434 1.214527 0.775436"/>
    <axis xyz="0.249070 0.423505 0.870981"/>
    <limit lower="-0.18755" upper="1.25234" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.059805 0.031091 0.001985" rpy="-1.510859 -1.057195 1.039162"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18726" upper="1.22757" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.028617 0.026859 0.034289" rpy="-0.158209 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17449" upper="0.82031" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.044229" rpy="-0.711931 -0.562513 0.628798"/>
    <axis xyz="0.684124 -0.163533 -0.710797"/>
    <limit lower="-0.01162" upper="1.06494" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.012280 -0.012725 0.014747" rpy="0.905598 -0.507556 1.994796"/>
    <axis xyz="0.721713 0.667452 -0.183408"/>
    <limit lower="-1.22365" upper="-0.02749" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-1.01820" offset="-0.08932"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.003430 0.005961 0.008194" rpy="0.677452 -0.184452 -2.395235"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.028617 -0.026859 0.034289" rpy="2.367354 0.508536 0.021333"/>
    <axis xyz="0.873260 0.355599 -0.333117"/>
    <limit lower="-1.12068" upper="0.21460" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.015657 0.022555 -0.016967" rpy="-0.416063 -0.961389 -0.781262"/>
    <axis xyz="-0.061581 0.992972 -0.101063"/>
    <limit lower="-0.94614" upper="-0.05622" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.018711 -0.000292 0.008527" rpy="2.413127 -0.955353 0.485319"/>
    <axis xyz="0.153456 -0.937853 -0.311261"/>
    <limit lower="-1.32618" upper="0.18905" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.001127 0.002544 -0.008222" rpy="2.171314 0.005189 1.757786"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.028617 -0.026859 0.034289" rpy="-0.218024 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.71377" upper="0.46078" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 -0.000000 0.025777" rpy="-0.358994 0.200393 -2.820427"/>
    <axis xyz="-0.929880 0.361907 -0.065930"/>
    <limit lower="-0.12836" upper="0.69345" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.004530 -0.007836 0.020882" rpy="-0.403950 0.065978 2.770433"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10692" upper="0.64993" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="0.000000 -0.000000 0.012934" rpy="0.127798 0.181772 -2.388760"/>
    <axis xyz="0.717732 -0.661320 0.217983"/>
    <limit lower="-0.73303" upper="0.06816" effort="2" velocity="4"/>
    <mimic joint="f4_j3" multiplier="-0.92647" offset="-0.08089"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_tip"/>
    <origin xyz="-0.001647 0.001142 0.008888" rpy="-0.030314 0.219748 2.397078"/>
  </joint>
</robot>
