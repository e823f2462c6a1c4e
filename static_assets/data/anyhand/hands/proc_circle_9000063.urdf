<?xml version="1.0"?>
<robot name="proc_circle_9000063">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010912" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053679" length="0.021823"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010912" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053679" length="0.021823"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010912"/><mass value="0.30000"/><inertia ixx="3.4578e-04" ixy="0" ixz="0" iyy="3.4578e-04" iyz="0" izz="3.4578e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.007342 0.009770 -0.021087" rpy="-2.667550 0.235386 -1.071097"/><geometry><cylinder radius="0.007521" length="0.048744"/></geometry></visual>
    <collision><origin xyz="0.007342 0.009770 -0.021087" rpy="-2.667550 0.235386 -1.071097"/><geometry><cylinder radius="0.007521" length="0.048744"/></geometry></collision>
    <inertial><origin xyz="0.007342 0.009770 -0.021087"/><mass value="0.01000"/><inertia ixx="9.5041e-06" ixy="0" ixz="0" iyy="9.5041e-06" iyz="0" izz="9.5041e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.015334 0.003055 0.004540" rpy="-1.225899 -0.601002 1.173700"/><geometry><cylinder radius="0.006919" length="0.032563"/></geometry></visual>
    <collision><origin xyz="-0.015334 0.003055 0.004540" rpy="-1.225899 -0.601002 1.173700"/><geometry><cylinder radius="0.006919" length="0.032563"/></geometry></collision>
    <inertial><origin xyz="-0.015334 0.003055 0.004540"/><mass value="0.01000"/><inertia ixx="4.2415e-06" ixy="0" ixz="0" iyy="4.2415e-06" iyz="0" izz="4.2415e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.001685 0.008002 -0.004887" rpy="-2.117837 0.166158 0.107209"/><geometry><sphere radius="0.009526"/></geometry></visual>
    <collision><origin xyz="-0.001685 0.008002 -0.004887" rpy="-2.117837 0.166158 0.107209"/><geometry><sphere radius="0.009526"/></geometry></collision>
    <inertial><origin xyz="-0.001685 0.008002 -0.004887"/><mass value="0.01000"/><inertia ixx="3.6301e-07" ixy="0" ixz="0" iyy="3.6301e-07" iyz="0" izz="3.6301e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.019041" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007521" length="0.038082"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019041" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007521" length="0.038082"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019041"/><mass value="0.01000"/><inertia ixx="5.8008e-06" ixy="0" ixz="0" iyy="5.8008e-06" iyz="0" izz="5.8008e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018973" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006919" length="0.037947"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018973" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006919" length="0.037947"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018973"/><mass value="0.01000"/><inertia ixx="5.7599e-06" ixy="0" ixz="0" iyy="5.7599e-06" iyz="0" izz="5.7599e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.131730 0.018679 0.002423" rpy="-2.127875 0.727078 -0.334811"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.028565 0.028227 -0.031344" rpy="-0.493915 0.404163 -2.893596"/>
    <axis xyz="-0.465949 0.853523 0.233218"/>
    <limit lower="-0.88090" upper="0.27866" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.014684 0.019540 -0.042173" rpy="-1.617199 -0.906761 -1.647006"/>
    <axis xyz="-0.318973 -0.760592 -0.565469"/>
    <limit lower="-0.73876" upper="-0.01740" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.030669 0.006111 0.009080" rpy="1.037709 -0.607668 0.933668"/>
    <axis xyz="-0.980565 -0.105530 0.165395"/>
    <limit lower="-0.64883" upper="0.18747" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.003371 0.016004 -0.009774" rpy="-2.117837 0.166158 0.107209"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.035637 -0.018512 -0.031344" rpy="2.850851 -0.000000 -1.091716"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.88090" upper="0.27866" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.038082" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.14585" upper="-0.03677" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.037947" rpy="1.152419 0.221626 -2.663389"/>
  </joint>
</robot>
