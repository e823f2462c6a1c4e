<?xml version="1.0"?>
<robot name="proc_opposed_9000274">
  <link name="palm">
    <visual><origin xyz="-0.004632 -0.014992 -0.004382" rpy="1.889754 0.540071 -0.131484"/><geometry><box size="0.040750 0.075820 0.032584"/></geometry></visual>
    <collision><origin xyz="-0.004632 -0.014992 -0.004382" rpy="1.889754 0.540071 -0.131484"/><geometry><box size="0.040750 0.075820 0.032584"/></geometry></collision>
    <inertial><origin xyz="-0.004632 -0.014992 -0.004382"/><mass value="0.30000"/><inertia ixx="1.7246e-04" ixy="0" ixz="0" iyy="1.7246e-04" iyz="0" izz="1.7246e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.003974 0.003931 0.004214" rpy="-0.048365 -0.923865 -2.301053"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.003974 0.003931 0.004214" rpy="-0.048365 -0.923865 -2.301053"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.003974 0.003931 0.004214"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.016880 0.042360 -0.009675" rpy="2.181375 1.200384 -2.942787"/><geometry><cylinder radius="0.008787" length="0.093229"/></geometry></visual>
    <collision><origin xyz="0.016880 0.042360 -0.009675" rpy="2.181375 1.200384 -2.942787"/><geometry><cylinder radius="0.008787" length="0.093229"/></geometry></collision>
    <inertial><origin xyz="0.016880 0.042360 -0.009675"/><mass value="0.01000"/><inertia ixx="3.4766e-05" ixy="0" ixz="0" iyy="3.4766e-05" iyz="0" izz="3.4766e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.016106" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008787" length="0.032212"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016106" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008787" length="0.032212"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016106"/><mass value="0.01000"/><inertia ixx="4.1504e-06" ixy="0" ixz="0" iyy="4.1504e-06" iyz="0" izz="4.1504e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.004205 0.001182 -0.007291" rpy="3.122897 0.539440 -0.310421"/><geometry><cylinder radius="0.008084" length="0.016999"/></geometry></visual>
    <collision><origin xyz="-0.004205 0.001182 -0.007291" rpy="3.122897 0.539440 -0.310421"/><geometry><cylinder radius="0.008084" length="0.016999"/></geometry></collision>
    <inertial><origin xyz="-0.004205 0.001182 -0.007291"/><mass value="0.01000"/><inertia ixx="1.1558e-06" ixy="0" ixz="0" iyy="1.1558e-06" iyz="0" izz="1.1558e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.007038" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007381" length="0.014076"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007038" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007381" length="0.014076"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007038"/><mass value="0.01000"/><inertia ixx="7.9248e-07" ixy="0" ixz="0" iyy="7.9248e-07" iyz="0" izz="7.9248e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.006970" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006970"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006970" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006970"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006970"/><mass value="0.01000"/><inertia ixx="1.9434e-07" ixy="0" ixz="0" iyy="1.9434e-07" iyz="0" izz="1.9434e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003735" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007469"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003735" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007469"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003735"/><mass value="0.00400"/><inertia ixx="8.9262e-08" ixy="0" ixz="0" iyy="8.9262e-08" iyz="0" izz="8.9262e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.016132 0.002531 0.013633" rpy="-0.661540 -0.622823 -2.058203"/><geometry><box size="0.017575 0.017575 0.042545"/></geometry></visual>
    <collision><origin xyz="0.016132 0.002531 0.013633" rpy="-0.661540 -0.622823 -2.058203"/><geometry><box size="0.017575 0.017575 0.042545"/></geometry></collision>
    <inertial><origin xyz="0.016132 0.002531 0.013633"/><mass value="0.01000"/><inertia ixx="1.8101e-06" ixy="0" ixz="0" iyy="1.8101e-06" iyz="0" izz="1.8101e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.014594" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016169 0.016169 0.029188"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014594" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016169 0.016169 0.029188"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014594"/><mass value="0.01000"/><inertia ixx="8.5196e-07" ixy="0" ixz="0" iyy="8.5196e-07" iyz="0" izz="8.5196e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.003735" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007469"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003735" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007469"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003735"/><mass value="0.00400"/><inertia ixx="8.9262e-08" ixy="0" ixz="0" iyy="8.9262e-08" iyz="0" izz="8.9262e-08"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.834752 -1.015071 2.111004"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.009068 -0.018346 -0.046378" rpy="-1.675898 -0.369993 -1.936748"/>
    <axis xyz="0.354870 0.071494 0.932178"/>
    <limit lower="-1.53441" upper="0.26532" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.033760 0.084720 -0.019350" rpy="2.181375 1.200384 -2.942787"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.019970 -0.007799 -0.045936" rpy="-2.349400 -0.029144 2.372733"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66920" upper="0.46330" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.032212" rpy="2.980873 0.517525 -0.347880"/>
    <axis xyz="0.816988 -0.262083 -0.513656"/>
    <limit lower="0.03964" upper="0.71391" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.008410 0.002364 -0.014582" rpy="3.122897 0.539440 -0.310421"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69123" upper="-0.09123" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 -0.000000 0.014076" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.13211" upper="0.96966" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-1.22925" offset="0.06997"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.013941" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="-0.034721 -0.035635 -0.006065" rpy="-2.448136 -0.103241 -2.728996"/>
    <axis xyz="-0.380399 -0.717650 0.583330"/>
    <limit lower="-0.31546" upper="1.04511" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.032264 0.005061 0.027267" rpy="-0.661540 -0.622823 -2.058203"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.26143" upper="0.04473" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.029188" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
