<?xml version="1.0"?>
<robot name="proc_opposed_9000131">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.060901" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019039" length="0.121802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.060901" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019039" length="0.121802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.060901"/><mass value="0.50000"/><inertia ixx="2.9672e-03" ixy="0" ixz="0" iyy="2.9672e-03" iyz="0" izz="2.9672e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000356 0.008987 -0.014322" rpy="2.933756 0.524667 -2.008904"/><geometry><box size="0.040401 0.087735 0.033823"/></geometry></visual>
    <collision><origin xyz="0.000356 0.008987 -0.014322" rpy="2.933756 0.524667 -2.008904"/><geometry><box size="0.040401 0.087735 0.033823"/></geometry></collision>
    <inertial><origin xyz="0.000356 0.008987 -0.014322"/><mass value="0.30000"/><inertia ixx="2.3092e-04" ixy="0" ixz="0" iyy="2.3092e-04" iyz="0" izz="2.3092e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019069" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007275" length="0.038138"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019069" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007275" length="0.038138"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019069"/><mass value="0.01000"/><inertia ixx="5.8182e-06" ixy="0" ixz="0" iyy="5.8182e-06" iyz="0" izz="5.8182e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012631" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013385 0.013385 0.025261"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012631" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013385 0.013385 0.025261"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012631"/><mass value="0.01000"/><inertia ixx="6.3812e-07" ixy="0" ixz="0" iyy="6.3812e-07" iyz="0" izz="6.3812e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.009469 0.006263 0.000909" rpy="1.485616 -0.353736 2.184761"/><geometry><box size="0.012221 0.012221 0.022778"/></geometry></visual>
    <collision><origin xyz="0.009469 0.006263 0.000909" rpy="1.485616 -0.353736 2.184761"/><geometry><box size="0.012221 0.012221 0.022778"/></geometry></collision>
    <inertial><origin xyz="0.009469 0.006263 0.000909"/><mass value="0.01000"/><inertia ixx="5.1883e-07" ixy="0" ixz="0" iyy="5.1883e-07" iyz="0" izz="5.1883e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.009180" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011058 0.011058 0.018360"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009180" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011058 0.011058 0.018360"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009180"/><mass value="0.01000"/><inertia ixx="3.3708e-07" ixy="0" ixz="0" iyy="3.3708e-07" iyz="0" izz="3.3708e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003092" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006183"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003092" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006183"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003092"/><mass value="0.00400"/><inertia ixx="6.1177e-08" ixy="0" ixz="0" iyy="6.1177e-08" iyz="0" izz="6.1177e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.016044 -0.017719 -0.005993" rpy="1.817793 -0.103135 -0.761802"/><geometry><box size="0.014549 0.014549 0.049286"/></geometry></visual>
    <collision><origin xyz="-0.016044 -0.017719 -0.005993" rpy="1.817793 -0.103135 -0.761802"/><geometry><box size="0.014549 0.014549 0.049286"/></geometry></collision>
    <inertial><origin xyz="-0.016044 -0.017719 -0.005993"/><mass value="0.01000"/><inertia ixx="2.4291e-06" ixy="0" ixz="0" iyy="2.4291e-06" iyz="0" izz="2.4291e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.012411 0.016769 0.009439" rpy="1.064644 0.554292 2.220580"/><geometry><box size="0.013385 0.013385 0.045796"/></geometry></visual>
    <collision><origin xyz="0.012411 0.016769 0.009439" rpy="1.064644 0.554292 2.220580"/><geometry><box size="0.013385 0.013385 0.045796"/></geometry></collision>
    <inertial><origin xyz="0.012411 0.016769 0.009439"/><mass value="0.01000"/><inertia ixx="2.0973e-06" ixy="0" ixz="0" iyy="2.0973e-06" iyz="0" izz="2.0973e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.002465 0.000528 0.001790" rpy="0.879641 -0.431328 2.114656"/><geometry><sphere radius="0.006183"/></geometry></visual>
    <collision><origin xyz="0.002465 0.000528 0.001790" rpy="0.879641 -0.431328 2.114656"/><geometry><sphere radius="0.006183"/></geometry></collision>
    <inertial><origin xyz="0.002465 0.000528 0.001790"/><mass value="0.00400"/><inertia ixx="6.1177e-08" ixy="0" ixz="0" iyy="6.1177e-08" iyz="0" izz="6.1177e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.020219 -0.014401 -0.017577" rpy="2.191509 -0.113227 0.871282"/><geometry><cylinder radius="0.007275" length="0.060833"/></geometry></visual>
    <collision><origin xyz="0.020219 -0.014401 -0.017577" rpy="2.191509 -0.113227 0.871282"/><geometry><cylinder radius="0.007275" length="0.060833"/></geometry></collision>
    <inertial><origin xyz="0.020219 -0.014401 -0.017577"/><mass value="0.01000"/><inertia ixx="1.4803e-05" ixy="0" ixz="0" iyy="1.4803e-05" iyz="0" izz="1.4803e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.011588 0.000475 0.005456" rpy="-0.640087 1.011257 2.379707"/><geometry><sphere radius="0.012817"/></geometry></visual>
    <collision><origin xyz="-0.011588 0.000475 0.005456" rpy="-0.640087 1.011257 2.379707"/><geometry><sphere radius="0.012817"/></geometry></collision>
    <inertial><origin xyz="-0.011588 0.000475 0.005456"/><mass value="0.01000"/><inertia ixx="6.5709e-07" ixy="0" ixz="0" iyy="6.5709e-07" iyz="0" izz="6.5709e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.030001 -0.012877 -0.009963" rpy="-1.872941 -0.195634 -1.915713"/><geometry><box size="0.014549 0.014549 0.068268"/></geometry></visual>
    <collision><origin xyz="0.030001 -0.012877 -0.009963" rpy="-1.872941 -0.195634 -1.915713"/><geometry><box size="0.014549 0.014549 0.068268"/></geometry></collision>
    <inertial><origin xyz="0.030001 -0.012877 -0.009963"/><mass value="0.01000"/><inertia ixx="4.6605e-06" ixy="0" ixz="0" iyy="4.6605e-06" iyz="0" izz="4.6605e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.560380 0.021078 0.376046"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.026123 0.040376 -0.026206" rpy="2.796807 0.524667 -2.008904"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.43048" upper="0.48870" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.038138" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77829" upper="0.26678" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.02817" offset="-0.22582"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.025261" rpy="1.426676 -0.981597 2.906750"/>
    <axis xyz="0.540443 -0.766763 -0.346405"/>
    <limit lower="-0.52682" upper="0.65069" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.17225" offset="0.09606"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.018937 0.012526 0.001818" rpy="1.485616 -0.353736 2.184761"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.41665" upper="0.37442" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.75183" offset="0.00077"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.018360" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.032678 0.026385 -0.035149" rpy="1.040332 -0.053412 -1.480748"/>
    <axis xyz="-0.719748 0.686559 -0.102952"/>
    <limit lower="-1.39218" upper="0.30097" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.032089 -0.035437 -0.011986" rpy="-0.067033 0.971466 3.079040"/>
    <axis xyz="0.514427 -0.677000 0.526342"/>
    <limit lower="-1.69927" upper="0.39453" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.17757" offset="-0.00988"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.024821 0.033538 0.018878" rpy="-0.971377 -0.298795 0.251558"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.034494 0.019419 -0.037848" rpy="1.037772 0.288293 0.792229"/>
    <axis xyz="0.639723 0.760256 0.112985"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.040438 -0.028802 -0.035155" rpy="-2.256146 -0.333772 2.907200"/>
    <axis xyz="-0.384050 0.366402 -0.847500"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.023175 0.000950 0.010913" rpy="-0.640087 1.011257 2.379707"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.027940 0.005428 -0.046790" rpy="-0.280142 1.079764 2.430395"/>
    <axis xyz="0.331668 0.923152 -0.194388"/>
    <limit lower="-1.32328" upper="0.49162" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.060001 -0.025753 -0.019927" rpy="-1.872941 -0.195634 -1.915713"/>
  </joint>
</robot>
