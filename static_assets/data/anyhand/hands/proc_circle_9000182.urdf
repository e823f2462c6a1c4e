<?xml version="1.0"?>
<robot name="proc_circle_9000182">
  <link name="palm">
    <visual><origin xyz="0.011922 0.009036 0.020844" rpy="0.612207 0.120874 2.049308"/><geometry><box size="0.092911 0.092911 0.051313"/></geometry></visual>
    <collision><origin xyz="0.011922 0.009036 0.020844" rpy="0.612207 0.120874 2.049308"/><geometry><box size="0.092911 0.092911 0.051313"/></geometry></collision>
    <inertial><origin xyz="0.011922 0.009036 0.020844"/><mass value="0.30000"/><inertia ixx="2.5897e-04" ixy="0" ixz="0" iyy="2.5897e-04" iyz="0" izz="2.5897e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.046577" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015405 0.015405 0.093155"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.046577" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015405 0.015405 0.093155"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.046577"/><mass value="0.01000"/><inertia ixx="8.6778e-06" ixy="0" ixz="0" iyy="8.6778e-06" iyz="0" izz="8.6778e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.017632" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.015405 0.015405 0.035264"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017632" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.015405 0.015405 0.035264"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017632"/><mass value="0.01000"/><inertia ixx="1.2435e-06" ixy="0" ixz="0" iyy="1.2435e-06" iyz="0" izz="1.2435e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.016533" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007086" length="0.033065"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016533" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007086" length="0.033065"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016533"/><mass value="0.01000"/><inertia ixx="4.3733e-06" ixy="0" ixz="0" iyy="4.3733e-06" iyz="0" izz="4.3733e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.008562" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006470" length="0.017124"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008562" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006470" length="0.017124"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008562"/><mass value="0.01000"/><inertia ixx="1.1729e-06" ixy="0" ixz="0" iyy="1.1729e-06" iyz="0" izz="1.1729e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.994246 0.607092 0.394041"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.030550 0.011810 -0.061016" rpy="2.934684 -0.000000 1.939691"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.38096" upper="1.19570" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.093155" rpy="1.730723 -1.257193 -1.058126"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.031990 -0.007028 -0.061016" rpy="2.863067 -0.000000 -1.354550"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.19186" upper="0.73081" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.035264" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.07124" upper="0.75789" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.033065" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.98272" upper="0.17134" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.017124" rpy="2.984043 -0.202426 -2.047828"/>
  </joint>
</robot>
