<?xml version="1.0"?>
<robot name="proc_row_9000536">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.038602" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.077852 0.020321 0.077204"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038602" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.077852 0.020321 0.077204"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038602"/><mass value="0.30000"/><inertia ixx="1.8183e-04" ixy="0" ixz="0" iyy="1.8183e-04" iyz="0" izz="1.8183e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.002291 0.010333 0.011905" rpy="-0.383747 -0.633477 -1.190326"/><geometry><box size="0.014337 0.014337 0.031860"/></geometry></visual>
    <collision><origin xyz="0.002291 0.010333 0.011905" rpy="-0.383747 -0.633477 -1.190326"/><geometry><box size="0.014337 0.014337 0.031860"/></geometry></collision>
    <inertial><origin xyz="0.002291 0.010333 0.011905"/><mass value="0.01000"/><inertia ixx="1.0151e-06" ixy="0" ixz="0" iyy="1.0151e-06" iyz="0" izz="1.0151e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.015131" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013190 0.013190 0.030262"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015131" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013190 0.013190 0.030262"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015131"/><mass value="0.01000"/><inertia ixx="9.1576e-07" ixy="0" ixz="0" iyy="9.1576e-07" iyz="0" izz="9.1576e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.005954" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006022"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005954" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006022"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005954"/><mass value="0.01000"/><inertia ixx="1.4504e-07" ixy="0" ixz="0" iyy="1.4504e-07" iyz="0" izz="1.4504e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.003047" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006093"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003047" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006093"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003047"/><mass value="0.00400"/><inertia ixx="5.9404e-08" ixy="0" ixz="0" iyy="5.9404e-08" iyz="0" izz="5.9404e-08"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006517"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006517"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.4938e-08" ixy="0" ixz="0" iyy="8.4938e-08" iyz="0" izz="8.4938e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007339 -0.026891 0.011757" rpy="1.165816 -0.165405 -0.195970"/><geometry><box size="0.013034 0.013034 0.060505"/></geometry></visual>
    <collision><origin xyz="-0.007339 -0.026891 0.011757" rpy="1.165816 -0.165405 -0.195970"/><geometry><box size="0.013034 0.013034 0.060505"/></geometry></collision>
    <inertial><origin xyz="-0.007339 -0.026891 0.011757"/><mass value="0.01000"/><inertia ixx="3.6608e-06" ixy="0" ixz="0" iyy="3.6608e-06" iyz="0" izz="3.6608e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006517"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006517"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.4938e-08" ixy="0" ixz="0" iyy="8.4938e-08" iyz="0" izz="8.4938e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.030353" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006517" length="0.060707"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030353" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006517" length="0.060707"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030353"/><mass value="0.01000"/><inertia ixx="1.4741e-05" ixy="0" ixz="0" iyy="1.4741e-05" iyz="0" izz="1.4741e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.008672" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008672"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008672" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008672"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008672"/><mass value="0.01000"/><inertia ixx="3.0082e-07" ixy="0" ixz="0" iyy="3.0082e-07" iyz="0" izz="3.0082e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.261514 -0.537150 0.060581"/><geometry><sphere radius="0.006517"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.261514 -0.537150 0.060581"/><geometry><sphere radius="0.006517"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.4938e-08" ixy="0" ixz="0" iyy="8.4938e-08" iyz="0" izz="8.4938e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.021339 0.028789 -0.029520" rpy="-2.440939 0.588504 -1.219979"/><geometry><box size="0.013034 0.013034 0.092857"/></geometry></visual>
    <collision><origin xyz="0.021339 0.028789 -0.029520" rpy="-2.440939 0.588504 -1.219979"/><geometry><box size="0.013034 0.013034 0.092857"/></geometry></collision>
    <inertial><origin xyz="0.021339 0.028789 -0.029520"/><mass value="0.01000"/><inertia ixx="8.6225e-06" ixy="0" ixz="0" iyy="8.6225e-06" iyz="0" izz="8.6225e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000538 -0.001750 0.002078" rpy="-0.403400 -0.616528 2.505008"/><geometry><sphere radius="0.005539"/></geometry></visual>
    <collision><origin xyz="0.000538 -0.001750 0.002078" rpy="-0.403400 -0.616528 2.505008"/><geometry><sphere radius="0.005539"/></geometry></collision>
    <inertial><origin xyz="0.000538 -0.001750 0.002078"/><mass value="0.00400"/><inertia ixx="4.9094e-08" ixy="0" ixz="0" iyy="4.9094e-08" iyz="0" izz="4.9094e-08"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.033070 -0.027218 0.012505" rpy="-0.430493 1.232319 2.927765"/>
    <axis xyz="-0.299304 0.748339 -0.591951"/>
    <limit lower="-1.04420" upper="-0.00090" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.004581 0.020667 0.023811" rpy="-0.383747 -0.633477 -1.190326"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.31161" upper="1.37407" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.92252" offset="0.36078"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.030262" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.50676" upper="-0.33565" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.02666" offset="-0.38473"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.000000 0.000000 0.011908" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.025568 -0.004006 0.085721" rpy="0.000000 -0.070315 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.24941" upper="0.24941" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.158635 0.245044 -0.073994"/>
    <axis xyz="0.967472 -0.192061 0.164652"/>
    <limit lower="-0.00058" upper="1.37899" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.014678 -0.053782 0.023514" rpy="1.165816 -0.165405 -0.195970"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.005927 0.085721" rpy="0.000000 -0.028089 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.29076" upper="0.29076" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12361" upper="1.25695" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.060707" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08767" upper="0.96586" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.017344" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.025568 0.001813 0.085721" rpy="0.270626 0.557494 0.086801"/>
    <axis xyz="-0.073565 -0.972237 0.222133"/>
    <limit lower="-0.41532" upper="0.41532" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.000131 -0.795926 -1.643293"/>
    <axis xyz="0.285852 -0.781110 -0.555118"/>
    <limit lower="-0.10665" upper="1.46435" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="0.042679 0.057578 -0.059041" rpy="2.511546 -0.683799 0.844241"/>
  </joint>
</robot>
