<?xml version="1.0"?>
<robot name="proc_circle_9000090">
  <link name="palm">
    <visual><origin xyz="-0.016015 0.010095 0.003734" rpy="1.349423 -0.492234 -2.027247"/><geometry><box size="0.108811 0.108811 0.038591"/></geometry></visual>
    <collision><origin xyz="-0.016015 0.010095 0.003734" rpy="1.349423 -0.492234 -2.027247"/><geometry><box size="0.108811 0.108811 0.038591"/></geometry></collision>
    <inertial><origin xyz="-0.016015 0.010095 0.003734"/><mass value="0.30000"/><inertia ixx="3.5520e-04" ixy="0" ixz="0" iyy="3.5520e-04" iyz="0" izz="3.5520e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.023262" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017115 0.017115 0.046523"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023262" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017115 0.017115 0.046523"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023262"/><mass value="0.01000"/><inertia ixx="2.1644e-06" ixy="0" ixz="0" iyy="2.1644e-06" iyz="0" izz="2.1644e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.018337" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007873" length="0.036673"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.018337" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007873" length="0.036673"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.018337"/><mass value="0.01000"/><inertia ixx="5.3797e-06" ixy="0" ixz="0" iyy="5.3797e-06" iyz="0" izz="5.3797e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.025339" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008557" length="0.050677"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025339" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008557" length="0.050677"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025339"/><mass value="0.01000"/><inertia ixx="1.0273e-05" ixy="0" ixz="0" iyy="1.0273e-05" iyz="0" izz="1.0273e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.020251" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007873" length="0.040502"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020251" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007873" length="0.040502"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020251"/><mass value="0.01000"/><inertia ixx="6.5616e-06" ixy="0" ixz="0" iyy="6.5616e-06" iyz="0" izz="6.5616e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.013537 -0.016466 -0.003449" rpy="-2.977913 -1.408195 -2.424700"/><geometry><box size="0.017115 0.017115 0.043186"/></geometry></visual>
    <collision><origin xyz="-0.013537 -0.016466 -0.003449" rpy="-2.977913 -1.408195 -2.424700"/><geometry><box size="0.017115 0.017115 0.043186"/></geometry></collision>
    <inertial><origin xyz="-0.013537 -0.016466 -0.003449"/><mass value="0.01000"/><inertia ixx="1.8650e-06" ixy="0" ixz="0" iyy="1.8650e-06" iyz="0" izz="1.8650e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.019834" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015746 0.015746 0.039667"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019834" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015746 0.015746 0.039667"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019834"/><mass value="0.01000"/><inertia ixx="1.5735e-06" ixy="0" ixz="0" iyy="1.5735e-06" iyz="0" izz="1.5735e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.004590 -0.001363 0.009270" rpy="0.440409 -0.188909 -0.902924"/><geometry><box size="0.014377 0.014377 0.020867"/></geometry></visual>
    <collision><origin xyz="-0.004590 -0.001363 0.009270" rpy="0.440409 -0.188909 -0.902924"/><geometry><box size="0.014377 0.014377 0.020867"/></geometry></collision>
    <inertial><origin xyz="-0.004590 -0.001363 0.009270"/><mass value="0.01000"/><inertia ixx="4.3543e-07" ixy="0" ixz="0" iyy="4.3543e-07" iyz="0" izz="4.3543e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.040369" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017115 0.017115 0.080739"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.040369" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017115 0.017115 0.080739"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.040369"/><mass value="0.01000"/><inertia ixx="6.5187e-06" ixy="0" ixz="0" iyy="6.5187e-06" iyz="0" izz="6.5187e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="-0.009608 -0.002187 -0.014742" rpy="2.557336 0.081173 -1.224992"/><geometry><box size="0.017115 0.017115 0.035465"/></geometry></visual>
    <collision><origin xyz="-0.009608 -0.002187 -0.014742" rpy="2.557336 0.081173 -1.224992"/><geometry><box size="0.017115 0.017115 0.035465"/></geometry></collision>
    <inertial><origin xyz="-0.009608 -0.002187 -0.014742"/><mass value="0.01000"/><inertia ixx="1.2578e-06" ixy="0" ixz="0" iyy="1.2578e-06" iyz="0" izz="1.2578e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.015739 0.000043 0.002695" rpy="1.386768 -0.396762 -1.501714"/><geometry><cylinder radius="0.007873" length="0.031936"/></geometry></visual>
    <collision><origin xyz="-0.015739 0.000043 0.002695" rpy="1.386768 -0.396762 -1.501714"/><geometry><cylinder radius="0.007873" length="0.031936"/></geometry></collision>
    <inertial><origin xyz="-0.015739 0.000043 0.002695"/><mass value="0.01000"/><inertia ixx="4.0797e-06" ixy="0" ixz="0" iyy="4.0797e-06" iyz="0" izz="4.0797e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.008126 0.000666 0.002470" rpy="1.052524 0.945568 -2.085657"/><geometry><cylinder radius="0.007188" length="0.017038"/></geometry></visual>
    <collision><origin xyz="-0.008126 0.000666 0.002470" rpy="1.052524 0.945568 -2.085657"/><geometry><cylinder radius="0.007188" length="0.017038"/></geometry></collision>
    <inertial><origin xyz="-0.008126 0.000666 0.002470"/><mass value="0.01000"/><inertia ixx="1.1612e-06" ixy="0" ixz="0" iyy="1.1612e-06" iyz="0" izz="1.1612e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.031178 0.026667 0.048169" rpy="1.292224 -0.146638 -2.104078"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.44672" upper="1.29999" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.046523" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.54116" upper="0.48700" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.10388" offset="-0.05612"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.036673" rpy="1.681458 -1.326426 0.788371"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.018575 0.056308 0.022087" rpy="0.865765 -1.191563 -1.615491"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.40047" upper="0.40141" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.050677" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05099" upper="0.24831" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.66558" offset="-0.06886"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.040502" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.040644 0.039742 -0.027786" rpy="-1.086710 -0.807978 -1.154624"/>
    <axis xyz="-0.122038 -0.106366 0.986810"/>
    <limit lower="-0.32139" upper="1.01807" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.027073 -0.032932 -0.006898" rpy="-2.977913 -1.408195 -2.424700"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07762" upper="0.94761" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.039667" rpy="-0.146001 0.455505 0.826624"/>
    <axis xyz="-0.608299 0.771173 -0.187788"/>
    <limit lower="-0.91454" upper="-0.01764" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.060619 0.004290 -0.017617" rpy="-1.314733 0.784521 1.206560"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.61416" upper="0.16758" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.080739" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.059048 -0.007650 0.021408" rpy="1.476451 0.708310 0.442380"/>
    <axis xyz="-0.337837 0.937706 0.081083"/>
    <limit lower="-1.02502" upper="0.45423" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.019217 -0.004374 -0.029485" rpy="0.721755 -1.120296 0.025459"/>
    <axis xyz="0.063665 -0.920117 0.386434"/>
    <limit lower="-0.10424" upper="0.75431" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.031478 0.000086 0.005390" rpy="-1.368934 0.197168 0.306250"/>
    <axis xyz="0.288201 0.509407 0.810829"/>
    <limit lower="-1.12639" upper="-0.13152" effort="2" velocity="4"/>
    <mimic joint="f4_j2" multiplier="-1.04232" offset="-0.29017"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_tip"/>
    <origin xyz="-0.016252 0.001332 0.004940" rpy="2.617112 0.237017 2.597330"/>
  </joint>
</robot>
