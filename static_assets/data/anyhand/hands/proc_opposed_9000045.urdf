<?xml version="1.0"?>
<robot name="proc_opposed_9000045">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.062680" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014784" length="0.125361"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.062680" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014784" length="0.125361"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.062680"/><mass value="0.50000"/><inertia ixx="3.1431e-03" ixy="0" ixz="0" iyy="3.1431e-03" iyz="0" izz="3.1431e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.004091 0.021323 0.001215" rpy="1.503235 0.595541 -2.989990"/><geometry><box size="0.064539 0.082513 0.043492"/></geometry></visual>
    <collision><origin xyz="-0.004091 0.021323 0.001215" rpy="1.503235 0.595541 -2.989990"/><geometry><box size="0.064539 0.082513 0.043492"/></geometry></collision>
    <inertial><origin xyz="-0.004091 0.021323 0.001215"/><mass value="0.30000"/><inertia ixx="2.0425e-04" ixy="0" ixz="0" iyy="2.0425e-04" iyz="0" izz="2.0425e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.044297" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015880 0.015880 0.088595"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.044297" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015880 0.015880 0.088595"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.044297"/><mass value="0.01000"/><inertia ixx="7.8490e-06" ixy="0" ixz="0" iyy="7.8490e-06" iyz="0" izz="7.8490e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003374" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006749"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003374" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006749"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003374"/><mass value="0.00400"/><inertia ixx="7.2875e-08" ixy="0" ixz="0" iyy="7.2875e-08" iyz="0" izz="7.2875e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000940 0.018312 -0.024412" rpy="-2.795183 -0.554686 0.918654"/><geometry><box size="0.015880 0.015880 0.061062"/></geometry></visual>
    <collision><origin xyz="0.000940 0.018312 -0.024412" rpy="-2.795183 -0.554686 0.918654"/><geometry><box size="0.015880 0.015880 0.061062"/></geometry></collision>
    <inertial><origin xyz="0.000940 0.018312 -0.024412"/><mass value="0.01000"/><inertia ixx="3.7286e-06" ixy="0" ixz="0" iyy="3.7286e-06" iyz="0" izz="3.7286e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.016373" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007305" length="0.032746"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016373" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007305" length="0.032746"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016373"/><mass value="0.01000"/><inertia ixx="4.2893e-06" ixy="0" ixz="0" iyy="4.2893e-06" iyz="0" izz="4.2893e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.043566" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007940" length="0.087133"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.043566" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007940" length="0.087133"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.043566"/><mass value="0.01000"/><inertia ixx="3.0369e-05" ixy="0" ixz="0" iyy="3.0369e-05" iyz="0" izz="3.0369e-05"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.024723" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015880 0.015880 0.049445"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024723" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015880 0.015880 0.049445"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024723"/><mass value="0.01000"/><inertia ixx="2.4449e-06" ixy="0" ixz="0" iyy="2.4449e-06" iyz="0" izz="2.4449e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.010991 0.007929 -0.007367" rpy="2.149726 -0.509626 1.887068"/><geometry><box size="0.014609 0.014609 0.030850"/></geometry></visual>
    <collision><origin xyz="0.010991 0.007929 -0.007367" rpy="2.149726 -0.509626 1.887068"/><geometry><box size="0.014609 0.014609 0.030850"/></geometry></collision>
    <inertial><origin xyz="0.010991 0.007929 -0.007367"/><mass value="0.01000"/><inertia ixx="9.5175e-07" ixy="0" ixz="0" iyy="9.5175e-07" iyz="0" izz="9.5175e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.031941" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007940" length="0.063881"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031941" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007940" length="0.063881"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031941"/><mass value="0.01000"/><inertia ixx="1.6323e-05" ixy="0" ixz="0" iyy="1.6323e-05" iyz="0" izz="1.6323e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 -0.000000 0.015067" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014609 0.014609 0.030134"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.015067" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014609 0.014609 0.030134"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.015067"/><mass value="0.01000"/><inertia ixx="9.0807e-07" ixy="0" ixz="0" iyy="9.0807e-07" iyz="0" izz="9.0807e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.001568 -0.003182 -0.004562" rpy="-2.624779 0.432191 2.048703"/><geometry><box size="0.013339 0.013339 0.011557"/></geometry></visual>
    <collision><origin xyz="-0.001568 -0.003182 -0.004562" rpy="-2.624779 0.432191 2.048703"/><geometry><box size="0.013339 0.013339 0.011557"/></geometry></collision>
    <inertial><origin xyz="-0.001568 -0.003182 -0.004562"/><mass value="0.01000"/><inertia ixx="1.7792e-07" ixy="0" ixz="0" iyy="1.7792e-07" iyz="0" izz="1.7792e-07"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.001339 -0.003071 0.000403" rpy="-1.448005 -0.221757 -2.757692"/><geometry><sphere radius="0.006749"/></geometry></visual>
    <collision><origin xyz="0.001339 -0.003071 0.000403" rpy="-1.448005 -0.221757 -2.757692"/><geometry><sphere radius="0.006749"/></geometry></collision>
    <inertial><origin xyz="0.001339 -0.003071 0.000403"/><mass value="0.00400"/><inertia ixx="7.2875e-08" ixy="0" ixz="0" iyy="7.2875e-08" iyz="0" izz="7.2875e-08"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.027396 0.619684 2.962421"/>
    <axis xyz="-0.145077 0.420178 -0.895769"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.001162 -0.001394 -0.000842" rpy="-0.495082 -0.825086 -2.248723"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.670098 0.971896 0.271645"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.009335 0.050500 0.038604" rpy="1.268616 0.595541 -2.989990"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.42852" upper="1.22828" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="0.000000 -0.000000 0.088595" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.025972 0.047958 0.027200" rpy="-2.425729 -0.415555 -2.790404"/>
    <axis xyz="-0.515897 -0.675620 -0.526677"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.001881 0.036624 -0.048823" rpy="-2.795183 -0.554686 0.918654"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.032746" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.042609 0.045417 0.015796" rpy="1.325154 0.595541 -2.989990"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.39245" upper="0.40527" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.022506 0.059369 -0.009824" rpy="-1.611564 -0.595541 0.151602"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24335" upper="1.37038" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.049445" rpy="2.319485 -0.793076 1.968111"/>
    <axis xyz="0.271502 -0.829631 -0.487851"/>
    <limit lower="-1.06022" upper="0.27899" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.76791" offset="0.04211"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.010767 0.054286 -0.032632" rpy="-1.741165 -0.595541 0.151602"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99839" upper="0.25173" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.063881" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03154" upper="0.84654" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 -0.000000 0.030134" rpy="-2.532577 0.274711 2.019615"/>
    <axis xyz="-0.417632 0.806312 -0.418862"/>
    <limit lower="-0.01597" upper="0.79076" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_pad"/>
    <origin xyz="-0.003135 -0.006364 -0.009124" rpy="1.317842 -0.136337 -1.434713"/>
  </joint>
</robot>
