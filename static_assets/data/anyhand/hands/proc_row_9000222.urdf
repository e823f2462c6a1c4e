<?xml version="1.0"?>
<robot name="proc_row_9000222">
  <link name="post">
    <visual><origin xyz="0.029767 0.007130 0.032585" rpy="0.457177 -0.622745 2.676018"/><geometry><cylinder radius="0.023406" length="0.089414"/></geometry></visual>
    <collision><origin xyz="0.029767 0.007130 0.032585" rpy="0.457177 -0.622745 2.676018"/><geometry><cylinder radius="0.023406" length="0.089414"/></geometry></collision>
    <inertial><origin xyz="0.029767 0.007130 0.032585"/><mass value="0.50000"/><inertia ixx="1.5990e-03" ixy="0" ixz="0" iyy="1.5990e-03" iyz="0" izz="1.5990e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.032282 -0.013394 0.012676" rpy="0.907479 -0.983962 -0.600657"/><geometry><box size="0.089084 0.016678 0.074356"/></geometry></visual>
    <collision><origin xyz="-0.032282 -0.013394 0.012676" rpy="0.907479 -0.983962 -0.600657"/><geometry><box size="0.089084 0.016678 0.074356"/></geometry></collision>
    <inertial><origin xyz="-0.032282 -0.013394 0.012676"/><mass value="0.30000"/><inertia ixx="2.3808e-04" ixy="0" ixz="0" iyy="2.3808e-04" iyz="0" izz="2.3808e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.023197" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015910 0.015910 0.046394"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023197" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015910 0.015910 0.046394"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023197"/><mass value="0.01000"/><inertia ixx="2.1524e-06" ixy="0" ixz="0" iyy="2.1524e-06" iyz="0" izz="2.1524e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.002837 -0.012821 0.001878" rpy="-1.404070 0.549153 -2.836171"/><geometry><cylinder radius="0.007319" length="0.026529"/></geometry></visual>
    <collision><origin xyz="0.002837 -0.012821 0.001878" rpy="-1.404070 0.549153 -2.836171"/><geometry><cylinder radius="0.007319" length="0.026529"/></geometry></collision>
    <inertial><origin xyz="0.002837 -0.012821 0.001878"/><mass value="0.01000"/><inertia ixx="2.8152e-06" ixy="0" ixz="0" iyy="2.8152e-06" iyz="0" izz="2.8152e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.007024 0.001367 0.003070" rpy="-1.089258 -0.552256 1.110958"/><geometry><box size="0.013364 0.013364 0.015574"/></geometry></visual>
    <collision><origin xyz="-0.007024 0.001367 0.003070" rpy="-1.089258 -0.552256 1.110958"/><geometry><box size="0.013364 0.013364 0.015574"/></geometry></collision>
    <inertial><origin xyz="-0.007024 0.001367 0.003070"/><mass value="0.01000"/><inertia ixx="2.4256e-07" ixy="0" ixz="0" iyy="2.4256e-07" iyz="0" izz="2.4256e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.017107 -0.023264 0.031764" rpy="0.075662 -0.734652 0.824113"/><geometry><cylinder radius="0.007232" length="0.085857"/></geometry></visual>
    <collision><origin xyz="-0.017107 -0.023264 0.031764" rpy="0.075662 -0.734652 0.824113"/><geometry><cylinder radius="0.007232" length="0.085857"/></geometry></collision>
    <inertial><origin xyz="-0.017107 -0.023264 0.031764"/><mass value="0.01000"/><inertia ixx="2.9486e-05" ixy="0" ixz="0" iyy="2.9486e-05" iyz="0" izz="2.9486e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003073" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006147"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003073" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006147"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003073"/><mass value="0.00400"/><inertia ixx="6.0457e-08" ixy="0" ixz="0" iyy="6.0457e-08" iyz="0" izz="6.0457e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.050859" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007232" length="0.101718"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.050859" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007232" length="0.101718"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.050859"/><mass value="0.01000"/><inertia ixx="4.1386e-05" ixy="0" ixz="0" iyy="4.1386e-05" iyz="0" izz="4.1386e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.049645" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014464 0.014464 0.099290"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.049645" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014464 0.014464 0.099290"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.049645"/><mass value="0.01000"/><inertia ixx="9.8585e-06" ixy="0" ixz="0" iyy="9.8585e-06" iyz="0" izz="9.8585e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000342 0.001293 -0.002767" rpy="3.038558 -0.439102 2.068237"/><geometry><sphere radius="0.006147"/></geometry></visual>
    <collision><origin xyz="-0.000342 0.001293 -0.002767" rpy="3.038558 -0.439102 2.068237"/><geometry><sphere radius="0.006147"/></geometry></collision>
    <inertial><origin xyz="-0.000342 0.001293 -0.002767"/><mass value="0.00400"/><inertia ixx="6.0457e-08" ixy="0" ixz="0" iyy="6.0457e-08" iyz="0" izz="6.0457e-08"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.457177 -0.622745 2.676018"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.022307 -0.010339" rpy="1.109960 0.194503 1.086501"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.037783 -0.016294 -0.035395" rpy="-2.793215 -0.049848 1.945975"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00371" upper="0.79020" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.046394" rpy="-1.425376 -0.215578 2.554885"/>
    <axis xyz="0.813492 0.256484 0.521965"/>
    <limit lower="-0.79195" upper="-0.05550" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.005675 -0.025642 0.003755" rpy="-1.135831 0.149930 2.239713"/>
    <axis xyz="-0.377829 -0.762909 -0.524609"/>
    <limit lower="-1.22726" upper="-0.33311" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="1.07835" offset="-0.32326"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.014049 0.002735 0.006141" rpy="-1.089258 -0.552256 1.110958"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.085840 -0.022710 0.002553" rpy="0.663174 -0.002524 -0.804875"/>
    <axis xyz="-0.504016 -0.544634 -0.670329"/>
    <limit lower="-1.36109" upper="0.03139" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="-0.034215 -0.046527 0.063529" rpy="0.075662 -0.734652 0.824113"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.071769 -0.033803 0.026667" rpy="0.916481 -0.988573 -0.611451"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03863" upper="1.69448" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.101718" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.058925 -0.039318 0.053551" rpy="0.864871 -0.960230 -0.549085"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.25590" upper="0.04285" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.099290" rpy="2.704467 0.111630 2.020407"/>
  </joint>
</robot>
