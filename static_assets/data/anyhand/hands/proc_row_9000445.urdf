<?xml version="1.0"?>
<robot name="proc_row_9000445">
  <link name="post">
    <visual><origin xyz="0.010013 0.038312 -0.026179" rpy="-2.873198 0.961909 -1.502936"/><geometry><cylinder radius="0.019113" length="0.094940"/></geometry></visual>
    <collision><origin xyz="0.010013 0.038312 -0.026179" rpy="-2.873198 0.961909 -1.502936"/><geometry><cylinder radius="0.019113" length="0.094940"/></geometry></collision>
    <inertial><origin xyz="0.010013 0.038312 -0.026179"/><mass value="0.50000"/><inertia ixx="1.8027e-03" ixy="0" ixz="0" iyy="1.8027e-03" iyz="0" izz="1.8027e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.042357" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.080827 0.025870 0.084714"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042357" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.080827 0.025870 0.084714"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042357"/><mass value="0.30000"/><inertia ixx="2.1529e-04" ixy="0" ixz="0" iyy="2.1529e-04" iyz="0" izz="2.1529e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008306"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008306"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3798e-07" ixy="0" ixz="0" iyy="1.3798e-07" iyz="0" izz="1.3798e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019195" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016612 0.016612 0.038390"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019195" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016612 0.016612 0.038390"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019195"/><mass value="0.01000"/><inertia ixx="1.4738e-06" ixy="0" ixz="0" iyy="1.4738e-06" iyz="0" izz="1.4738e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.007159 -0.009695 0.002332" rpy="-1.274685 0.862011 -2.277964"/><geometry><cylinder radius="0.007642" length="0.024550"/></geometry></visual>
    <collision><origin xyz="0.007159 -0.009695 0.002332" rpy="-1.274685 0.862011 -2.277964"/><geometry><cylinder radius="0.007642" length="0.024550"/></geometry></collision>
    <inertial><origin xyz="0.007159 -0.009695 0.002332"/><mass value="0.01000"/><inertia ixx="2.4108e-06" ixy="0" ixz="0" iyy="2.4108e-06" iyz="0" izz="2.4108e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011308" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006977" length="0.022616"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011308" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006977" length="0.022616"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011308"/><mass value="0.01000"/><inertia ixx="2.0459e-06" ixy="0" ixz="0" iyy="2.0459e-06" iyz="0" izz="2.0459e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.007840 -0.003186 -0.053700" rpy="-3.055187 0.130421 -2.940027"/><geometry><cylinder radius="0.007551" length="0.108725"/></geometry></visual>
    <collision><origin xyz="0.007840 -0.003186 -0.053700" rpy="-3.055187 0.130421 -2.940027"/><geometry><cylinder radius="0.007551" length="0.108725"/></geometry></collision>
    <inertial><origin xyz="0.007840 -0.003186 -0.053700"/><mass value="0.01000"/><inertia ixx="4.7285e-05" ixy="0" ixz="0" iyy="4.7285e-05" iyz="0" izz="4.7285e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.015273" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007551" length="0.030546"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015273" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007551" length="0.030546"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015273"/><mass value="0.01000"/><inertia ixx="3.7321e-06" ixy="0" ixz="0" iyy="3.7321e-06" iyz="0" izz="3.7321e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.002100 -0.002750 -0.006935" rpy="2.681916 -0.055240 0.541039"/><geometry><cylinder radius="0.006947" length="0.015501"/></geometry></visual>
    <collision><origin xyz="0.002100 -0.002750 -0.006935" rpy="2.681916 -0.055240 0.541039"/><geometry><cylinder radius="0.006947" length="0.015501"/></geometry></collision>
    <inertial><origin xyz="0.002100 -0.002750 -0.006935"/><mass value="0.01000"/><inertia ixx="9.6109e-07" ixy="0" ixz="0" iyy="9.6109e-07" iyz="0" izz="9.6109e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007672" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006343" length="0.015344"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007672" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006343" length="0.015344"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007672"/><mass value="0.01000"/><inertia ixx="9.4176e-07" ixy="0" ixz="0" iyy="9.4176e-07" iyz="0" izz="9.4176e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.005577" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011478 0.011478 0.011154"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005577" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011478 0.011478 0.011154"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005577"/><mass value="0.01000"/><inertia ixx="1.3173e-07" ixy="0" ixz="0" iyy="1.3173e-07" iyz="0" izz="1.3173e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.873198 0.961909 -1.502936"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.025414 -0.014935" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.037559 -0.027285 0.015406" rpy="-1.570796 -0.000000 1.987074"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.74758" upper="0.74758" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05740" upper="0.65740" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.038390" rpy="-1.334792 -0.622662 2.118333"/>
    <axis xyz="-0.422887 -0.494826 -0.759153"/>
    <limit lower="-0.10580" upper="0.90220" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.014318 -0.019390 0.004663" rpy="-1.274685 0.862011 -2.277964"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91194" upper="0.16901" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.022616" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.025976 0.001915 0.094265" rpy="-3.067355 -0.067640 -2.951559"/>
    <axis xyz="-0.971434 -0.198503 -0.130052"/>
    <limit lower="-0.04834" upper="1.40115" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.015680 -0.006373 -0.107399" rpy="-3.055187 0.130421 -2.940027"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.025976 -0.000796 0.094265" rpy="0.000000 0.039518 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08059" upper="0.68059" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.030546" rpy="-2.764099 -0.274338 0.475388"/>
    <axis xyz="0.855866 0.514241 0.055212"/>
    <limit lower="0.28219" upper="1.13880" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.26101" offset="0.23056"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.004199 -0.005500 -0.013870" rpy="2.681916 -0.055240 0.541039"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.45202" upper="0.06115" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.68861" offset="0.06664"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.015344" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.27285" upper="0.78565" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.68801" offset="0.26740"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.011154" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
