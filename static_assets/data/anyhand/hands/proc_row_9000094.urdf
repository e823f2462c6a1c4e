<?xml version="1.0"?>
<robot name="proc_row_9000094">
  <link name="palm">
    <visual><origin xyz="-0.005840 -0.028244 0.032619" rpy="-0.396396 -0.623002 1.989172"/><geometry><box size="0.060271 0.022176 0.087081"/></geometry></visual>
    <collision><origin xyz="-0.005840 -0.028244 0.032619" rpy="-0.396396 -0.623002 1.989172"/><geometry><box size="0.060271 0.022176 0.087081"/></geometry></collision>
    <inertial><origin xyz="-0.005840 -0.028244 0.032619"/><mass value="0.30000"/><inertia ixx="2.2750e-04" ixy="0" ixz="0" iyy="2.2750e-04" iyz="0" izz="2.2750e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.003549 0.000405 0.001799" rpy="1.068367 -0.364835 -1.490847"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.003549 0.000405 0.001799" rpy="1.068367 -0.364835 -1.490847"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.003549 0.000405 0.001799"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018911" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015875 0.015875 0.037823"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018911" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015875 0.015875 0.037823"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018911"/><mass value="0.01000"/><inertia ixx="1.4306e-06" ixy="0" ixz="0" iyy="1.4306e-06" iyz="0" izz="1.4306e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.015560 0.004995 0.005744" rpy="1.023288 -0.880169 2.320741"/><geometry><box size="0.014605 0.014605 0.034643"/></geometry></visual>
    <collision><origin xyz="0.015560 0.004995 0.005744" rpy="1.023288 -0.880169 2.320741"/><geometry><box size="0.014605 0.014605 0.034643"/></geometry></collision>
    <inertial><origin xyz="0.015560 0.004995 0.005744"/><mass value="0.01000"/><inertia ixx="1.2002e-06" ixy="0" ixz="0" iyy="1.2002e-06" iyz="0" izz="1.2002e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.003373" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006747"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003373" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006747"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003373"/><mass value="0.00400"/><inertia ixx="7.2830e-08" ixy="0" ixz="0" iyy="7.2830e-08" iyz="0" izz="7.2830e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005068 -0.012313 -0.008732" rpy="2.248126 -0.505283 0.019188"/><geometry><cylinder radius="0.007216" length="0.031845"/></geometry></visual>
    <collision><origin xyz="0.005068 -0.012313 -0.008732" rpy="2.248126 -0.505283 0.019188"/><geometry><cylinder radius="0.007216" length="0.031845"/></geometry></collision>
    <inertial><origin xyz="0.005068 -0.012313 -0.008732"/><mass value="0.01000"/><inertia ixx="4.0565e-06" ixy="0" ixz="0" iyy="4.0565e-06" iyz="0" izz="4.0565e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.009991 0.011466 -0.001232" rpy="-1.651633 -0.015386 0.717995"/><geometry><cylinder radius="0.006639" length="0.030516"/></geometry></visual>
    <collision><origin xyz="-0.009991 0.011466 -0.001232" rpy="-1.651633 -0.015386 0.717995"/><geometry><cylinder radius="0.006639" length="0.030516"/></geometry></collision>
    <inertial><origin xyz="-0.009991 0.011466 -0.001232"/><mass value="0.01000"/><inertia ixx="3.7249e-06" ixy="0" ixz="0" iyy="3.7249e-06" iyz="0" izz="3.7249e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.013865 -0.018819 0.016095" rpy="-2.148780 0.019135 0.524206"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.030999 -0.033110 0.019071" rpy="-1.653190 0.720150 -1.899260"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.40329" upper="0.07848" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.037823" rpy="0.715722 -1.115824 2.986923"/>
    <axis xyz="0.434192 -0.466125 -0.770847"/>
    <limit lower="-0.87148" upper="0.19546" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.65256" offset="0.09424"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="0.031119 0.009989 0.011488" rpy="1.023288 -0.880169 2.320741"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.013164 -0.062510 0.072058" rpy="-2.335513 -0.991315 1.550761"/>
    <axis xyz="0.874876 0.016790 0.484055"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.010135 -0.024626 -0.017464" rpy="-2.940032 -0.875239 0.841909"/>
    <axis xyz="0.753037 0.657798 0.015386"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.019982 0.022932 -0.002464" rpy="-1.651633 -0.015386 0.717995"/>
  </joint>
</robot>
