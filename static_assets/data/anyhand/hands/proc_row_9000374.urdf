<?xml version="1.0"?>
<robot name="proc_row_9000374">
  <link name="palm">
    <visual><origin xyz="-0.010340 0.010735 -0.027579" rpy="2.688199 -0.207181 -2.774410"/><geometry><box size="0.093752 0.017183 0.062697"/></geometry></visual>
    <collision><origin xyz="-0.010340 0.010735 -0.027579" rpy="2.688199 -0.207181 -2.774410"/><geometry><box size="0.093752 0.017183 0.062697"/></geometry></collision>
    <inertial><origin xyz="-0.010340 0.010735 -0.027579"/><mass value="0.30000"/><inertia ixx="2.6368e-04" ixy="0" ixz="0" iyy="2.6368e-04" iyz="0" izz="2.6368e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007546"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007546"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1390e-07" ixy="0" ixz="0" iyy="1.1390e-07" iyz="0" izz="1.1390e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.001446 0.005713 0.012531" rpy="0.208738 -0.389775 -1.831529"/><geometry><cylinder radius="0.007546" length="0.027696"/></geometry></visual>
    <collision><origin xyz="-0.001446 0.005713 0.012531" rpy="0.208738 -0.389775 -1.831529"/><geometry><cylinder radius="0.007546" length="0.027696"/></geometry></collision>
    <inertial><origin xyz="-0.001446 0.005713 0.012531"/><mass value="0.01000"/><inertia ixx="3.0682e-06" ixy="0" ixz="0" iyy="3.0682e-06" iyz="0" izz="3.0682e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012795" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006943" length="0.025589"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012795" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006943" length="0.025589"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012795"/><mass value="0.01000"/><inertia ixx="2.6193e-06" ixy="0" ixz="0" iyy="2.6193e-06" iyz="0" izz="2.6193e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.003521" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006339"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003521" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006339"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003521"/><mass value="0.01000"/><inertia ixx="1.6073e-07" ixy="0" ixz="0" iyy="1.6073e-07" iyz="0" izz="1.6073e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006860"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006860"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.4131e-08" ixy="0" ixz="0" iyy="9.4131e-08" iyz="0" izz="9.4131e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.013715 -0.020559 0.018470" rpy="0.866954 0.389684 -0.900267"/><geometry><box size="0.013721 0.013721 0.061707"/></geometry></visual>
    <collision><origin xyz="-0.013715 -0.020559 0.018470" rpy="0.866954 0.389684 -0.900267"/><geometry><box size="0.013721 0.013721 0.061707"/></geometry></collision>
    <inertial><origin xyz="-0.013715 -0.020559 0.018470"/><mass value="0.01000"/><inertia ixx="3.8077e-06" ixy="0" ixz="0" iyy="3.8077e-06" iyz="0" izz="3.8077e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.003339 -0.005800 0.005728" rpy="-0.701935 0.551804 -3.109003"/><geometry><box size="0.012623 0.012623 0.017617"/></geometry></visual>
    <collision><origin xyz="-0.003339 -0.005800 0.005728" rpy="-0.701935 0.551804 -3.109003"/><geometry><box size="0.012623 0.012623 0.017617"/></geometry></collision>
    <inertial><origin xyz="-0.003339 -0.005800 0.005728"/><mass value="0.01000"/><inertia ixx="3.1037e-07" ixy="0" ixz="0" iyy="3.1037e-07" iyz="0" izz="3.1037e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.002300 0.000672 0.001661" rpy="0.251154 0.941868 -3.118764"/><geometry><sphere radius="0.005831"/></geometry></visual>
    <collision><origin xyz="-0.002300 0.000672 0.001661" rpy="0.251154 0.941868 -3.118764"/><geometry><sphere radius="0.005831"/></geometry></collision>
    <inertial><origin xyz="-0.002300 0.000672 0.001661"/><mass value="0.00400"/><inertia ixx="5.4408e-08" ixy="0" ixz="0" iyy="5.4408e-08" iyz="0" izz="5.4408e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006860"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006860"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.4131e-08" ixy="0" ixz="0" iyy="9.4131e-08" iyz="0" izz="9.4131e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019613" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006860" length="0.039227"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019613" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006860" length="0.039227"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019613"/><mass value="0.01000"/><inertia ixx="6.1550e-06" ixy="0" ixz="0" iyy="6.1550e-06" iyz="0" izz="6.1550e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017251" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012623 0.012623 0.034503"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017251" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012623 0.012623 0.034503"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017251"/><mass value="0.01000"/><inertia ixx="1.1904e-06" ixy="0" ixz="0" iyy="1.1904e-06" iyz="0" izz="1.1904e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.011069 -0.003266 -0.001597" rpy="-2.596576 -1.409826 2.877744"/><geometry><cylinder radius="0.005763" length="0.023302"/></geometry></visual>
    <collision><origin xyz="-0.011069 -0.003266 -0.001597" rpy="-2.596576 -1.409826 2.877744"/><geometry><cylinder radius="0.005763" length="0.023302"/></geometry></collision>
    <inertial><origin xyz="-0.011069 -0.003266 -0.001597"/><mass value="0.01000"/><inertia ixx="2.1719e-06" ixy="0" ixz="0" iyy="2.1719e-06" iyz="0" izz="2.1719e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.354756 0.086067 -1.886973"/><geometry><sphere radius="0.006860"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.354756 0.086067 -1.886973"/><geometry><sphere radius="0.006860"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.4131e-08" ixy="0" ixz="0" iyy="9.4131e-08" iyz="0" izz="9.4131e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017387" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013721 0.013721 0.034774"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017387" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013721 0.013721 0.034774"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017387"/><mass value="0.01000"/><inertia ixx="1.2092e-06" ixy="0" ixz="0" iyy="1.2092e-06" iyz="0" izz="1.2092e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009440" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012623 0.012623 0.018879"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009440" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012623 0.012623 0.018879"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009440"/><mass value="0.01000"/><inertia ixx="3.5642e-07" ixy="0" ixz="0" iyy="3.5642e-07" iyz="0" izz="3.5642e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.007576 0.000858 -0.003142" rpy="-2.559859 -1.097333 -0.523632"/><geometry><box size="0.011526 0.011526 0.016493"/></geometry></visual>
    <collision><origin xyz="0.007576 0.000858 -0.003142" rpy="-2.559859 -1.097333 -0.523632"/><geometry><box size="0.011526 0.011526 0.016493"/></geometry></collision>
    <inertial><origin xyz="0.007576 0.000858 -0.003142"/><mass value="0.01000"/><inertia ixx="2.7201e-07" ixy="0" ixz="0" iyy="2.7201e-07" iyz="0" izz="2.7201e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.839194 0.823769 -3.140184"/><geometry><sphere radius="0.006860"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="0.839194 0.823769 -3.140184"/><geometry><sphere radius="0.006860"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="9.4131e-08" ixy="0" ixz="0" iyy="9.4131e-08" iyz="0" izz="9.4131e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.028054" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013721 0.013721 0.056108"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028054" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013721 0.013721 0.056108"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028054"/><mass value="0.01000"/><inertia ixx="3.1481e-06" ixy="0" ixz="0" iyy="3.1481e-06" iyz="0" izz="3.1481e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.019305" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012623 0.012623 0.038610"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019305" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012623 0.012623 0.038610"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019305"/><mass value="0.01000"/><inertia ixx="1.4908e-06" ixy="0" ixz="0" iyy="1.4908e-06" iyz="0" izz="1.4908e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.002916" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005831"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002916" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005831"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002916"/><mass value="0.00400"/><inertia ixx="5.4408e-08" ixy="0" ixz="0" iyy="5.4408e-08" iyz="0" izz="5.4408e-08"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.035219 -0.000753 -0.040787" rpy="2.063002 -0.059347 0.876818"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-1.17393" upper="1.17393" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.427784 0.104584 1.812918"/>
    <axis xyz="0.238453 0.893731 -0.379981"/>
    <limit lower="-0.75424" upper="-0.00865" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.002891 0.011427 0.025062" rpy="0.208738 -0.389775 -1.831529"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11575" upper="-0.13649" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.17928" offset="-0.17629"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.025589" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69498" upper="0.00737" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.80789" offset="-0.03564"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.007042" rpy="-2.325785 -0.624847 -3.026594"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.006461 0.034222 -0.070441" rpy="2.681396 -0.264732 -2.745325"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.30832" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.838881 0.460653 0.874079"/>
    <axis xyz="0.574814 -0.724754 -0.379896"/>
    <limit lower="0.00486" upper="1.12507" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.027431 -0.041118 0.036940" rpy="-1.354697 -0.360302 1.646985"/>
    <axis xyz="-0.851128 -0.027748 -0.524225"/>
    <limit lower="0.02670" upper="1.49517" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.006678 -0.011599 0.011456" rpy="0.769687 0.106470 0.739531"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.012752 0.024715 -0.066938" rpy="2.690982 -0.177764 -2.788960"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.45666" upper="0.45666" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06895" upper="0.87785" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.039227" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00958" upper="0.67443" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.72198" offset="-0.00936"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.034503" rpy="-2.025486 1.253428 -2.089575"/>
    <axis xyz="0.154729 -0.041800 -0.987072"/>
    <limit lower="-1.12569" upper="-0.02990" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.23105" offset="0.00498"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.022138 -0.006533 -0.003194" rpy="2.585767 0.842922 -1.146079"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.033608 0.021209 -0.060483" rpy="3.039344 0.893219 1.742474"/>
    <axis xyz="0.229845 0.013147 -0.973138"/>
    <limit lower="-0.23818" upper="0.23818" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.354756 0.086067 -1.886973"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87069" upper="0.17900" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.034774" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07186" upper="1.23775" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.018879" rpy="2.875032 -1.164819 0.014491"/>
    <axis xyz="0.394876 -0.227999 0.889994"/>
    <limit lower="-0.00582" upper="1.28324" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="1.01988" offset="-0.02911"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.015152 0.001716 -0.006283" rpy="-0.165690 -0.179735 1.563561"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.052816 0.011683 -0.056990" rpy="-1.920232 -0.047974 -0.410052"/>
    <axis xyz="0.545018 0.668831 -0.505590"/>
    <limit lower="-0.26360" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="0.839194 0.823769 -3.140184"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.056108" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.038610" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
