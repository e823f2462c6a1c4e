<?xml version="1.0"?>
<robot name="proc_circle_9000004">
  <link name="palm">
    <visual><origin xyz="-0.013910 -0.007819 -0.007911" rpy="-2.647472 -1.041944 3.095859"/><geometry><cylinder radius="0.046473" length="0.035621"/></geometry></visual>
    <collision><origin xyz="-0.013910 -0.007819 -0.007911" rpy="-2.647472 -1.041944 3.095859"/><geometry><cylinder radius="0.046473" length="0.035621"/></geometry></collision>
    <inertial><origin xyz="-0.013910 -0.007819 -0.007911"/><mass value="0.30000"/><inertia ixx="2.5917e-04" ixy="0" ixz="0" iyy="2.5917e-04" iyz="0" izz="2.5917e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.763020 -0.624469 -1.906983"/><geometry><sphere radius="0.009700"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.763020 -0.624469 -1.906983"/><geometry><sphere radius="0.009700"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.8818e-07" ixy="0" ixz="0" iyy="1.8818e-07" iyz="0" izz="1.8818e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.038392" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009700" length="0.076785"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038392" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009700" length="0.076785"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038392"/><mass value="0.01000"/><inertia ixx="2.3584e-05" ixy="0" ixz="0" iyy="2.3584e-05" iyz="0" izz="2.3584e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009700"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009700"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.8818e-07" ixy="0" ixz="0" iyy="1.8818e-07" iyz="0" izz="1.8818e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.010254 -0.008589 0.000433" rpy="-1.507993 1.028664 -2.214202"/><geometry><box size="0.019400 0.019400 0.026766"/></geometry></visual>
    <collision><origin xyz="0.010254 -0.008589 0.000433" rpy="-1.507993 1.028664 -2.214202"/><geometry><box size="0.019400 0.019400 0.026766"/></geometry></collision>
    <inertial><origin xyz="0.010254 -0.008589 0.000433"/><mass value="0.01000"/><inertia ixx="7.1641e-07" ixy="0" ixz="0" iyy="7.1641e-07" iyz="0" izz="7.1641e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.006797 0.005109 0.003794" rpy="1.047566 -0.617285 2.537590"/><geometry><box size="0.017848 0.017848 0.018622"/></geometry></visual>
    <collision><origin xyz="0.006797 0.005109 0.003794" rpy="1.047566 -0.617285 2.537590"/><geometry><box size="0.017848 0.017848 0.018622"/></geometry></collision>
    <inertial><origin xyz="0.006797 0.005109 0.003794"/><mass value="0.01000"/><inertia ixx="3.4677e-07" ixy="0" ixz="0" iyy="3.4677e-07" iyz="0" izz="3.4677e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005600" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008148" length="0.011201"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005600" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008148" length="0.011201"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005600"/><mass value="0.01000"/><inertia ixx="5.0181e-07" ixy="0" ixz="0" iyy="5.0181e-07" iyz="0" izz="5.0181e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.003950" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014744 0.014744 0.007900"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003950" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014744 0.014744 0.007900"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003950"/><mass value="0.01000"/><inertia ixx="2.1738e-07" ixy="0" ixz="0" iyy="2.1738e-07" iyz="0" izz="2.1738e-07"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.035081 -0.000641 -0.044217" rpy="0.196608 0.301704 -2.202899"/>
    <axis xyz="-0.889785 0.429257 0.154987"/>
    <limit lower="-0.48020" upper="0.48020" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.763020 -0.624469 -1.906983"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.37962" upper="0.28074" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.076785" rpy="-1.100584 1.288617 -1.701423"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.044638 -0.034085 0.005642" rpy="1.905078 0.230283 -0.942204"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.48020" upper="0.48020" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-1.520379 -0.872947 2.073412"/>
    <axis xyz="0.309539 0.412800 0.856610"/>
    <limit lower="-0.54949" upper="0.49453" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.020509 -0.017177 0.000867" rpy="-3.117333 -0.561205 -0.128065"/>
    <axis xyz="-0.671174 0.463130 0.578824"/>
    <limit lower="-0.29517" upper="0.98101" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.12659" offset="0.31196"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.013594 0.010218 0.007588" rpy="1.047566 -0.617285 2.537590"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69509" upper="0.41225" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.96486" offset="-0.11491"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 -0.000000 0.011201" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.57937" upper="0.58341" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.01797" offset="-0.02595"/>
  </joint>
</robot>
