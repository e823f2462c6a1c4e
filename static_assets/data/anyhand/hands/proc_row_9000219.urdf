<?xml version="1.0"?>
<robot name="proc_row_9000219">
  <link name="palm">
    <visual><origin xyz="0.007856 0.031973 0.041985" rpy="0.658477 0.100837 2.771272"/><geometry><box size="0.069620 0.024552 0.106710"/></geometry></visual>
    <collision><origin xyz="0.007856 0.031973 0.041985" rpy="0.658477 0.100837 2.771272"/><geometry><box size="0.069620 0.024552 0.106710"/></geometry></collision>
    <inertial><origin xyz="0.007856 0.031973 0.041985"/><mass value="0.30000"/><inertia ixx="3.4161e-04" ixy="0" ixz="0" iyy="3.4161e-04" iyz="0" izz="3.4161e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017769" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013210 0.013210 0.035538"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017769" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013210 0.013210 0.035538"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017769"/><mass value="0.01000"/><inertia ixx="1.2629e-06" ixy="0" ixz="0" iyy="1.2629e-06" iyz="0" izz="1.2629e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.008716" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012153 0.012153 0.017431"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008716" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012153 0.012153 0.017431"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008716"/><mass value="0.01000"/><inertia ixx="3.0384e-07" ixy="0" ixz="0" iyy="3.0384e-07" iyz="0" izz="3.0384e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.004120" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011097 0.011097 0.008240"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004120" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011097 0.011097 0.008240"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004120"/><mass value="0.01000"/><inertia ixx="1.2313e-07" ixy="0" ixz="0" iyy="1.2313e-07" iyz="0" izz="1.2313e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006005"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006005"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.2112e-08" ixy="0" ixz="0" iyy="7.2112e-08" iyz="0" izz="7.2112e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.054127" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006005" length="0.108255"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054127" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006005" length="0.108255"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054127"/><mass value="0.01000"/><inertia ixx="4.6876e-05" ixy="0" ixz="0" iyy="4.6876e-05" iyz="0" izz="4.6876e-05"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.630200 0.740400 -0.259448"/><geometry><sphere radius="0.006005"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.630200 0.740400 -0.259448"/><geometry><sphere radius="0.006005"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.2112e-08" ixy="0" ixz="0" iyy="7.2112e-08" iyz="0" izz="7.2112e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.021723 -0.001512 -0.011881" rpy="2.131653 -0.450013 1.234599"/><geometry><box size="0.012009 0.012009 0.049613"/></geometry></visual>
    <collision><origin xyz="0.021723 -0.001512 -0.011881" rpy="2.131653 -0.450013 1.234599"/><geometry><box size="0.012009 0.012009 0.049613"/></geometry></collision>
    <inertial><origin xyz="0.021723 -0.001512 -0.011881"/><mass value="0.01000"/><inertia ixx="2.4614e-06" ixy="0" ixz="0" iyy="2.4614e-06" iyz="0" izz="2.4614e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.024274" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005524" length="0.048547"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024274" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005524" length="0.048547"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024274"/><mass value="0.01000"/><inertia ixx="9.4274e-06" ixy="0" ixz="0" iyy="9.4274e-06" iyz="0" izz="9.4274e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000287 0.000188 0.002529" rpy="-0.111413 0.075911 -0.395407"/><geometry><sphere radius="0.005104"/></geometry></visual>
    <collision><origin xyz="0.000287 0.000188 0.002529" rpy="-0.111413 0.075911 -0.395407"/><geometry><sphere radius="0.005104"/></geometry></collision>
    <inertial><origin xyz="0.000287 0.000188 0.002529"/><mass value="0.00400"/><inertia ixx="4.1681e-08" ixy="0" ixz="0" iyy="4.1681e-08" iyz="0" izz="4.1681e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006005"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006005"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.2112e-08" ixy="0" ixz="0" iyy="7.2112e-08" iyz="0" izz="7.2112e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.003098 0.009775 -0.014925" rpy="3.082142 -0.599390 1.982868"/><geometry><box size="0.012009 0.012009 0.036216"/></geometry></visual>
    <collision><origin xyz="-0.003098 0.009775 -0.014925" rpy="3.082142 -0.599390 1.982868"/><geometry><box size="0.012009 0.012009 0.036216"/></geometry></collision>
    <inertial><origin xyz="-0.003098 0.009775 -0.014925"/><mass value="0.01000"/><inertia ixx="1.3116e-06" ixy="0" ixz="0" iyy="1.3116e-06" iyz="0" izz="1.3116e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.009247" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011049 0.011049 0.018494"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009247" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011049 0.011049 0.018494"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009247"/><mass value="0.01000"/><inertia ixx="3.4204e-07" ixy="0" ixz="0" iyy="3.4204e-07" iyz="0" izz="3.4204e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.007588" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010088 0.010088 0.015176"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007588" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010088 0.010088 0.015176"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007588"/><mass value="0.01000"/><inertia ixx="2.3031e-07" ixy="0" ixz="0" iyy="2.3031e-07" iyz="0" izz="2.3031e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000495 0.010406 0.032665" rpy="-0.912320 0.100837 2.771272"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.040320 0.032879 0.011990" rpy="-2.154195 -0.339680 -0.708410"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02571" upper="-0.06581" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.035538" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10548" upper="1.00554" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.017431" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04672" upper="0.88708" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="0.66638" offset="0.16701"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.038402 0.062381 0.091089" rpy="0.656794 0.076302 2.752250"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.28148" upper="0.28148" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.59178" upper="0.01794" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.017113 0.069205 0.089875" rpy="-0.188793 -0.693811 3.031436"/>
    <axis xyz="-0.591499 -0.678883 -0.435025"/>
    <limit lower="0.00000" upper="0.32689" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.858043 -0.509188 -0.500645"/>
    <axis xyz="0.297056 0.850031 0.434977"/>
    <limit lower="0.09986" upper="1.47296" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.043447 -0.003024 -0.023762" rpy="2.131653 -0.450013 1.234599"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.12447" upper="1.80318" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.14974" offset="0.05966"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.048547" rpy="0.074110 -0.112616 0.386993"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.002558 0.079397 0.085795" rpy="0.654728 0.021373 2.709952"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.43819" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.561766 0.171947 1.913082"/>
    <axis xyz="-0.330692 0.756565 0.564139"/>
    <limit lower="-0.12188" upper="0.88806" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.006197 0.019550 -0.029850" rpy="3.082142 -0.599390 1.982868"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01086" upper="0.87351" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.018494" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05026" upper="0.57559" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.015176" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
