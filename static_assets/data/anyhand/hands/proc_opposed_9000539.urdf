<?xml version="1.0"?>
<robot name="proc_opposed_9000539">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.079804" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019969" length="0.159608"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.079804" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019969" length="0.159608"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.079804"/><mass value="0.50000"/><inertia ixx="5.0949e-03" ixy="0" ixz="0" iyy="5.0949e-03" iyz="0" izz="5.0949e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.022835" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.044573 0.092079 0.045669"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022835" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.044573 0.092079 0.045669"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022835"/><mass value="0.30000"/><inertia ixx="2.5436e-04" ixy="0" ixz="0" iyy="2.5436e-04" iyz="0" izz="2.5436e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019145" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009100" length="0.038290"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019145" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009100" length="0.038290"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019145"/><mass value="0.01000"/><inertia ixx="5.8644e-06" ixy="0" ixz="0" iyy="5.8644e-06" iyz="0" izz="5.8644e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000695 -0.014363 -0.011044" rpy="-2.346651 0.516115 2.739038"/><geometry><cylinder radius="0.008372" length="0.036262"/></geometry></visual>
    <collision><origin xyz="0.000695 -0.014363 -0.011044" rpy="-2.346651 0.516115 2.739038"/><geometry><cylinder radius="0.008372" length="0.036262"/></geometry></collision>
    <inertial><origin xyz="0.000695 -0.014363 -0.011044"/><mass value="0.01000"/><inertia ixx="5.2598e-06" ixy="0" ixz="0" iyy="5.2598e-06" iyz="0" izz="5.2598e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.005665" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007644" length="0.011330"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005665" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007644" length="0.011330"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005665"/><mass value="0.01000"/><inertia ixx="5.1352e-07" ixy="0" ixz="0" iyy="5.1352e-07" iyz="0" izz="5.1352e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003868" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007735"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003868" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007735"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003868"/><mass value="0.00400"/><inertia ixx="9.5738e-08" ixy="0" ixz="0" iyy="9.5738e-08" iyz="0" izz="9.5738e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.021475 -0.030240 0.014574" rpy="1.042926 0.758207 -0.998824"/><geometry><cylinder radius="0.009100" length="0.079700"/></geometry></visual>
    <collision><origin xyz="-0.021475 -0.030240 0.014574" rpy="1.042926 0.758207 -0.998824"/><geometry><cylinder radius="0.009100" length="0.079700"/></geometry></collision>
    <inertial><origin xyz="-0.021475 -0.030240 0.014574"/><mass value="0.01000"/><inertia ixx="2.5408e-05" ixy="0" ixz="0" iyy="2.5408e-05" iyz="0" izz="2.5408e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013721" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008372" length="0.027442"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013721" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008372" length="0.027442"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013721"/><mass value="0.01000"/><inertia ixx="3.0123e-06" ixy="0" ixz="0" iyy="3.0123e-06" iyz="0" izz="3.0123e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.042390 0.014233 -0.023434" rpy="-2.430578 -0.911413 1.989341"/><geometry><box size="0.018201 0.018201 0.100968"/></geometry></visual>
    <collision><origin xyz="-0.042390 0.014233 -0.023434" rpy="-2.430578 -0.911413 1.989341"/><geometry><box size="0.018201 0.018201 0.100968"/></geometry></collision>
    <inertial><origin xyz="-0.042390 0.014233 -0.023434"/><mass value="0.01000"/><inertia ixx="1.0195e-05" ixy="0" ixz="0" iyy="1.0195e-05" iyz="0" izz="1.0195e-05"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.029680" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009100" length="0.059360"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.029680" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009100" length="0.059360"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.029680"/><mass value="0.01000"/><inertia ixx="1.4094e-05" ixy="0" ixz="0" iyy="1.4094e-05" iyz="0" izz="1.4094e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.011080" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008372" length="0.022161"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011080" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008372" length="0.022161"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011080"/><mass value="0.01000"/><inertia ixx="1.9644e-06" ixy="0" ixz="0" iyy="1.9644e-06" iyz="0" izz="1.9644e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.007116 0.004521 0.002462" rpy="1.271163 -0.318835 -2.040276"/><geometry><box size="0.015289 0.015289 0.017566"/></geometry></visual>
    <collision><origin xyz="-0.007116 0.004521 0.002462" rpy="1.271163 -0.318835 -2.040276"/><geometry><box size="0.015289 0.015289 0.017566"/></geometry></collision>
    <inertial><origin xyz="-0.007116 0.004521 0.002462"/><mass value="0.01000"/><inertia ixx="3.0855e-07" ixy="0" ixz="0" iyy="3.0855e-07" iyz="0" izz="3.0855e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.014316" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018201 0.018201 0.028631"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014316" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018201 0.018201 0.028631"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014316"/><mass value="0.01000"/><inertia ixx="8.1976e-07" ixy="0" ixz="0" iyy="8.1976e-07" iyz="0" izz="8.1976e-07"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.014099" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008372" length="0.028197"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014099" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008372" length="0.028197"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014099"/><mass value="0.01000"/><inertia ixx="3.1804e-06" ixy="0" ixz="0" iyy="3.1804e-06" iyz="0" izz="3.1804e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.004535" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007644"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004535" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007644"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004535"/><mass value="0.01000"/><inertia ixx="2.3375e-07" ixy="0" ixz="0" iyy="2.3375e-07" iyz="0" izz="2.3375e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.826400 0.209332 -2.205572"/>
    <axis xyz="-0.580052 -0.727337 0.366771"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.407117 0.261910 -0.727273"/>
    <axis xyz="-0.957229 -0.170292 -0.233910"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.000571 0.001372 0.001339" rpy="-0.811338 -0.236097 0.176059"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.009186 0.032939 0.056770" rpy="-0.195201 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.37263" upper="0.80415" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.038290" rpy="-2.226292 -0.038342 2.499437"/>
    <axis xyz="-0.800218 0.340739 -0.493505"/>
    <limit lower="0.00000" upper="0.75769" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.001390 -0.028726 -0.022088" rpy="-2.346651 0.516115 2.739038"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.88506" upper="0.11606" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.011330" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.032939 0.056770" rpy="-1.201036 0.684486 1.038766"/>
    <axis xyz="-0.393015 0.610505 0.687620"/>
    <limit lower="-1.65325" upper="0.34217" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.042951 -0.060479 0.029148" rpy="1.042926 0.758207 -0.998824"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.38948" upper="1.68813" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.99107" offset="-0.00036"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.027442" rpy="2.455194 -0.459008 -0.099085"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.009186 0.032939 0.056770" rpy="2.640110 1.039775 2.084810"/>
    <axis xyz="-0.248992 0.559748 0.790370"/>
    <limit lower="-0.43328" upper="1.09214" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.009186 -0.032939 0.056770" rpy="-0.020534 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.20973" upper="0.38183" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.059360" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03478" upper="1.22410" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 -0.000000 0.022161" rpy="1.072189 0.944509 2.393467"/>
    <axis xyz="0.429620 0.846858 -0.313461"/>
    <limit lower="-0.94889" upper="0.04997" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.014232 0.009042 0.004924" rpy="-3.021206 0.730130 -2.244057"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.009186 -0.032939 0.056770" rpy="-0.080855 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11720" upper="0.45898" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.028631" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94564" upper="0.00415" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.028197" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04950" upper="-0.05964" effort="2" velocity="4"/>
    <mimic joint="f4_j2" multiplier="0.93691" offset="-0.11352"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.009071" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
