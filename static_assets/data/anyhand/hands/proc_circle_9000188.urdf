<?xml version="1.0"?>
<robot name="proc_circle_9000188">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.112358" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016187" length="0.224715"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.112358" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016187" length="0.224715"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.112358"/><mass value="0.50000"/><inertia ixx="1.0099e-02" ixy="0" ixz="0" iyy="1.0099e-02" iyz="0" izz="1.0099e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.027700 0.010998 0.002871" rpy="1.474512 0.071342 -1.955627"/><geometry><cylinder radius="0.044642" length="0.059883"/></geometry></visual>
    <collision><origin xyz="-0.027700 0.010998 0.002871" rpy="1.474512 0.071342 -1.955627"/><geometry><cylinder radius="0.044642" length="0.059883"/></geometry></collision>
    <inertial><origin xyz="-0.027700 0.010998 0.002871"/><mass value="0.30000"/><inertia ixx="4.3032e-04" ixy="0" ixz="0" iyy="4.3032e-04" iyz="0" izz="4.3032e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="1.498277 0.727739 -1.872862"/><geometry><sphere radius="0.008026"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="1.498277 0.727739 -1.872862"/><geometry><sphere radius="0.008026"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2882e-07" ixy="0" ixz="0" iyy="1.2882e-07" iyz="0" izz="1.2882e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.024014" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016051 0.016051 0.048027"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.024014" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016051 0.016051 0.048027"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.024014"/><mass value="0.01000"/><inertia ixx="2.3066e-06" ixy="0" ixz="0" iyy="2.3066e-06" iyz="0" izz="2.3066e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015100" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014767 0.014767 0.030200"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015100" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014767 0.014767 0.030200"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015100"/><mass value="0.01000"/><inertia ixx="9.1202e-07" ixy="0" ixz="0" iyy="9.1202e-07" iyz="0" izz="9.1202e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008026"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008026"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2882e-07" ixy="0" ixz="0" iyy="1.2882e-07" iyz="0" izz="1.2882e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.012468" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008026" length="0.024937"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012468" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008026" length="0.024937"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012468"/><mass value="0.01000"/><inertia ixx="2.4874e-06" ixy="0" ixz="0" iyy="2.4874e-06" iyz="0" izz="2.4874e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.011523" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007384" length="0.023046"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011523" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007384" length="0.023046"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011523"/><mass value="0.01000"/><inertia ixx="2.1244e-06" ixy="0" ixz="0" iyy="2.1244e-06" iyz="0" izz="2.1244e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.009863" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006742" length="0.019725"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009863" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006742" length="0.019725"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009863"/><mass value="0.01000"/><inertia ixx="1.5564e-06" ixy="0" ixz="0" iyy="1.5564e-06" iyz="0" izz="1.5564e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.009267" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012199 0.012199 0.018534"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009267" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012199 0.012199 0.018534"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009267"/><mass value="0.01000"/><inertia ixx="3.4350e-07" ixy="0" ixz="0" iyy="3.4350e-07" iyz="0" izz="3.4350e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008026"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008026"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.2882e-07" ixy="0" ixz="0" iyy="1.2882e-07" iyz="0" izz="1.2882e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.013491 0.005847 -0.012299" rpy="2.349913 -0.419901 -2.362512"/><geometry><cylinder radius="0.008026" length="0.038338"/></geometry></visual>
    <collision><origin xyz="-0.013491 0.005847 -0.012299" rpy="2.349913 -0.419901 -2.362512"/><geometry><cylinder radius="0.008026" length="0.038338"/></geometry></collision>
    <inertial><origin xyz="-0.013491 0.005847 -0.012299"/><mass value="0.01000"/><inertia ixx="5.8793e-06" ixy="0" ixz="0" iyy="5.8793e-06" iyz="0" izz="5.8793e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.013680" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007384" length="0.027360"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013680" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007384" length="0.027360"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013680"/><mass value="0.01000"/><inertia ixx="2.9943e-06" ixy="0" ixz="0" iyy="2.9943e-06" iyz="0" izz="2.9943e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.010323 0.002117 -0.003343" rpy="-1.913851 -0.453186 -1.213421"/><geometry><cylinder radius="0.006742" length="0.022111"/></geometry></visual>
    <collision><origin xyz="0.010323 0.002117 -0.003343" rpy="-1.913851 -0.453186 -1.213421"/><geometry><cylinder radius="0.006742" length="0.022111"/></geometry></collision>
    <inertial><origin xyz="0.010323 0.002117 -0.003343"/><mass value="0.01000"/><inertia ixx="1.9556e-06" ixy="0" ixz="0" iyy="1.9556e-06" iyz="0" izz="1.9556e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.004303 0.000490 0.001019" rpy="-1.183287 0.919367 1.771170"/><geometry><cylinder radius="0.006100" length="0.008898"/></geometry></visual>
    <collision><origin xyz="-0.004303 0.000490 0.001019" rpy="-1.183287 0.919367 1.771170"/><geometry><cylinder radius="0.006100" length="0.008898"/></geometry></collision>
    <inertial><origin xyz="-0.004303 0.000490 0.001019"/><mass value="0.01000"/><inertia ixx="3.1672e-07" ixy="0" ixz="0" iyy="3.1672e-07" iyz="0" izz="3.1672e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.512919 0.793552 2.652292"/><geometry><sphere radius="0.008026"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.512919 0.793552 2.652292"/><geometry><sphere radius="0.008026"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2882e-07" ixy="0" ixz="0" iyy="1.2882e-07" iyz="0" izz="1.2882e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.012143" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008026" length="0.024286"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012143" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008026" length="0.024286"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012143"/><mass value="0.01000"/><inertia ixx="2.3593e-06" ixy="0" ixz="0" iyy="2.3593e-06" iyz="0" izz="2.3593e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.007233 -0.006579 0.006066" rpy="0.666388 0.835646 -1.588893"/><geometry><cylinder radius="0.007384" length="0.023013"/></geometry></visual>
    <collision><origin xyz="-0.007233 -0.006579 0.006066" rpy="0.666388 0.835646 -1.588893"/><geometry><cylinder radius="0.007384" length="0.023013"/></geometry></collision>
    <inertial><origin xyz="-0.007233 -0.006579 0.006066"/><mass value="0.01000"/><inertia ixx="2.1185e-06" ixy="0" ixz="0" iyy="2.1185e-06" iyz="0" izz="2.1185e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.004592 -0.005587 -0.002726" rpy="2.762516 1.181292 0.476253"/><geometry><box size="0.013483 0.013483 0.015456"/></geometry></visual>
    <collision><origin xyz="-0.004592 -0.005587 -0.002726" rpy="2.762516 1.181292 0.476253"/><geometry><box size="0.013483 0.013483 0.015456"/></geometry></collision>
    <inertial><origin xyz="-0.004592 -0.005587 -0.002726"/><mass value="0.01000"/><inertia ixx="2.3890e-07" ixy="0" ixz="0" iyy="2.3890e-07" iyz="0" izz="2.3890e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.826159 -1.181408 1.736104"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.502356 1.451027 2.120963"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.068837 0.008644 0.031801" rpy="-0.107481 0.082190 -0.111394"/>
    <axis xyz="0.966553 -0.250697 -0.054101"/>
    <limit lower="-0.45063" upper="0.45063" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.498277 0.727739 -1.872862"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.048027" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.030200" rpy="2.289372 0.495625 -0.981987"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.054389 0.046335 0.026824" rpy="1.277879 -0.844463 -1.840085"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.34756" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.36172" upper="0.66530" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.024937" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07012" upper="1.06221" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.00516" offset="0.34347"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.023046" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.83140" upper="-0.03366" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.67937" offset="-0.32941"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 -0.000000 0.019725" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.97412" upper="0.04810" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.89796" offset="-0.32671"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.057233 0.049168 -0.011468" rpy="-1.539467 -0.925763 1.064460"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.24142" upper="0.24142" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="2.697806 0.780688 -2.725269"/>
    <axis xyz="-0.649746 -0.641588 0.407670"/>
    <limit lower="-0.17819" upper="0.73520" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.026981 0.011694 -0.024598" rpy="2.349913 -0.419901 -2.362512"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.70471" upper="-0.01662" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.64386" offset="-0.18135"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 -0.000000 0.027360" rpy="2.577167 -1.204748 -0.497700"/>
    <axis xyz="-0.314505 0.842252 -0.437832"/>
    <limit lower="-0.92987" upper="0.06627" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.98112" offset="-0.15856"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.020646 0.004233 -0.006687" rpy="1.506727 -0.443503 3.109216"/>
    <axis xyz="-0.120680 0.594193 -0.795218"/>
    <limit lower="-0.14271" upper="0.55363" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.65289" offset="0.02363"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.075251 0.003951 -0.012096" rpy="0.424331 -0.648249 -0.555352"/>
    <axis xyz="-0.778880 -0.141212 0.611069"/>
    <limit lower="0.00000" upper="0.40726" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.512919 0.793552 2.652292"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.78378" upper="0.47061" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.024286" rpy="-0.825916 0.679753 1.586403"/>
    <axis xyz="-0.012137 -0.670589 -0.741730"/>
    <limit lower="-0.58529" upper="0.78565" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.01320" offset="-0.05847"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.014466 -0.013158 0.012133" rpy="-0.953943 0.263879 -0.242388"/>
    <axis xyz="0.337473 0.174088 -0.925097"/>
    <limit lower="-0.28189" upper="0.94393" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.89750" offset="0.19049"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.009183 -0.011173 -0.005453" rpy="2.762516 1.181292 0.476253"/>
  </joint>
</robot>
