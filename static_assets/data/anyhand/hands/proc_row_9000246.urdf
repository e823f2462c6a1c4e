<?xml version="1.0"?>
<robot name="proc_row_9000246">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.101267" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013088" length="0.202533"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.101267" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013088" length="0.202533"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.101267"/><mass value="0.50000"/><inertia ixx="8.2039e-03" ixy="0" ixz="0" iyy="8.2039e-03" iyz="0" izz="8.2039e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.031240 0.014851 -0.000971" rpy="-1.598969 -0.088913 1.129528"/><geometry><cylinder radius="0.035363" length="0.069208"/></geometry></visual>
    <collision><origin xyz="-0.031240 0.014851 -0.000971" rpy="-1.598969 -0.088913 1.129528"/><geometry><cylinder radius="0.035363" length="0.069208"/></geometry></collision>
    <inertial><origin xyz="-0.031240 0.014851 -0.000971"/><mass value="0.30000"/><inertia ixx="5.7477e-04" ixy="0" ixz="0" iyy="5.7477e-04" iyz="0" izz="5.7477e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009827"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009827"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9313e-07" ixy="0" ixz="0" iyy="1.9313e-07" iyz="0" izz="1.9313e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019526" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009827" length="0.039051"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019526" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009827" length="0.039051"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019526"/><mass value="0.01000"/><inertia ixx="6.1001e-06" ixy="0" ixz="0" iyy="6.1001e-06" iyz="0" izz="6.1001e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.008052 0.004808 0.004761" rpy="-1.025191 -0.510878 -1.320981"/><geometry><cylinder radius="0.009041" length="0.021035"/></geometry></visual>
    <collision><origin xyz="0.008052 0.004808 0.004761" rpy="-1.025191 -0.510878 -1.320981"/><geometry><cylinder radius="0.009041" length="0.021035"/></geometry></collision>
    <inertial><origin xyz="0.008052 0.004808 0.004761"/><mass value="0.01000"/><inertia ixx="1.7699e-06" ixy="0" ixz="0" iyy="1.7699e-06" iyz="0" izz="1.7699e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009875" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009875"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009875" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009875"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009875"/><mass value="0.01000"/><inertia ixx="3.9008e-07" ixy="0" ixz="0" iyy="3.9008e-07" iyz="0" izz="3.9008e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-3.088739 -0.010292 1.080478"/><geometry><sphere radius="0.008934"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-3.088739 -0.010292 1.080478"/><geometry><sphere radius="0.008934"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5962e-07" ixy="0" ixz="0" iyy="1.5962e-07" iyz="0" izz="1.5962e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.023658 -0.031602 0.020089" rpy="0.774984 -0.883023 1.310572"/><geometry><cylinder radius="0.008934" length="0.088589"/></geometry></visual>
    <collision><origin xyz="0.023658 -0.031602 0.020089" rpy="0.774984 -0.883023 1.310572"/><geometry><cylinder radius="0.008934" length="0.088589"/></geometry></collision>
    <inertial><origin xyz="0.023658 -0.031602 0.020089"/><mass value="0.01000"/><inertia ixx="3.1392e-05" ixy="0" ixz="0" iyy="3.1392e-05" iyz="0" izz="3.1392e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.115755 -1.119528 1.921625"/>
    <axis xyz="0.149880 0.897084 -0.415664"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.074372 -0.428673 -1.736342"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.020762 -0.037363" rpy="3.073174 -0.063421 1.130446"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.016503 0.011324 -0.035792" rpy="3.113420 -0.088913 1.129528"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.028475 -0.005621 -0.091149" rpy="3.141593 -0.536505 3.141593"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.00894" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11415" upper="0.06925" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.039051" rpy="0.790354 -0.871895 1.228982"/>
    <axis xyz="0.215658 -0.845237 0.488943"/>
    <limit lower="-0.01400" upper="0.97857" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.016103 0.009617 0.009522" rpy="-1.025191 -0.510878 -1.320981"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94486" upper="0.15677" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-1.00912" offset="0.09264"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.019750" rpy="-2.825044 -0.558213 -2.172890"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.059379 -0.037020" rpy="-1.682777 -1.078410 0.205439"/>
    <axis xyz="0.881207 -0.469769 -0.052826"/>
    <limit lower="-0.31284" upper="0.31284" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.137165 0.509615 2.457183"/>
    <axis xyz="0.163337 0.613446 0.772661"/>
    <limit lower="-0.00748" upper="1.27647" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.047317 -0.063205 0.040178" rpy="1.186248 0.030615 2.687366"/>
  </joint>
</robot>
