<?xml version="1.0"?>
<robot name="proc_circle_9000523">
  <link name="post">
    <visual><origin xyz="0.078561 0.034567 -0.060524" rpy="-2.935013 -0.941216 0.160818"/><geometry><cylinder radius="0.012663" length="0.210047"/></geometry></visual>
    <collision><origin xyz="0.078561 0.034567 -0.060524" rpy="-2.935013 -0.941216 0.160818"/><geometry><cylinder radius="0.012663" length="0.210047"/></geometry></collision>
    <inertial><origin xyz="0.078561 0.034567 -0.060524"/><mass value="0.50000"/><inertia ixx="8.8239e-03" ixy="0" ixz="0" iyy="8.8239e-03" iyz="0" izz="8.8239e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.015732 0.009280 -0.016535" rpy="2.390179 -0.406703 1.703203"/><geometry><box size="0.124773 0.124773 0.049275"/></geometry></visual>
    <collision><origin xyz="0.015732 0.009280 -0.016535" rpy="2.390179 -0.406703 1.703203"/><geometry><box size="0.124773 0.124773 0.049275"/></geometry></collision>
    <inertial><origin xyz="0.015732 0.009280 -0.016535"/><mass value="0.30000"/><inertia ixx="4.6705e-04" ixy="0" ixz="0" iyy="4.6705e-04" iyz="0" izz="4.6705e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.001687 0.005804 -0.003532" rpy="-3.058351 -1.039935 1.191452"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.001687 0.005804 -0.003532" rpy="-3.058351 -1.039935 1.191452"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.001687 0.005804 -0.003532"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.013248 0.018027 0.005726" rpy="-0.494244 -1.285279 -1.692868"/><geometry><cylinder radius="0.008695" length="0.046185"/></geometry></visual>
    <collision><origin xyz="0.013248 0.018027 0.005726" rpy="-0.494244 -1.285279 -1.692868"/><geometry><cylinder radius="0.008695" length="0.046185"/></geometry></collision>
    <inertial><origin xyz="0.013248 0.018027 0.005726"/><mass value="0.01000"/><inertia ixx="8.5321e-06" ixy="0" ixz="0" iyy="8.5321e-06" iyz="0" izz="8.5321e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.016470 -0.007781 -0.001627" rpy="1.660911 -0.152732 1.115712"/><geometry><box size="0.016000 0.016000 0.036576"/></geometry></visual>
    <collision><origin xyz="0.016470 -0.007781 -0.001627" rpy="1.660911 -0.152732 1.115712"/><geometry><box size="0.016000 0.016000 0.036576"/></geometry></collision>
    <inertial><origin xyz="0.016470 -0.007781 -0.001627"/><mass value="0.01000"/><inertia ixx="1.3378e-06" ixy="0" ixz="0" iyy="1.3378e-06" iyz="0" izz="1.3378e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.006034" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007304"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.006034" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007304"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.006034"/><mass value="0.01000"/><inertia ixx="2.1340e-07" ixy="0" ixz="0" iyy="2.1340e-07" iyz="0" izz="2.1340e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003696" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007391"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003696" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007391"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003696"/><mass value="0.00400"/><inertia ixx="8.7406e-08" ixy="0" ixz="0" iyy="8.7406e-08" iyz="0" izz="8.7406e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.013788" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008695" length="0.027576"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013788" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008695" length="0.027576"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013788"/><mass value="0.01000"/><inertia ixx="3.0417e-06" ixy="0" ixz="0" iyy="3.0417e-06" iyz="0" izz="3.0417e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.008102 -0.001767 0.006090" rpy="-0.936410 0.050735 -1.748219"/><geometry><cylinder radius="0.008000" length="0.020576"/></geometry></visual>
    <collision><origin xyz="0.008102 -0.001767 0.006090" rpy="-0.936410 0.050735 -1.748219"/><geometry><cylinder radius="0.008000" length="0.020576"/></geometry></collision>
    <inertial><origin xyz="0.008102 -0.001767 0.006090"/><mass value="0.01000"/><inertia ixx="1.6935e-06" ixy="0" ixz="0" iyy="1.6935e-06" iyz="0" izz="1.6935e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007692" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014608 0.014608 0.015384"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007692" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014608 0.014608 0.015384"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007692"/><mass value="0.01000"/><inertia ixx="2.3666e-07" ixy="0" ixz="0" iyy="2.3666e-07" iyz="0" izz="2.3666e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.005472" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013217 0.013217 0.010945"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005472" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013217 0.013217 0.010945"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005472"/><mass value="0.01000"/><inertia ixx="1.7469e-07" ixy="0" ixz="0" iyy="1.7469e-07" iyz="0" izz="1.7469e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001496 -0.000658 0.001153" rpy="2.638534 0.263994 -2.719197"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.725511 0.338948 -1.763817"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.059454 -0.045973 0.014917" rpy="0.357955 0.067041 -2.784871"/>
    <axis xyz="-0.034297 -0.279558 0.959516"/>
    <limit lower="-0.46650" upper="0.86187" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.026496 0.036054 0.011451" rpy="1.580655 -0.692201 0.840743"/>
    <axis xyz="0.434421 0.887768 0.152139"/>
    <limit lower="0.06261" upper="1.04649" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.032940 -0.015562 -0.003253" rpy="1.660911 -0.152732 1.115712"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85341" upper="-0.05237" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.012068" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.025906 -0.046145 0.055411" rpy="0.577011 0.752623 -0.861963"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.45595" upper="0.57560" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.027576" rpy="-0.282386 -0.906721 1.860839"/>
    <axis xyz="-0.176266 -0.983035 -0.050713"/>
    <limit lower="-0.12216" upper="0.73605" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.73501" offset="0.26297"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.016203 -0.003534 0.012179" rpy="-0.936410 0.050735 -1.748219"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04083" upper="0.19645" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.10250" offset="-0.35623"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.015384" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83458" upper="-0.01995" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.69277" offset="-0.38582"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.010945" rpy="0.495191 0.196154 2.198438"/>
  </joint>
</robot>
