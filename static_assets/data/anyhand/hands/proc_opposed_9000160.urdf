<?xml version="1.0"?>
<robot name="proc_opposed_9000160">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014885" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.059148 0.075529 0.029770"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014885" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.059148 0.075529 0.029770"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014885"/><mass value="0.30000"/><inertia ixx="1.7114e-04" ixy="0" ixz="0" iyy="1.7114e-04" iyz="0" izz="1.7114e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.018505 -0.005707 -0.016149" rpy="-2.565614 0.701840 -2.652416"/><geometry><box size="0.016735 0.016735 0.050430"/></geometry></visual>
    <collision><origin xyz="0.018505 -0.005707 -0.016149" rpy="-2.565614 0.701840 -2.652416"/><geometry><box size="0.016735 0.016735 0.050430"/></geometry></collision>
    <inertial><origin xyz="0.018505 -0.005707 -0.016149"/><mass value="0.01000"/><inertia ixx="2.5432e-06" ixy="0" ixz="0" iyy="2.5432e-06" iyz="0" izz="2.5432e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.017556" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007698" length="0.035112"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017556" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007698" length="0.035112"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017556"/><mass value="0.01000"/><inertia ixx="4.9315e-06" ixy="0" ixz="0" iyy="4.9315e-06" iyz="0" izz="4.9315e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.008000 -0.019076 0.007688" rpy="1.159604 -0.512395 0.607708"/><geometry><box size="0.016735 0.016735 0.044135"/></geometry></visual>
    <collision><origin xyz="0.008000 -0.019076 0.007688" rpy="1.159604 -0.512395 0.607708"/><geometry><box size="0.016735 0.016735 0.044135"/></geometry></collision>
    <inertial><origin xyz="0.008000 -0.019076 0.007688"/><mass value="0.01000"/><inertia ixx="1.9479e-06" ixy="0" ixz="0" iyy="1.9479e-06" iyz="0" izz="1.9479e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.021451" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007698" length="0.042902"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021451" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007698" length="0.042902"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021451"/><mass value="0.01000"/><inertia ixx="7.3625e-06" ixy="0" ixz="0" iyy="7.3625e-06" iyz="0" izz="7.3625e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.009169" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014058 0.014058 0.018337"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009169" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014058 0.014058 0.018337"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009169"/><mass value="0.01000"/><inertia ixx="3.3626e-07" ixy="0" ixz="0" iyy="3.3626e-07" iyz="0" izz="3.3626e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.025397 0.040137" rpy="-2.730754 -0.828739 -3.070400"/>
    <axis xyz="-0.674094 -0.358841 -0.645624"/>
    <limit lower="-0.36662" upper="1.01025" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.037010 -0.011415 -0.032298" rpy="-2.565614 0.701840 -2.652416"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01626" upper="1.44219" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.025397 0.040137" rpy="-1.336440 -0.477462 2.507522"/>
    <axis xyz="-0.715525 -0.497657 -0.490266"/>
    <limit lower="-0.99179" upper="0.30111" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.016000 -0.038151 0.015375" rpy="1.159604 -0.512395 0.607708"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.19892" upper="0.47309" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.21588" offset="0.05697"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.042902" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15743" upper="1.05897" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.86348" offset="0.15258"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.018337" rpy="-1.457766 -0.527985 -0.049107"/>
  </joint>
</robot>
