<?xml version="1.0"?>
<robot name="proc_circle_9000481">
  <link name="post">
    <visual><origin xyz="-0.039284 -0.066415 0.002100" rpy="-1.509970 1.106697 2.661856"/><geometry><cylinder radius="0.024965" length="0.154385"/></geometry></visual>
    <collision><origin xyz="-0.039284 -0.066415 0.002100" rpy="-1.509970 1.106697 2.661856"/><geometry><cylinder radius="0.024965" length="0.154385"/></geometry></collision>
    <inertial><origin xyz="-0.039284 -0.066415 0.002100"/><mass value="0.50000"/><inertia ixx="4.7669e-03" ixy="0" ixz="0" iyy="4.7669e-03" iyz="0" izz="4.7669e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.025160" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.084614 0.084614 0.050319"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025160" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.084614 0.084614 0.050319"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025160"/><mass value="0.30000"/><inertia ixx="2.1479e-04" ixy="0" ixz="0" iyy="2.1479e-04" iyz="0" izz="2.1479e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.005441 0.014937 -0.007124" rpy="-2.057978 0.508416 0.096937"/><geometry><box size="0.014737 0.014737 0.034841"/></geometry></visual>
    <collision><origin xyz="-0.005441 0.014937 -0.007124" rpy="-2.057978 0.508416 0.096937"/><geometry><box size="0.014737 0.014737 0.034841"/></geometry></collision>
    <inertial><origin xyz="-0.005441 0.014937 -0.007124"/><mass value="0.01000"/><inertia ixx="1.2139e-06" ixy="0" ixz="0" iyy="1.2139e-06" iyz="0" izz="1.2139e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.002673 -0.011923 0.003533" rpy="1.284983 -0.171480 0.270618"/><geometry><box size="0.013558 0.013558 0.025439"/></geometry></visual>
    <collision><origin xyz="0.002673 -0.011923 0.003533" rpy="1.284983 -0.171480 0.270618"/><geometry><box size="0.013558 0.013558 0.025439"/></geometry></collision>
    <inertial><origin xyz="0.002673 -0.011923 0.003533"/><mass value="0.01000"/><inertia ixx="6.4712e-07" ixy="0" ixz="0" iyy="6.4712e-07" iyz="0" izz="6.4712e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.003380 0.001520 -0.007172" rpy="-2.974416 -0.448786 0.051590"/><geometry><cylinder radius="0.006190" length="0.016147"/></geometry></visual>
    <collision><origin xyz="0.003380 0.001520 -0.007172" rpy="-2.974416 -0.448786 0.051590"/><geometry><cylinder radius="0.006190" length="0.016147"/></geometry></collision>
    <inertial><origin xyz="0.003380 0.001520 -0.007172"/><mass value="0.01000"/><inertia ixx="1.0428e-06" ixy="0" ixz="0" iyy="1.0428e-06" iyz="0" izz="1.0428e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.006281" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.011200 0.011200 0.012561"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006281" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.011200 0.011200 0.012561"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006281"/><mass value="0.01000"/><inertia ixx="1.5778e-07" ixy="0" ixz="0" iyy="1.5778e-07" iyz="0" izz="1.5778e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.009661 -0.002650 -0.014337" rpy="3.071501 -0.606361 -0.145112"/><geometry><cylinder radius="0.007369" length="0.034980"/></geometry></visual>
    <collision><origin xyz="0.009661 -0.002650 -0.014337" rpy="3.071501 -0.606361 -0.145112"/><geometry><cylinder radius="0.007369" length="0.034980"/></geometry></collision>
    <inertial><origin xyz="0.009661 -0.002650 -0.014337"/><mass value="0.01000"/><inertia ixx="4.8943e-06" ixy="0" ixz="0" iyy="4.8943e-06" iyz="0" izz="4.8943e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.005792 -0.004535 -0.006217" rpy="2.281121 0.142407 1.027921"/><geometry><cylinder radius="0.006779" length="0.019263"/></geometry></visual>
    <collision><origin xyz="0.005792 -0.004535 -0.006217" rpy="2.281121 0.142407 1.027921"/><geometry><cylinder radius="0.006779" length="0.019263"/></geometry></collision>
    <inertial><origin xyz="0.005792 -0.004535 -0.006217"/><mass value="0.01000"/><inertia ixx="1.4843e-06" ixy="0" ixz="0" iyy="1.4843e-06" iyz="0" izz="1.4843e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.008548" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006190" length="0.017096"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.008548" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006190" length="0.017096"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.008548"/><mass value="0.01000"/><inertia ixx="1.1691e-06" ixy="0" ixz="0" iyy="1.1691e-06" iyz="0" izz="1.1691e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.020611" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014737 0.014737 0.041222"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020611" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014737 0.014737 0.041222"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020611"/><mass value="0.01000"/><inertia ixx="1.6992e-06" ixy="0" ixz="0" iyy="1.6992e-06" iyz="0" izz="1.6992e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.011583" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.011583"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011583" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.011583"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011583"/><mass value="0.01000"/><inertia ixx="5.3668e-07" ixy="0" ixz="0" iyy="5.3668e-07" iyz="0" izz="5.3668e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000493 -0.000873 0.002967" rpy="-0.250818 -0.210388 2.971935"/><geometry><sphere radius="0.006263"/></geometry></visual>
    <collision><origin xyz="0.000493 -0.000873 0.002967" rpy="-0.250818 -0.210388 2.971935"/><geometry><sphere radius="0.006263"/></geometry></collision>
    <inertial><origin xyz="0.000493 -0.000873 0.002967"/><mass value="0.00400"/><inertia ixx="6.2768e-08" ixy="0" ixz="0" iyy="6.2768e-08" iyz="0" izz="6.2768e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.014965 0.009017 0.018651" rpy="-0.750901 0.059110 -0.965302"/><geometry><cylinder radius="0.007369" length="0.051112"/></geometry></visual>
    <collision><origin xyz="0.014965 0.009017 0.018651" rpy="-0.750901 0.059110 -0.965302"/><geometry><cylinder radius="0.007369" length="0.051112"/></geometry></collision>
    <inertial><origin xyz="0.014965 0.009017 0.018651"/><mass value="0.01000"/><inertia ixx="1.0450e-05" ixy="0" ixz="0" iyy="1.0450e-05" iyz="0" izz="1.0450e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.007073" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006779" length="0.014147"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007073" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006779" length="0.014147"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007073"/><mass value="0.01000"/><inertia ixx="8.0052e-07" ixy="0" ixz="0" iyy="8.0052e-07" iyz="0" izz="8.0052e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.001018 0.001721 -0.000054" rpy="1.601216 -0.463174 2.593856"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.028887 0.001732 -0.059688" rpy="-1.179463 -0.294621 -1.199715"/>
    <axis xyz="0.869416 0.084544 -0.486795"/>
    <limit lower="-0.16168" upper="0.63337" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.010882 0.029875 -0.014248" rpy="3.056338 0.377043 0.419593"/>
    <axis xyz="-0.949473 -0.263406 -0.170641"/>
    <limit lower="-0.66167" upper="-0.06167" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.005345 -0.023846 0.007067" rpy="-1.918703 -0.396375 -0.138580"/>
    <axis xyz="0.899776 0.046461 0.433872"/>
    <limit lower="-0.12364" upper="0.66990" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.006760 0.003039 -0.014345" rpy="-2.974416 -0.448786 0.051590"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.84254" upper="-0.10371" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-0.80505" offset="-0.25324"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.002268 0.028849 -0.059688" rpy="0.005714 0.610750 -3.097650"/>
    <axis xyz="-0.813091 0.118824 -0.569881"/>
    <limit lower="-0.63337" upper="0.16168" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.019322 -0.005299 -0.028673" rpy="1.049111 0.166947 -0.870933"/>
    <axis xyz="-0.511371 -0.847559 0.141926"/>
    <limit lower="-0.77242" upper="0.15385" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.011584 -0.009071 -0.012434" rpy="2.281121 0.142407 1.027921"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.00489" upper="0.95451" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.028932 0.000612 -0.059688" rpy="3.105464 0.000000 1.591950"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.44943" upper="0.24626" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.041222" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.76408" upper="0.07110" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.02328" offset="-0.23090"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.023166" rpy="-0.286205 -0.158152 -2.922480"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="-0.001722 -0.028887 -0.059688" rpy="-2.866314 0.457810 -0.944412"/>
    <axis xyz="0.568174 -0.820785 -0.059076"/>
    <limit lower="-0.32968" upper="1.09984" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.029930 0.018034 0.037301" rpy="-0.750901 0.059110 -0.965302"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.20477" upper="1.60380" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.19521" offset="0.23926"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.014147" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
