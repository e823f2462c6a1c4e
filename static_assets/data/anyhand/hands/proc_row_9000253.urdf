<?xml version="1.0"?>
<robot name="proc_row_9000253">
  <link name="palm">
    <visual><origin xyz="-0.002343 0.042306 0.003353" rpy="1.487546 -0.322083 -3.059868"/><geometry><box size="0.069702 0.028634 0.085006"/></geometry></visual>
    <collision><origin xyz="-0.002343 0.042306 0.003353" rpy="1.487546 -0.322083 -3.059868"/><geometry><box size="0.069702 0.028634 0.085006"/></geometry></collision>
    <inertial><origin xyz="-0.002343 0.042306 0.003353"/><mass value="0.30000"/><inertia ixx="2.1678e-04" ixy="0" ixz="0" iyy="2.1678e-04" iyz="0" izz="2.1678e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009047"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009047"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6368e-07" ixy="0" ixz="0" iyy="1.6368e-07" iyz="0" izz="1.6368e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.027610" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018093 0.018093 0.055221"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027610" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018093 0.018093 0.055221"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027610"/><mass value="0.01000"/><inertia ixx="3.0493e-06" ixy="0" ixz="0" iyy="3.0493e-06" iyz="0" izz="3.0493e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.008198" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016646 0.016646 0.016396"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008198" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016646 0.016646 0.016396"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008198"/><mass value="0.01000"/><inertia ixx="2.7708e-07" ixy="0" ixz="0" iyy="2.7708e-07" iyz="0" izz="2.7708e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000638 -0.003463 0.001544" rpy="-0.877418 0.891506 -2.385315"/><geometry><sphere radius="0.007690"/></geometry></visual>
    <collision><origin xyz="0.000638 -0.003463 0.001544" rpy="-0.877418 0.891506 -2.385315"/><geometry><sphere radius="0.007690"/></geometry></collision>
    <inertial><origin xyz="0.000638 -0.003463 0.001544"/><mass value="0.00400"/><inertia ixx="9.4609e-08" ixy="0" ixz="0" iyy="9.4609e-08" iyz="0" izz="9.4609e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.011668" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016448 0.016448 0.023335"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011668" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016448 0.016448 0.023335"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011668"/><mass value="0.01000"/><inertia ixx="5.4453e-07" ixy="0" ixz="0" iyy="5.4453e-07" iyz="0" izz="5.4453e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.009222" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015133 0.015133 0.018445"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009222" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015133 0.015133 0.018445"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009222"/><mass value="0.01000"/><inertia ixx="3.4021e-07" ixy="0" ixz="0" iyy="3.4021e-07" iyz="0" izz="3.4021e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.001578 0.004911 -0.005181" rpy="-2.430711 0.361877 -0.700953"/><geometry><cylinder radius="0.006908" length="0.014621"/></geometry></visual>
    <collision><origin xyz="0.001578 0.004911 -0.005181" rpy="-2.430711 0.361877 -0.700953"/><geometry><cylinder radius="0.006908" length="0.014621"/></geometry></collision>
    <inertial><origin xyz="0.001578 0.004911 -0.005181"/><mass value="0.01000"/><inertia ixx="8.5515e-07" ixy="0" ixz="0" iyy="8.5515e-07" iyz="0" izz="8.5515e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.003146" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012501 0.012501 0.006292"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003146" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012501 0.012501 0.006292"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003146"/><mass value="0.01000"/><inertia ixx="1.5627e-07" ixy="0" ixz="0" iyy="1.5627e-07" iyz="0" izz="1.5627e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.012086" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008224" length="0.024172"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012086" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008224" length="0.024172"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012086"/><mass value="0.01000"/><inertia ixx="2.3372e-06" ixy="0" ixz="0" iyy="2.3372e-06" iyz="0" izz="2.3372e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009727" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007566" length="0.019454"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009727" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007566" length="0.019454"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009727"/><mass value="0.01000"/><inertia ixx="1.5138e-06" ixy="0" ixz="0" iyy="1.5138e-06" iyz="0" izz="1.5138e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009547" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006908" length="0.019094"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009547" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006908" length="0.019094"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009547"/><mass value="0.01000"/><inertia ixx="1.4584e-06" ixy="0" ixz="0" iyy="1.4584e-06" iyz="0" izz="1.4584e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000285 0.005893 -0.003938" rpy="2.170912 -0.184710 2.968292"/><geometry><box size="0.012501 0.012501 0.014187"/></geometry></visual>
    <collision><origin xyz="0.000285 0.005893 -0.003938" rpy="2.170912 -0.184710 2.968292"/><geometry><box size="0.012501 0.012501 0.014187"/></geometry></collision>
    <inertial><origin xyz="0.000285 0.005893 -0.003938"/><mass value="0.01000"/><inertia ixx="2.0127e-07" ixy="0" ixz="0" iyy="2.0127e-07" iyz="0" izz="2.0127e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.009962 0.006935 0.003383" rpy="1.293386 0.198803 2.122732"/><geometry><box size="0.016448 0.016448 0.025201"/></geometry></visual>
    <collision><origin xyz="0.009962 0.006935 0.003383" rpy="1.293386 0.198803 2.122732"/><geometry><box size="0.016448 0.016448 0.025201"/></geometry></collision>
    <inertial><origin xyz="0.009962 0.006935 0.003383"/><mass value="0.01000"/><inertia ixx="6.3509e-07" ixy="0" ixz="0" iyy="6.3509e-07" iyz="0" izz="6.3509e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.005129 -0.000589 0.007687" rpy="-0.588561 0.061607 -1.593203"/><geometry><cylinder radius="0.007566" length="0.018519"/></geometry></visual>
    <collision><origin xyz="0.005129 -0.000589 0.007687" rpy="-0.588561 0.061607 -1.593203"/><geometry><cylinder radius="0.007566" length="0.018519"/></geometry></collision>
    <inertial><origin xyz="0.005129 -0.000589 0.007687"/><mass value="0.01000"/><inertia ixx="1.3718e-06" ixy="0" ixz="0" iyy="1.3718e-06" iyz="0" izz="1.3718e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.007831" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006908" length="0.015662"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007831" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006908" length="0.015662"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007831"/><mass value="0.01000"/><inertia ixx="9.8125e-07" ixy="0" ixz="0" iyy="9.8125e-07" iyz="0" izz="9.8125e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.004596" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006250"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004596" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006250"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004596"/><mass value="0.01000"/><inertia ixx="1.5627e-07" ixy="0" ixz="0" iyy="1.5627e-07" iyz="0" izz="1.5627e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.019824 0.023733 -0.036262" rpy="-3.022712 -0.843204 -0.033645"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.15901" upper="1.15901" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.055221" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="0.000000 0.000000 0.016396" rpy="-1.151424 -0.166832 2.052640"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.012473 0.096638 -0.003439" rpy="1.454310 -0.311931 -2.953342"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01254" upper="0.69582" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.023335" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03984" upper="0.63984" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.018445" rpy="2.383008 -0.217513 -0.749574"/>
    <axis xyz="0.714732 -0.603176 -0.354031"/>
    <limit lower="-0.02736" upper="0.61057" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.003155 0.009821 -0.010362" rpy="-2.430711 0.361877 -0.700953"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.20553" upper="0.99540" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="1.08140" offset="0.28512"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.006292" rpy="0.186563 0.569973 2.924684"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.006389 0.094991 0.004155" rpy="1.514792 -0.327724 3.138010"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80390" upper="-0.09104" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.024172" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02819" upper="0.62395" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.019454" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07877" upper="0.67877" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.019094" rpy="2.159855 -0.040149 2.892134"/>
    <axis xyz="-0.968265 0.169501 0.183662"/>
    <limit lower="0.00167" upper="0.68337" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.96949" offset="-0.02469"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000569 0.011786 -0.007876" rpy="2.170912 -0.184710 2.968292"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.026361 0.093543 0.008483" rpy="0.362447 0.438438 1.160710"/>
    <axis xyz="-0.514009 0.834740 -0.197496"/>
    <limit lower="0.07110" upper="0.67110" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.019924 0.013869 0.006766" rpy="2.546302 -1.216318 1.051010"/>
    <axis xyz="0.022362 0.997852 0.061568"/>
    <limit lower="-0.51996" upper="0.04601" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.77662" offset="0.05123"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.010257 -0.001178 0.015374" rpy="-0.588561 0.061607 -1.593203"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.31428" upper="0.94392" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.88274" offset="0.30152"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.015662" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90674" upper="-0.12000" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.14455" offset="-0.08863"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.009192" rpy="-2.596416 -0.097969 -1.472509"/>
  </joint>
</robot>
