<?xml version="1.0"?>
<robot name="proc_circle_9000234">
  <link name="post">
    <visual><origin xyz="0.110813 -0.012909 0.009810" rpy="-1.225582 -1.308968 -2.021090"/><geometry><cylinder radius="0.016512" length="0.223986"/></geometry></visual>
    <collision><origin xyz="0.110813 -0.012909 0.009810" rpy="-1.225582 -1.308968 -2.021090"/><geometry><cylinder radius="0.016512" length="0.223986"/></geometry></collision>
    <inertial><origin xyz="0.110813 -0.012909 0.009810"/><mass value="0.50000"/><inertia ixx="1.0034e-02" ixy="0" ixz="0" iyy="1.0034e-02" iyz="0" izz="1.0034e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.016394 0.003980 -0.017044" rpy="-2.363935 0.071853 1.259865"/><geometry><box size="0.105423 0.105423 0.047962"/></geometry></visual>
    <collision><origin xyz="-0.016394 0.003980 -0.017044" rpy="-2.363935 0.071853 1.259865"/><geometry><box size="0.105423 0.105423 0.047962"/></geometry></collision>
    <inertial><origin xyz="-0.016394 0.003980 -0.017044"/><mass value="0.30000"/><inertia ixx="3.3342e-04" ixy="0" ixz="0" iyy="3.3342e-04" iyz="0" izz="3.3342e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007059"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007059"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.9654e-08" ixy="0" ixz="0" iyy="9.9654e-08" iyz="0" izz="9.9654e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.026577" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014118 0.014118 0.053154"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026577" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014118 0.014118 0.053154"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026577"/><mass value="0.01000"/><inertia ixx="2.8253e-06" ixy="0" ixz="0" iyy="2.8253e-06" iyz="0" izz="2.8253e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.009264 -0.010100 -0.018715" rpy="-3.130983 -0.632000 -0.846532"/><geometry><cylinder radius="0.006494" length="0.046393"/></geometry></visual>
    <collision><origin xyz="0.009264 -0.010100 -0.018715" rpy="-3.130983 -0.632000 -0.846532"/><geometry><cylinder radius="0.006494" length="0.046393"/></geometry></collision>
    <inertial><origin xyz="0.009264 -0.010100 -0.018715"/><mass value="0.01000"/><inertia ixx="8.6091e-06" ixy="0" ixz="0" iyy="8.6091e-06" iyz="0" izz="8.6091e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.734544 0.107533 -1.059619"/><geometry><sphere radius="0.007059"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.734544 0.107533 -1.059619"/><geometry><sphere radius="0.007059"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.9654e-08" ixy="0" ixz="0" iyy="9.9654e-08" iyz="0" izz="9.9654e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.018610 -0.031194 -0.037439" rpy="2.404602 0.248657 -0.273108"/><geometry><cylinder radius="0.007059" length="0.104327"/></geometry></visual>
    <collision><origin xyz="-0.018610 -0.031194 -0.037439" rpy="2.404602 0.248657 -0.273108"/><geometry><cylinder radius="0.007059" length="0.104327"/></geometry></collision>
    <inertial><origin xyz="-0.018610 -0.031194 -0.037439"/><mass value="0.01000"/><inertia ixx="4.3537e-05" ixy="0" ixz="0" iyy="4.3537e-05" iyz="0" izz="4.3537e-05"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007059"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007059"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.9654e-08" ixy="0" ixz="0" iyy="9.9654e-08" iyz="0" izz="9.9654e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.026096" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014118 0.014118 0.052191"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.026096" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014118 0.014118 0.052191"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.026096"/><mass value="0.01000"/><inertia ixx="2.7239e-06" ixy="0" ixz="0" iyy="2.7239e-06" iyz="0" izz="2.7239e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.012043 -0.011899 -0.007358" rpy="2.438816 -1.021169 -1.580124"/><geometry><box size="0.012988 0.012988 0.036920"/></geometry></visual>
    <collision><origin xyz="-0.012043 -0.011899 -0.007358" rpy="2.438816 -1.021169 -1.580124"/><geometry><box size="0.012988 0.012988 0.036920"/></geometry></collision>
    <inertial><origin xyz="-0.012043 -0.011899 -0.007358"/><mass value="0.01000"/><inertia ixx="1.3631e-06" ixy="0" ixz="0" iyy="1.3631e-06" iyz="0" izz="1.3631e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007059"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007059"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.9654e-08" ixy="0" ixz="0" iyy="9.9654e-08" iyz="0" izz="9.9654e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.014895 0.007133 -0.001124" rpy="1.767541 1.216081 -1.832636"/><geometry><box size="0.014118 0.014118 0.033107"/></geometry></visual>
    <collision><origin xyz="-0.014895 0.007133 -0.001124" rpy="1.767541 1.216081 -1.832636"/><geometry><box size="0.014118 0.014118 0.033107"/></geometry></collision>
    <inertial><origin xyz="-0.014895 0.007133 -0.001124"/><mass value="0.01000"/><inertia ixx="1.0961e-06" ixy="0" ixz="0" iyy="1.0961e-06" iyz="0" izz="1.0961e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013321" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012988 0.012988 0.026642"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013321" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012988 0.012988 0.026642"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013321"/><mass value="0.01000"/><inertia ixx="7.0978e-07" ixy="0" ixz="0" iyy="7.0978e-07" iyz="0" izz="7.0978e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012163" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011859 0.011859 0.024326"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012163" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011859 0.011859 0.024326"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012163"/><mass value="0.01000"/><inertia ixx="5.9174e-07" ixy="0" ixz="0" iyy="5.9174e-07" iyz="0" izz="5.9174e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.001311 -0.005268 0.007755" rpy="-0.471598 -0.403739 2.241306"/><geometry><sphere radius="0.009467"/></geometry></visual>
    <collision><origin xyz="-0.001311 -0.005268 0.007755" rpy="-0.471598 -0.403739 2.241306"/><geometry><sphere radius="0.009467"/></geometry></collision>
    <inertial><origin xyz="-0.001311 -0.005268 0.007755"/><mass value="0.01000"/><inertia ixx="3.5849e-07" ixy="0" ixz="0" iyy="3.5849e-07" iyz="0" izz="3.5849e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.001955 0.000472 -0.002226" rpy="2.446957 -0.262360 1.505676"/><geometry><sphere radius="0.006000"/></geometry></visual>
    <collision><origin xyz="0.001955 0.000472 -0.002226" rpy="2.446957 -0.262360 1.505676"/><geometry><sphere radius="0.006000"/></geometry></collision>
    <inertial><origin xyz="0.001955 0.000472 -0.002226"/><mass value="0.00400"/><inertia ixx="5.7600e-08" ixy="0" ixz="0" iyy="5.7600e-08" iyz="0" izz="5.7600e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001979 0.000231 -0.000175" rpy="0.581419 0.530745 0.443877"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.031742 0.048391 -0.038399" rpy="2.873558 -0.777397 3.010641"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.45560" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.28559" upper="1.58611" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.053154" rpy="-2.646705 -0.410811 -0.948230"/>
    <axis xyz="-0.534605 0.604318 -0.590760"/>
    <limit lower="-1.56737" upper="-0.03882" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.018527 -0.020200 -0.037430" rpy="-3.130983 -0.632000 -0.846532"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.014241 -0.005303 -0.067770" rpy="-2.323603 1.144714 0.630251"/>
    <axis xyz="-0.623536 -0.258420 -0.737850"/>
    <limit lower="-0.31472" upper="0.31472" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.044048 0.343131 -1.349466"/>
    <axis xyz="-0.933321 0.261429 0.246103"/>
    <limit lower="-1.45856" upper="0.26669" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.046549 -0.029419 -0.042325" rpy="-3.104429 0.778216 -0.147449"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.29777" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.05542" upper="0.43648" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.052191" rpy="-2.124599 0.710720 -1.577225"/>
    <axis xyz="0.004872 0.522347 -0.852719"/>
    <limit lower="-1.27804" upper="0.08085" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.024086 -0.023799 -0.014716" rpy="2.438816 -1.021169 -1.580124"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.066289 0.016428 -0.012632" rpy="2.285653 -0.005785 -1.814790"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.37446" upper="0.37446" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.727066 1.119380 -1.778380"/>
    <axis xyz="-0.089907 -0.335485 -0.937745"/>
    <limit lower="-0.42596" upper="0.64281" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.029790 0.014266 -0.002248" rpy="1.767541 1.216081 -1.832636"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15216" upper="0.65480" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.026642" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13556" upper="0.58257" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.000000 0.000000 0.024326" rpy="-0.596710 0.138931 -2.185828"/>
    <axis xyz="0.571425 -0.720510 -0.392859"/>
    <limit lower="-0.78459" upper="-0.10515" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="-0.80687" offset="-0.26453"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_pad"/>
    <origin xyz="-0.002622 -0.010537 0.015511" rpy="2.478048 -0.245255 -2.434598"/>
  </joint>
</robot>
