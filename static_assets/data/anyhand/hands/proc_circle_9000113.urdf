<?xml version="1.0"?>
<robot name="proc_circle_9000113">
  <link name="palm">
    <visual><origin xyz="-0.009156 0.016547 0.005175" rpy="0.821948 -1.172676 -1.927767"/><geometry><box size="0.097016 0.097016 0.039213"/></geometry></visual>
    <collision><origin xyz="-0.009156 0.016547 0.005175" rpy="0.821948 -1.172676 -1.927767"/><geometry><box size="0.097016 0.097016 0.039213"/></geometry></collision>
    <inertial><origin xyz="-0.009156 0.016547 0.005175"/><mass value="0.30000"/><inertia ixx="2.8237e-04" ixy="0" ixz="0" iyy="2.8237e-04" iyz="0" izz="2.8237e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.040012" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007770" length="0.080024"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.040012" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007770" length="0.080024"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.040012"/><mass value="0.01000"/><inertia ixx="2.5615e-05" ixy="0" ixz="0" iyy="2.5615e-05" iyz="0" izz="2.5615e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.005409 -0.011375 -0.006304" rpy="2.390844 0.912025 0.259239"/><geometry><box size="0.014297 0.014297 0.028171"/></geometry></visual>
    <collision><origin xyz="-0.005409 -0.011375 -0.006304" rpy="2.390844 0.912025 0.259239"/><geometry><box size="0.014297 0.014297 0.028171"/></geometry></collision>
    <inertial><origin xyz="-0.005409 -0.011375 -0.006304"/><mass value="0.01000"/><inertia ixx="7.9360e-07" ixy="0" ixz="0" iyy="7.9360e-07" iyz="0" izz="7.9360e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.022617" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007770" length="0.045234"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022617" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007770" length="0.045234"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022617"/><mass value="0.01000"/><inertia ixx="8.1846e-06" ixy="0" ixz="0" iyy="8.1846e-06" iyz="0" izz="8.1846e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.012830 0.012559 -0.003681" rpy="-2.007974 1.076538 -1.186360"/><geometry><box size="0.014297 0.014297 0.036654"/></geometry></visual>
    <collision><origin xyz="0.012830 0.012559 -0.003681" rpy="-2.007974 1.076538 -1.186360"/><geometry><box size="0.014297 0.014297 0.036654"/></geometry></collision>
    <inertial><origin xyz="0.012830 0.012559 -0.003681"/><mass value="0.01000"/><inertia ixx="1.3435e-06" ixy="0" ixz="0" iyy="1.3435e-06" iyz="0" izz="1.3435e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.007500" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007500"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007500" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007500"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007500"/><mass value="0.01000"/><inertia ixx="2.2499e-07" ixy="0" ixz="0" iyy="2.2499e-07" iyz="0" izz="2.2499e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.041169" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015541 0.015541 0.082338"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.041169" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015541 0.015541 0.082338"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.041169"/><mass value="0.01000"/><inertia ixx="6.7796e-06" ixy="0" ixz="0" iyy="6.7796e-06" iyz="0" izz="6.7796e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.008536 -0.004865 0.005901" rpy="1.003719 0.288963 -1.232263"/><geometry><box size="0.014297 0.014297 0.022922"/></geometry></visual>
    <collision><origin xyz="-0.008536 -0.004865 0.005901" rpy="1.003719 0.288963 -1.232263"/><geometry><box size="0.014297 0.014297 0.022922"/></geometry></collision>
    <inertial><origin xyz="-0.008536 -0.004865 0.005901"/><mass value="0.01000"/><inertia ixx="5.2540e-07" ixy="0" ixz="0" iyy="5.2540e-07" iyz="0" izz="5.2540e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.040395 0.041026 -0.017067" rpy="-1.305018 0.444312 0.636061"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.080024" rpy="-2.076871 0.394104 0.875236"/>
    <axis xyz="-0.591691 -0.156920 0.790745"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.031594 0.027002 0.043345" rpy="1.145963 0.416489 -2.757517"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.045234" rpy="1.855899 -0.775458 -1.319006"/>
    <axis xyz="0.177910 -0.439754 -0.880321"/>
    <limit lower="-0.14997" upper="1.06631" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.025659 0.025118 -0.007362" rpy="-2.007974 1.076538 -1.186360"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.52471" upper="0.03610" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-1.20105" offset="-0.19402"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.015000" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.007593 0.058014 0.013521" rpy="-0.094583 -1.303125 -1.132345"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.082338" rpy="-0.689469 0.840184 1.073523"/>
    <axis xyz="-0.318335 0.904136 0.284958"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
</robot>
