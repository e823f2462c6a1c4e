<?xml version="1.0"?>
<robot name="proc_circle_9000249">
  <link name="post">
    <visual><origin xyz="0.005972 -0.047027 -0.081333" rpy="-2.700146 0.299217 2.710184"/><geometry><cylinder radius="0.015620" length="0.188280"/></geometry></visual>
    <collision><origin xyz="0.005972 -0.047027 -0.081333" rpy="-2.700146 0.299217 2.710184"/><geometry><cylinder radius="0.015620" length="0.188280"/></geometry></collision>
    <inertial><origin xyz="0.005972 -0.047027 -0.081333"/><mass value="0.50000"/><inertia ixx="7.0898e-03" ixy="0" ixz="0" iyy="7.0898e-03" iyz="0" izz="7.0898e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020407" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.061010" length="0.040814"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020407" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.061010" length="0.040814"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020407"/><mass value="0.30000"/><inertia ixx="4.4667e-04" ixy="0" ixz="0" iyy="4.4667e-04" iyz="0" izz="4.4667e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.002250 -0.012030 -0.025344" rpy="-2.862399 0.357521 2.442044"/><geometry><box size="0.019159 0.019159 0.056289"/></geometry></visual>
    <collision><origin xyz="0.002250 -0.012030 -0.025344" rpy="-2.862399 0.357521 2.442044"/><geometry><box size="0.019159 0.019159 0.056289"/></geometry></collision>
    <inertial><origin xyz="0.002250 -0.012030 -0.025344"/><mass value="0.01000"/><inertia ixx="3.1684e-06" ixy="0" ixz="0" iyy="3.1684e-06" iyz="0" izz="3.1684e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005685 -0.000564 -0.015105" rpy="-3.125954 -0.361265 -0.143030"/><geometry><cylinder radius="0.008813" length="0.032298"/></geometry></visual>
    <collision><origin xyz="0.005685 -0.000564 -0.015105" rpy="-3.125954 -0.361265 -0.143030"/><geometry><cylinder radius="0.008813" length="0.032298"/></geometry></collision>
    <inertial><origin xyz="0.005685 -0.000564 -0.015105"/><mass value="0.01000"/><inertia ixx="4.1727e-06" ixy="0" ixz="0" iyy="4.1727e-06" iyz="0" izz="4.1727e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016941" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.019159 0.019159 0.033882"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016941" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.019159 0.019159 0.033882"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016941"/><mass value="0.01000"/><inertia ixx="1.1480e-06" ixy="0" ixz="0" iyy="1.1480e-06" iyz="0" izz="1.1480e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016357" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017626 0.017626 0.032713"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016357" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017626 0.017626 0.032713"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016357"/><mass value="0.01000"/><inertia ixx="1.0702e-06" ixy="0" ixz="0" iyy="1.0702e-06" iyz="0" izz="1.0702e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.013930" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019159 0.019159 0.027859"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013930" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019159 0.019159 0.027859"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013930"/><mass value="0.01000"/><inertia ixx="7.7613e-07" ixy="0" ixz="0" iyy="7.7613e-07" iyz="0" izz="7.7613e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.013706" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008813" length="0.027413"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013706" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008813" length="0.027413"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013706"/><mass value="0.01000"/><inertia ixx="3.0059e-06" ixy="0" ixz="0" iyy="3.0059e-06" iyz="0" izz="3.0059e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.013362" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008047" length="0.026724"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013362" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008047" length="0.026724"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013362"/><mass value="0.01000"/><inertia ixx="2.8567e-06" ixy="0" ixz="0" iyy="2.8567e-06" iyz="0" izz="2.8567e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000979 -0.005280 0.004866" rpy="0.200135 0.815968 -1.482606"/><geometry><cylinder radius="0.007280" length="0.014494"/></geometry></visual>
    <collision><origin xyz="-0.000979 -0.005280 0.004866" rpy="0.200135 0.815968 -1.482606"/><geometry><cylinder radius="0.007280" length="0.014494"/></geometry></collision>
    <inertial><origin xyz="-0.000979 -0.005280 0.004866"/><mass value="0.01000"/><inertia ixx="8.4029e-07" ixy="0" ixz="0" iyy="8.4029e-07" iyz="0" izz="8.4029e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023792" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.019159 0.019159 0.047585"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023792" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.019159 0.019159 0.047585"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023792"/><mass value="0.01000"/><inertia ixx="2.2643e-06" ixy="0" ixz="0" iyy="2.2643e-06" iyz="0" izz="2.2643e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.002264 -0.020005 0.007685" rpy="1.073709 0.726039 -0.233009"/><geometry><box size="0.017626 0.017626 0.043099"/></geometry></visual>
    <collision><origin xyz="0.002264 -0.020005 0.007685" rpy="1.073709 0.726039 -0.233009"/><geometry><box size="0.017626 0.017626 0.043099"/></geometry></collision>
    <inertial><origin xyz="0.002264 -0.020005 0.007685"/><mass value="0.01000"/><inertia ixx="1.8575e-06" ixy="0" ixz="0" iyy="1.8575e-06" iyz="0" izz="1.8575e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008925" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.016094 0.016094 0.017850"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008925" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.016094 0.016094 0.017850"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008925"/><mass value="0.01000"/><inertia ixx="3.1864e-07" ixy="0" ixz="0" iyy="3.1864e-07" iyz="0" izz="3.1864e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.018418" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.019159 0.019159 0.036836"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.018418" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.019159 0.019159 0.036836"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.018418"/><mass value="0.01000"/><inertia ixx="1.3569e-06" ixy="0" ixz="0" iyy="1.3569e-06" iyz="0" izz="1.3569e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016699" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017626 0.017626 0.033398"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016699" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017626 0.017626 0.033398"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016699"/><mass value="0.01000"/><inertia ixx="1.1154e-06" ixy="0" ixz="0" iyy="1.1154e-06" iyz="0" izz="1.1154e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.700146 0.299217 2.710184"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.036676 -0.026810 0.052394" rpy="-2.604033 0.011506 0.167974"/>
    <axis xyz="-0.716751 0.603159 -0.349953"/>
    <limit lower="-0.47386" upper="1.10861" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.004500 -0.024061 -0.050688" rpy="0.432852 0.650576 2.733643"/>
    <axis xyz="-0.925898 0.133342 -0.353458"/>
    <limit lower="-1.01923" upper="0.27335" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.75362" offset="-0.13376"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.011370 -0.001127 -0.030210" rpy="-0.245113 -0.961299 2.501531"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.033930 0.030211 0.052394" rpy="-0.128183 -0.000000 -0.843330"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.32848" upper="1.19232" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.033882" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.36706" upper="1.47999" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.14877" offset="0.06029"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.007514 0.044805 0.052394" rpy="-0.210941 -0.000000 0.166163"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.10861" upper="0.47386" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.027859" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06478" upper="0.73676" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.027413" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.52105" upper="0.19224" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 -0.000000 0.026724" rpy="-0.826157 0.135571 1.509853"/>
    <axis xyz="0.060347 -0.682501 -0.728389"/>
    <limit lower="-0.10258" upper="0.65749" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.001959 -0.010560 0.009732" rpy="2.471936 -0.029349 2.385916"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.045058 0.005810 0.052394" rpy="-0.061565 -0.000000 1.442550"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.10861" upper="0.47386" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.047585" rpy="-1.204037 -0.105276 0.750054"/>
    <axis xyz="0.727601 -0.172674 -0.663913"/>
    <limit lower="0.07553" upper="0.77839" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.004529 -0.040010 0.015369" rpy="1.073709 0.726039 -0.233009"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.04979" upper="0.90796" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.000000 -0.000000 0.017850" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.014944 -0.042902 0.052394" rpy="-0.064941 -0.000000 2.806408"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18037" upper="1.28997" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.000000 0.000000 0.036836" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.60786" upper="-0.10144" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.95653" offset="-0.32397"/>
  </joint>
</robot>
