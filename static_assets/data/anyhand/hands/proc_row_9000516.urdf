<?xml version="1.0"?>
<robot name="proc_row_9000516">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.049870" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022287" length="0.099740"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.049870" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022287" length="0.099740"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.049870"/><mass value="0.50000"/><inertia ixx="1.9896e-03" ixy="0" ixz="0" iyy="1.9896e-03" iyz="0" izz="1.9896e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.043794" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070969 0.017674 0.087587"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.043794" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070969 0.017674 0.087587"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.043794"/><mass value="0.30000"/><inertia ixx="2.3015e-04" ixy="0" ixz="0" iyy="2.3015e-04" iyz="0" izz="2.3015e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.288849 -1.188131 -0.048850"/><geometry><sphere radius="0.008496"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.288849 -1.188131 -0.048850"/><geometry><sphere radius="0.008496"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4437e-07" ixy="0" ixz="0" iyy="1.4437e-07" iyz="0" izz="1.4437e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.017304" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008496" length="0.034608"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017304" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008496" length="0.034608"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017304"/><mass value="0.01000"/><inertia ixx="4.7908e-06" ixy="0" ixz="0" iyy="4.7908e-06" iyz="0" izz="4.7908e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.013080" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015633 0.015633 0.026160"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013080" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015633 0.015633 0.026160"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013080"/><mass value="0.01000"/><inertia ixx="6.8436e-07" ixy="0" ixz="0" iyy="6.8436e-07" iyz="0" izz="6.8436e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.954811 0.285906 1.208039"/><geometry><sphere radius="0.007724"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.954811 0.285906 1.208039"/><geometry><sphere radius="0.007724"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1931e-07" ixy="0" ixz="0" iyy="1.1931e-07" iyz="0" izz="1.1931e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.014806 -0.045370 0.026998" rpy="1.036958 0.255112 -0.463510"/><geometry><cylinder radius="0.007724" length="0.109665"/></geometry></visual>
    <collision><origin xyz="-0.014806 -0.045370 0.026998" rpy="1.036958 0.255112 -0.463510"/><geometry><cylinder radius="0.007724" length="0.109665"/></geometry></collision>
    <inertial><origin xyz="-0.014806 -0.045370 0.026998"/><mass value="0.01000"/><inertia ixx="4.8105e-05" ixy="0" ixz="0" iyy="4.8105e-05" iyz="0" izz="4.8105e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.026276 -0.010837" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.030270 -0.026679 0.020904" rpy="-0.578843 1.128024 1.881240"/>
    <axis xyz="0.903567 0.234384 -0.358651"/>
    <limit lower="-1.14853" upper="1.14853" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.288849 -1.188131 -0.048850"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12203" upper="1.29888" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.034608" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12320" upper="1.45044" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.026160" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.003629 0.097311" rpy="-0.076410 -1.021338 -1.071529"/>
    <axis xyz="-0.458479 0.420233 0.783072"/>
    <limit lower="-0.21052" upper="0.21052" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.056430 0.063510 1.691721"/>
    <axis xyz="0.865539 -0.432620 -0.252353"/>
    <limit lower="-0.04107" upper="1.13404" effort="2" velocity="4"/>
  </joint>
</robot>
