<?xml version="1.0"?>
<robot name="proc_opposed_9000401">
  <link name="post">
    <visual><origin xyz="-0.014475 -0.025637 -0.018839" rpy="2.296944 0.623675 -0.035552"/><geometry><cylinder radius="0.019079" length="0.069905"/></geometry></visual>
    <collision><origin xyz="-0.014475 -0.025637 -0.018839" rpy="2.296944 0.623675 -0.035552"/><geometry><cylinder radius="0.019079" length="0.069905"/></geometry></collision>
    <inertial><origin xyz="-0.014475 -0.025637 -0.018839"/><mass value="0.50000"/><inertia ixx="9.7734e-04" ixy="0" ixz="0" iyy="9.7734e-04" iyz="0" izz="9.7734e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.008863 -0.008452 -0.007306" rpy="2.114312 0.136443 -0.727134"/><geometry><box size="0.078669 0.076955 0.028521"/></geometry></visual>
    <collision><origin xyz="-0.008863 -0.008452 -0.007306" rpy="2.114312 0.136443 -0.727134"/><geometry><box size="0.078669 0.076955 0.028521"/></geometry></collision>
    <inertial><origin xyz="-0.008863 -0.008452 -0.007306"/><mass value="0.30000"/><inertia ixx="1.8566e-04" ixy="0" ixz="0" iyy="1.8566e-04" iyz="0" izz="1.8566e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.035617 0.014845 0.010626" rpy="0.902403 -1.128072 2.585441"/><geometry><cylinder radius="0.009134" length="0.080047"/></geometry></visual>
    <collision><origin xyz="0.035617 0.014845 0.010626" rpy="0.902403 -1.128072 2.585441"/><geometry><cylinder radius="0.009134" length="0.080047"/></geometry></collision>
    <inertial><origin xyz="0.035617 0.014845 0.010626"/><mass value="0.01000"/><inertia ixx="2.5630e-05" ixy="0" ixz="0" iyy="2.5630e-05" iyz="0" izz="2.5630e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016908" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009134" length="0.033816"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016908" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009134" length="0.033816"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016908"/><mass value="0.01000"/><inertia ixx="4.5742e-06" ixy="0" ixz="0" iyy="4.5742e-06" iyz="0" izz="4.5742e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013896" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016807 0.016807 0.027793"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013896" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016807 0.016807 0.027793"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013896"/><mass value="0.01000"/><inertia ixx="7.7245e-07" ixy="0" ixz="0" iyy="7.7245e-07" iyz="0" izz="7.7245e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.007154 -0.008423 -0.004827" rpy="-2.042479 -0.492870 2.674296"/><geometry><box size="0.015345 0.015345 0.024118"/></geometry></visual>
    <collision><origin xyz="-0.007154 -0.008423 -0.004827" rpy="-2.042479 -0.492870 2.674296"/><geometry><box size="0.015345 0.015345 0.024118"/></geometry></collision>
    <inertial><origin xyz="-0.007154 -0.008423 -0.004827"/><mass value="0.01000"/><inertia ixx="5.8170e-07" ixy="0" ixz="0" iyy="5.8170e-07" iyz="0" izz="5.8170e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.008219" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013884 0.013884 0.016437"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008219" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013884 0.013884 0.016437"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008219"/><mass value="0.01000"/><inertia ixx="2.7019e-07" ixy="0" ixz="0" iyy="2.7019e-07" iyz="0" izz="2.7019e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.045930" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018268 0.018268 0.091860"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.045930" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018268 0.018268 0.091860"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.045930"/><mass value="0.01000"/><inertia ixx="8.4383e-06" ixy="0" ixz="0" iyy="8.4383e-06" iyz="0" izz="8.4383e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003882" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007764"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003882" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007764"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003882"/><mass value="0.00400"/><inertia ixx="9.6449e-08" ixy="0" ixz="0" iyy="9.6449e-08" iyz="0" izz="9.6449e-08"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.656920 0.591728 2.394608"/>
    <axis xyz="-0.184533 -0.779020 0.599229"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.000278 0.001249 0.001537" rpy="-2.806202 0.158999 -0.693628"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.050545 -0.018001 0.004736" rpy="-1.540493 0.165516 -2.704298"/>
    <axis xyz="-0.363840 0.226163 0.903588"/>
    <limit lower="-0.27978" upper="1.61962" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.071235 0.029691 0.021252" rpy="0.902403 -1.128072 2.585441"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.011761 -0.052509 -0.002391" rpy="2.062146 0.136443 -0.727134"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.27978" upper="1.61962" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.033816" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10840" upper="0.49160" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.027793" rpy="-2.091225 0.635066 -2.926770"/>
    <axis xyz="0.786528 -0.396859 -0.473156"/>
    <limit lower="-0.63679" upper="0.13322" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.014308 -0.016846 -0.009655" rpy="-2.042479 -0.492870 2.674296"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13968" upper="-0.19468" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="1.09739" offset="-0.39087"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.016437" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.018137 -0.011750 -0.041807" rpy="-2.186740 -0.136443 2.414459"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.27978" upper="1.61962" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.091860" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
