<?xml version="1.0"?>
<robot name="proc_row_9000002">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.123312" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014241" length="0.246624"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.123312" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014241" length="0.246624"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.123312"/><mass value="0.50000"/><inertia ixx="1.2165e-02" ixy="0" ixz="0" iyy="1.2165e-02" iyz="0" izz="1.2165e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.026736 0.018964 0.020826" rpy="0.426546 -0.940921 -1.129227"/><geometry><box size="0.072690 0.027415 0.077671"/></geometry></visual>
    <collision><origin xyz="-0.026736 0.018964 0.020826" rpy="0.426546 -0.940921 -1.129227"/><geometry><box size="0.072690 0.027415 0.077671"/></geometry></collision>
    <inertial><origin xyz="-0.026736 0.018964 0.020826"/><mass value="0.30000"/><inertia ixx="1.8098e-04" ixy="0" ixz="0" iyy="1.8098e-04" iyz="0" izz="1.8098e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.002749 -0.002906 -0.000051" rpy="-1.588842 0.788978 -2.396777"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.002749 -0.002906 -0.000051" rpy="-1.588842 0.788978 -2.396777"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.002749 -0.002906 -0.000051"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010070"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010070"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0281e-07" ixy="0" ixz="0" iyy="2.0281e-07" iyz="0" izz="2.0281e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021917" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010070" length="0.043833"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021917" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010070" length="0.043833"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021917"/><mass value="0.01000"/><inertia ixx="7.6855e-06" ixy="0" ixz="0" iyy="7.6855e-06" iyz="0" izz="7.6855e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.021325" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009264" length="0.042650"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021325" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009264" length="0.042650"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021325"/><mass value="0.01000"/><inertia ixx="7.2759e-06" ixy="0" ixz="0" iyy="7.2759e-06" iyz="0" izz="7.2759e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009154"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009154"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6761e-07" ixy="0" ixz="0" iyy="1.6761e-07" iyz="0" izz="1.6761e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.003792 -0.013720 0.001918" rpy="-1.342070 -0.940921 -3.057928"/><geometry><box size="0.018309 0.018309 0.028726"/></geometry></visual>
    <collision><origin xyz="0.003792 -0.013720 0.001918" rpy="-1.342070 -0.940921 -3.057928"/><geometry><box size="0.018309 0.018309 0.028726"/></geometry></collision>
    <inertial><origin xyz="0.003792 -0.013720 0.001918"/><mass value="0.01000"/><inertia ixx="8.2519e-07" ixy="0" ixz="0" iyy="8.2519e-07" iyz="0" izz="8.2519e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011817" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016844 0.016844 0.023633"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011817" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016844 0.016844 0.023633"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011817"/><mass value="0.01000"/><inertia ixx="5.5854e-07" ixy="0" ixz="0" iyy="5.5854e-07" iyz="0" izz="5.5854e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008732" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015380 0.015380 0.017465"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008732" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015380 0.015380 0.017465"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008732"/><mass value="0.01000"/><inertia ixx="3.0502e-07" ixy="0" ixz="0" iyy="3.0502e-07" iyz="0" izz="3.0502e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.005944" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006957" length="0.011887"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005944" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006957" length="0.011887"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005944"/><mass value="0.01000"/><inertia ixx="5.6522e-07" ixy="0" ixz="0" iyy="5.6522e-07" iyz="0" izz="5.6522e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.414531 -0.087228 0.311828"/><geometry><sphere radius="0.009154"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.414531 -0.087228 0.311828"/><geometry><sphere radius="0.009154"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6761e-07" ixy="0" ixz="0" iyy="1.6761e-07" iyz="0" izz="1.6761e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.007247 -0.027479 -0.016729" rpy="2.527206 0.901005 0.580200"/><geometry><cylinder radius="0.009154" length="0.065953"/></geometry></visual>
    <collision><origin xyz="-0.007247 -0.027479 -0.016729" rpy="2.527206 0.901005 0.580200"/><geometry><cylinder radius="0.009154" length="0.065953"/></geometry></collision>
    <inertial><origin xyz="-0.007247 -0.027479 -0.016729"/><mass value="0.01000"/><inertia ixx="1.7399e-05" ixy="0" ixz="0" iyy="1.7399e-05" iyz="0" izz="1.7399e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009154"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009154"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6761e-07" ixy="0" ixz="0" iyy="1.6761e-07" iyz="0" izz="1.6761e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.028023" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009154" length="0.056046"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.028023" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009154" length="0.056046"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.028023"/><mass value="0.01000"/><inertia ixx="1.2565e-05" ixy="0" ixz="0" iyy="1.2565e-05" iyz="0" izz="1.2565e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.023762" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008422" length="0.047525"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023762" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008422" length="0.047525"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023762"/><mass value="0.01000"/><inertia ixx="9.0344e-06" ixy="0" ixz="0" iyy="9.0344e-06" iyz="0" izz="9.0344e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.572599 -0.540019 1.799995"/><geometry><sphere radius="0.009154"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.572599 -0.540019 1.799995"/><geometry><sphere radius="0.009154"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6761e-07" ixy="0" ixz="0" iyy="1.6761e-07" iyz="0" izz="1.6761e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.024238 -0.035057 -0.004582" rpy="-2.547586 1.441443 2.773632"/><geometry><cylinder radius="0.009154" length="0.085731"/></geometry></visual>
    <collision><origin xyz="0.024238 -0.035057 -0.004582" rpy="-2.547586 1.441443 2.773632"/><geometry><cylinder radius="0.009154" length="0.085731"/></geometry></collision>
    <inertial><origin xyz="0.024238 -0.035057 -0.004582"/><mass value="0.01000"/><inertia ixx="2.9399e-05" ixy="0" ixz="0" iyy="2.9399e-05" iyz="0" izz="2.9399e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.023301 -0.015707" rpy="1.231884 -0.748030 1.220247"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.006718 0.020855 0.015836" rpy="-1.806410 0.551925 0.630701"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.040376 0.002405 -0.025609" rpy="-2.540801 0.321869 1.167340"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.62508" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18681" upper="1.53627" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.043833" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.36676" upper="0.01389" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.74324" offset="-0.17495"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.042650" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.066979 0.053908 0.030562" rpy="0.409584 -0.912243 -1.108015"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.23882" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.431880 -0.267143 -2.225053"/>
    <axis xyz="-0.586983 -0.049225 0.808101"/>
    <limit lower="0.05446" upper="0.65446" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.007583 -0.027440 0.003837" rpy="-1.342070 -0.940921 -3.057928"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.64857" upper="0.04789" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.023633" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72752" upper="-0.02235" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.017465" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85395" upper="-0.06611" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.011887" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.064194 0.045768 0.041549" rpy="2.396892 -0.967101 -0.624656"/>
    <axis xyz="0.284332 -0.693335 -0.662150"/>
    <limit lower="0.00000" upper="0.41335" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.493890 0.344876 -0.633800"/>
    <axis xyz="-0.519227 -0.340329 0.783951"/>
    <limit lower="-1.14608" upper="-0.00240" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.014493 -0.054958 -0.033457" rpy="2.527206 0.901005 0.580200"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.059441 0.039629 0.053242" rpy="0.378139 -0.849840 -1.067274"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.41424" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09847" upper="1.16866" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.056046" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03138" upper="1.34205" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.047525" rpy="2.763586 1.189783 0.342689"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.058435 0.029681 0.063591" rpy="1.291994 0.893065 -0.653986"/>
    <axis xyz="0.115058 -0.501115 0.857698"/>
    <limit lower="0.00000" upper="0.34392" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.335341 0.867323 2.858967"/>
    <axis xyz="-0.120359 0.046401 -0.991645"/>
    <limit lower="0.09076" upper="1.01779" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.048477 -0.070113 -0.009164" rpy="-2.547586 1.441443 2.773632"/>
  </joint>
</robot>
