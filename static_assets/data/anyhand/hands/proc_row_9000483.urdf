<?xml version="1.0"?>
<robot name="proc_row_9000483">
  <link name="palm">
    <visual><origin xyz="0.018444 -0.016750 0.041425" rpy="0.380194 -0.395400 1.600487"/><geometry><box size="0.097655 0.017482 0.096681"/></geometry></visual>
    <collision><origin xyz="0.018444 -0.016750 0.041425" rpy="0.380194 -0.395400 1.600487"/><geometry><box size="0.097655 0.017482 0.096681"/></geometry></collision>
    <inertial><origin xyz="0.018444 -0.016750 0.041425"/><mass value="0.30000"/><inertia ixx="2.8609e-04" ixy="0" ixz="0" iyy="2.8609e-04" iyz="0" izz="2.8609e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.584627 -0.794367 -1.772814"/><geometry><sphere radius="0.006851"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.584627 -0.794367 -1.772814"/><geometry><sphere radius="0.006851"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.3871e-08" ixy="0" ixz="0" iyy="9.3871e-08" iyz="0" izz="9.3871e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.016302" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006851" length="0.032604"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016302" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006851" length="0.032604"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016302"/><mass value="0.01000"/><inertia ixx="4.2521e-06" ixy="0" ixz="0" iyy="4.2521e-06" iyz="0" izz="4.2521e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015242" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012606 0.012606 0.030484"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015242" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012606 0.012606 0.030484"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015242"/><mass value="0.01000"/><inertia ixx="9.2930e-07" ixy="0" ixz="0" iyy="9.2930e-07" iyz="0" izz="9.2930e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.015476" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012456 0.012456 0.030952"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015476" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012456 0.012456 0.030952"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015476"/><mass value="0.01000"/><inertia ixx="9.5801e-07" ixy="0" ixz="0" iyy="9.5801e-07" iyz="0" izz="9.5801e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.001849 0.014578 -0.004068" rpy="2.326203 -1.171084 2.300837"/><geometry><cylinder radius="0.005730" length="0.030495"/></geometry></visual>
    <collision><origin xyz="0.001849 0.014578 -0.004068" rpy="2.326203 -1.171084 2.300837"/><geometry><cylinder radius="0.005730" length="0.030495"/></geometry></collision>
    <inertial><origin xyz="0.001849 0.014578 -0.004068"/><mass value="0.01000"/><inertia ixx="3.7197e-06" ixy="0" ixz="0" iyy="3.7197e-06" iyz="0" izz="3.7197e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000785 0.009361 -0.006816" rpy="-2.506973 -0.753567 0.832438"/><geometry><box size="0.010463 0.010463 0.023213"/></geometry></visual>
    <collision><origin xyz="-0.000785 0.009361 -0.006816" rpy="-2.506973 -0.753567 0.832438"/><geometry><box size="0.010463 0.010463 0.023213"/></geometry></collision>
    <inertial><origin xyz="-0.000785 0.009361 -0.006816"/><mass value="0.01000"/><inertia ixx="5.3884e-07" ixy="0" ixz="0" iyy="5.3884e-07" iyz="0" izz="5.3884e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000060 0.011598 0.012129" rpy="0.684453 0.368546 2.720712"/><geometry><cylinder radius="0.006228" length="0.033563"/></geometry></visual>
    <collision><origin xyz="0.000060 0.011598 0.012129" rpy="0.684453 0.368546 2.720712"/><geometry><cylinder radius="0.006228" length="0.033563"/></geometry></collision>
    <inertial><origin xyz="0.000060 0.011598 0.012129"/><mass value="0.01000"/><inertia ixx="4.5059e-06" ixy="0" ixz="0" iyy="4.5059e-06" iyz="0" izz="4.5059e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.001747 0.003237 0.012526" rpy="-0.213697 0.190986 0.223849"/><geometry><cylinder radius="0.005730" length="0.026110"/></geometry></visual>
    <collision><origin xyz="0.001747 0.003237 0.012526" rpy="-0.213697 0.190986 0.223849"/><geometry><cylinder radius="0.005730" length="0.026110"/></geometry></collision>
    <inertial><origin xyz="0.001747 0.003237 0.012526"/><mass value="0.01000"/><inertia ixx="2.7268e-06" ixy="0" ixz="0" iyy="2.7268e-06" iyz="0" izz="2.7268e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.002214 -0.004880 -0.006649" rpy="2.518556 0.288333 -0.049077"/><geometry><box size="0.010463 0.010463 0.017079"/></geometry></visual>
    <collision><origin xyz="-0.002214 -0.004880 -0.006649" rpy="2.518556 0.288333 -0.049077"/><geometry><box size="0.010463 0.010463 0.017079"/></geometry></collision>
    <inertial><origin xyz="-0.002214 -0.004880 -0.006649"/><mass value="0.01000"/><inertia ixx="2.9169e-07" ixy="0" ixz="0" iyy="2.9169e-07" iyz="0" izz="2.9169e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.001131 -0.000635 -0.005894" rpy="-2.949552 -0.100815 2.560046"/><geometry><box size="0.009467 0.009467 0.012070"/></geometry></visual>
    <collision><origin xyz="-0.001131 -0.000635 -0.005894" rpy="-2.949552 -0.100815 2.560046"/><geometry><box size="0.009467 0.009467 0.012070"/></geometry></collision>
    <inertial><origin xyz="-0.001131 -0.000635 -0.005894"/><mass value="0.01000"/><inertia ixx="1.4568e-07" ixy="0" ixz="0" iyy="1.4568e-07" iyz="0" izz="1.4568e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.052054" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006228" length="0.104108"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052054" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006228" length="0.104108"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052054"/><mass value="0.01000"/><inertia ixx="4.3354e-05" ixy="0" ixz="0" iyy="4.3354e-05" iyz="0" izz="4.3354e-05"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000000 0.000000 0.002647" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005294"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002647" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005294"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002647"/><mass value="0.00400"/><inertia ixx="4.4841e-08" ixy="0" ixz="0" iyy="4.4841e-08" iyz="0" izz="4.4841e-08"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.032084 -0.049519 0.000791" rpy="0.543258 1.345922 -1.296674"/>
    <axis xyz="0.737959 -0.553044 -0.386728"/>
    <limit lower="-0.99836" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.584627 -0.794367 -1.772814"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.032604" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.030484" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.044975 -0.067659 0.075039" rpy="0.366432 -0.298264 1.640921"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18800" upper="-0.06597" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.030952" rpy="1.842924 -0.121586 1.835327"/>
    <axis xyz="-0.259526 0.289976 0.921173"/>
    <limit lower="-0.10948" upper="1.00808" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.003699 0.029156 -0.008136" rpy="0.310293 -0.798436 0.058504"/>
    <axis xyz="0.490842 0.539337 0.684244"/>
    <limit lower="0.15073" upper="1.05652" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.72102" offset="0.27967"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.001569 0.018723 -0.013632" rpy="0.027817 -0.005344 -0.364705"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.042883 -0.035824 0.088843" rpy="0.620379 0.458858 -0.929971"/>
    <axis xyz="-0.851441 0.381130 -0.360260"/>
    <limit lower="0.06864" upper="0.66864" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000119 0.023196 0.024257" rpy="0.799577 0.410729 2.406821"/>
    <axis xyz="0.957322 0.217948 -0.189827"/>
    <limit lower="-0.03658" upper="0.76030" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.003494 0.006474 0.025052" rpy="-2.714117 0.474341 0.300400"/>
    <axis xyz="-0.957565 0.047032 0.284354"/>
    <limit lower="-0.65040" upper="-0.00686" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.004428 -0.009760 -0.013297" rpy="0.558960 -0.740934 -2.748800"/>
    <axis xyz="-0.831371 0.546528 0.100644"/>
    <limit lower="-0.15885" upper="0.63916" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.002262 -0.001270 -0.011788" rpy="-2.949552 -0.100815 2.560046"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.039559 -0.004217 0.103103" rpy="0.375923 -0.368630 1.611944"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.51627" upper="0.14128" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="-0.000000 0.000000 0.104108" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
