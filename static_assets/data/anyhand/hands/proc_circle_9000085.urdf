<?xml version="1.0"?>
<robot name="proc_circle_9000085">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.055387" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022658" length="0.110774"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.055387" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022658" length="0.110774"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.055387"/><mass value="0.50000"/><inertia ixx="2.4542e-03" ixy="0" ixz="0" iyy="2.4542e-03" iyz="0" izz="2.4542e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015013" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.087805 0.087805 0.030025"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015013" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.087805 0.087805 0.030025"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015013"/><mass value="0.30000"/><inertia ixx="2.3129e-04" ixy="0" ixz="0" iyy="2.3129e-04" iyz="0" izz="2.3129e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.003194 0.002389 -0.000295" rpy="-2.544605 1.481501 -0.043377"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.003194 0.002389 -0.000295" rpy="-2.544605 1.481501 -0.043377"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.003194 0.002389 -0.000295"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008582"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008582"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4730e-07" ixy="0" ixz="0" iyy="1.4730e-07" iyz="0" izz="1.4730e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021598" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017164 0.017164 0.043196"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021598" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017164 0.017164 0.043196"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021598"/><mass value="0.01000"/><inertia ixx="1.8659e-06" ixy="0" ixz="0" iyy="1.8659e-06" iyz="0" izz="1.8659e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.007155" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015791 0.015791 0.014311"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007155" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015791 0.015791 0.014311"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007155"/><mass value="0.01000"/><inertia ixx="2.4935e-07" ixy="0" ixz="0" iyy="2.4935e-07" iyz="0" izz="2.4935e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.001468 0.005963 -0.000472" rpy="1.652054 0.334316 -2.873493"/><geometry><box size="0.014418 0.014418 0.012318"/></geometry></visual>
    <collision><origin xyz="-0.001468 0.005963 -0.000472" rpy="1.652054 0.334316 -2.873493"/><geometry><box size="0.014418 0.014418 0.012318"/></geometry></collision>
    <inertial><origin xyz="-0.001468 0.005963 -0.000472"/><mass value="0.01000"/><inertia ixx="2.0787e-07" ixy="0" ixz="0" iyy="2.0787e-07" iyz="0" izz="2.0787e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008582"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008582"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4730e-07" ixy="0" ixz="0" iyy="1.4730e-07" iyz="0" izz="1.4730e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.027209 -0.027364 -0.034618" rpy="2.963084 0.825007 0.547377"/><geometry><cylinder radius="0.008582" length="0.103682"/></geometry></visual>
    <collision><origin xyz="-0.027209 -0.027364 -0.034618" rpy="2.963084 0.825007 0.547377"/><geometry><cylinder radius="0.008582" length="0.103682"/></geometry></collision>
    <inertial><origin xyz="-0.027209 -0.027364 -0.034618"/><mass value="0.01000"/><inertia ixx="4.3000e-05" ixy="0" ixz="0" iyy="4.3000e-05" iyz="0" izz="4.3000e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.941648 0.562054 1.537919"/><geometry><sphere radius="0.008582"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.941648 0.562054 1.537919"/><geometry><sphere radius="0.008582"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4730e-07" ixy="0" ixz="0" iyy="1.4730e-07" iyz="0" izz="1.4730e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.026865" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017164 0.017164 0.053731"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026865" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017164 0.017164 0.053731"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026865"/><mass value="0.01000"/><inertia ixx="2.8870e-06" ixy="0" ixz="0" iyy="2.8870e-06" iyz="0" izz="2.8870e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.018733" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007895" length="0.037466"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018733" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007895" length="0.037466"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018733"/><mass value="0.01000"/><inertia ixx="5.6147e-06" ixy="0" ixz="0" iyy="5.6147e-06" iyz="0" izz="5.6147e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.447951 -0.924942 -0.148571"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.029315 -0.000568 -0.040607" rpy="3.130776 -0.000000 1.551425"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.24123" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74883" upper="0.22638" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.043196" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72533" upper="0.01607" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.014311" rpy="1.649828 0.240660 -2.787377"/>
    <axis xyz="-0.910889 -0.250233 -0.328123"/>
    <limit lower="-0.13767" upper="0.80285" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.002936 0.011926 -0.000945" rpy="1.818877 0.755334 0.431050"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.020105 -0.021342 -0.040607" rpy="2.966436 -0.000000 -0.755549"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.24123" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-2.472700 0.552539 0.822075"/>
    <axis xyz="-0.579410 -0.353152 0.734552"/>
    <limit lower="-0.74883" upper="0.22638" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.054417 -0.054727 -0.069236" rpy="2.963084 0.825007 0.547377"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.014068 0.025726 -0.040607" rpy="0.553978 -0.290534 2.100247"/>
    <axis xyz="-0.215676 -0.515497 -0.829305"/>
    <limit lower="-0.24123" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.941648 0.562054 1.537919"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.22638" upper="0.74883" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.053731" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.44838" upper="-0.00480" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.037466" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
</robot>
