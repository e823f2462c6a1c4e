<?xml version="1.0"?>
<robot name="proc_row_9000479">
  <link name="post">
    <visual><origin xyz="0.037040 -0.032564 -0.032559" rpy="-2.157791 0.102631 -2.360027"/><geometry><cylinder radius="0.014179" length="0.118194"/></geometry></visual>
    <collision><origin xyz="0.037040 -0.032564 -0.032559" rpy="-2.157791 0.102631 -2.360027"/><geometry><cylinder radius="0.014179" length="0.118194"/></geometry></collision>
    <inertial><origin xyz="0.037040 -0.032564 -0.032559"/><mass value="0.50000"/><inertia ixx="2.7939e-03" ixy="0" ixz="0" iyy="2.7939e-03" iyz="0" izz="2.7939e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.018926 -0.002893 0.051035" rpy="0.339284 0.119381 -1.744590"/><geometry><cylinder radius="0.033296" length="0.109017"/></geometry></visual>
    <collision><origin xyz="-0.018926 -0.002893 0.051035" rpy="0.339284 0.119381 -1.744590"/><geometry><cylinder radius="0.033296" length="0.109017"/></geometry></collision>
    <inertial><origin xyz="-0.018926 -0.002893 0.051035"/><mass value="0.30000"/><inertia ixx="1.4262e-03" ixy="0" ixz="0" iyy="1.4262e-03" iyz="0" izz="1.4262e-03"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010587"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010587"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2415e-07" ixy="0" ixz="0" iyy="2.2415e-07" iyz="0" izz="2.2415e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.004738 -0.027001 0.001791" rpy="-1.476781 0.803084 3.035637"/><geometry><cylinder radius="0.010587" length="0.054944"/></geometry></visual>
    <collision><origin xyz="-0.004738 -0.027001 0.001791" rpy="-1.476781 0.803084 3.035637"/><geometry><cylinder radius="0.010587" length="0.054944"/></geometry></collision>
    <inertial><origin xyz="-0.004738 -0.027001 0.001791"/><mass value="0.01000"/><inertia ixx="1.2075e-05" ixy="0" ixz="0" iyy="1.2075e-05" iyz="0" izz="1.2075e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.007420" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019479 0.019479 0.014839"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007420" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019479 0.019479 0.014839"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007420"/><mass value="0.01000"/><inertia ixx="3.7944e-07" ixy="0" ixz="0" iyy="3.7944e-07" iyz="0" izz="3.7944e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.005175" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017785 0.017785 0.010350"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005175" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017785 0.017785 0.010350"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005175"/><mass value="0.01000"/><inertia ixx="3.1632e-07" ixy="0" ixz="0" iyy="3.1632e-07" iyz="0" izz="3.1632e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.004499" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008999"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004499" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008999"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004499"/><mass value="0.00400"/><inertia ixx="1.2956e-07" ixy="0" ixz="0" iyy="1.2956e-07" iyz="0" izz="1.2956e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.020367 0.019961 0.015788" rpy="0.980861 -0.514231 -2.028042"/><geometry><cylinder radius="0.009624" length="0.065193"/></geometry></visual>
    <collision><origin xyz="-0.020367 0.019961 0.015788" rpy="0.980861 -0.514231 -2.028042"/><geometry><cylinder radius="0.009624" length="0.065193"/></geometry></collision>
    <inertial><origin xyz="-0.020367 0.019961 0.015788"/><mass value="0.01000"/><inertia ixx="1.7001e-05" ixy="0" ixz="0" iyy="1.7001e-05" iyz="0" izz="1.7001e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.021926" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017708 0.017708 0.043853"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021926" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017708 0.017708 0.043853"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021926"/><mass value="0.01000"/><inertia ixx="1.9231e-06" ixy="0" ixz="0" iyy="1.9231e-06" iyz="0" izz="1.9231e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.020369" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019248 0.019248 0.040737"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020369" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019248 0.019248 0.040737"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020369"/><mass value="0.01000"/><inertia ixx="1.6595e-06" ixy="0" ixz="0" iyy="1.6595e-06" iyz="0" izz="1.6595e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.009829" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008854" length="0.019658"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009829" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008854" length="0.019658"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009829"/><mass value="0.01000"/><inertia ixx="1.5457e-06" ixy="0" ixz="0" iyy="1.5457e-06" iyz="0" izz="1.5457e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.006805" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008084" length="0.013610"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006805" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008084" length="0.013610"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006805"/><mass value="0.01000"/><inertia ixx="7.4098e-07" ixy="0" ixz="0" iyy="7.4098e-07" iyz="0" izz="7.4098e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.013851" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009624" length="0.027702"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013851" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009624" length="0.027702"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013851"/><mass value="0.01000"/><inertia ixx="3.0696e-06" ixy="0" ixz="0" iyy="3.0696e-06" iyz="0" izz="3.0696e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013077" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017708 0.017708 0.026155"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013077" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017708 0.017708 0.026155"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013077"/><mass value="0.01000"/><inertia ixx="6.8408e-07" ixy="0" ixz="0" iyy="6.8408e-07" iyz="0" izz="6.8408e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008656" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008084" length="0.017311"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008656" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008084" length="0.017311"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008656"/><mass value="0.01000"/><inertia ixx="1.1987e-06" ixy="0" ixz="0" iyy="1.1987e-06" iyz="0" izz="1.1987e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000414 -0.002910 -0.006813" rpy="-2.980299 -0.375703 -2.129525"/><geometry><box size="0.014629 0.014629 0.014840"/></geometry></visual>
    <collision><origin xyz="-0.000414 -0.002910 -0.006813" rpy="-2.980299 -0.375703 -2.129525"/><geometry><box size="0.014629 0.014629 0.014840"/></geometry></collision>
    <inertial><origin xyz="-0.000414 -0.002910 -0.006813"/><mass value="0.01000"/><inertia ixx="2.2023e-07" ixy="0" ixz="0" iyy="2.2023e-07" iyz="0" izz="2.2023e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.004090" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008180"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004090" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008180"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004090"/><mass value="0.00400"/><inertia ixx="1.0707e-07" ixy="0" ixz="0" iyy="1.0707e-07" iyz="0" izz="1.0707e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.032901 0.034272 -0.007641" rpy="0.269971 0.891354 -0.375326"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.050064 0.037824 0.004345" rpy="-1.701946 -0.335057 0.533154"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.68065" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.504559 0.173323 2.347736"/>
    <axis xyz="-0.690596 0.073448 -0.719502"/>
    <limit lower="-0.14003" upper="0.79707" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.009475 -0.054002 0.003582" rpy="-1.476781 0.803084 3.035637"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67202" upper="0.04134" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.014839" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09845" upper="0.86046" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="-0.000000 0.000000 0.010350" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.041429 0.007482 0.113911" rpy="0.842400 0.318497 0.292397"/>
    <axis xyz="0.384382 0.781229 -0.491865"/>
    <limit lower="-1.06074" upper="-0.09633" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.040733 0.039923 0.031577" rpy="0.980861 -0.514231 -2.028042"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14393" upper="1.05167" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.041067 -0.006582 0.113248" rpy="0.339058 0.113901 -1.746537"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00852" upper="0.73885" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.040737" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90650" upper="0.02004" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.019658" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06908" upper="1.25825" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-1.17552" offset="0.14264"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.013610" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.045966 -0.019493 0.110700" rpy="0.343965 0.200854 -1.715256"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16609" upper="0.60270" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.027702" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05302" upper="0.75977" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.026155" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76602" upper="0.14757" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.017311" rpy="-2.737880 0.055842 -2.087370"/>
    <axis xyz="-0.493134 -0.788786 0.366927"/>
    <limit lower="-0.01494" upper="0.67486" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="-0.000828 -0.005821 -0.013626" rpy="-2.980299 -0.375703 -2.129525"/>
  </joint>
</robot>
