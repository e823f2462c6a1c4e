<?xml version="1.0"?>
<robot name="proc_row_9000069">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.031970" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.096951 0.021710 0.063940"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031970" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.096951 0.021710 0.063940"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031970"/><mass value="0.30000"/><inertia ixx="2.8199e-04" ixy="0" ixz="0" iyy="2.8199e-04" iyz="0" izz="2.8199e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009270"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009270"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7185e-07" ixy="0" ixz="0" iyy="1.7185e-07" iyz="0" izz="1.7185e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.033225" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018539 0.018539 0.066449"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033225" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018539 0.018539 0.066449"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033225"/><mass value="0.01000"/><inertia ixx="4.4155e-06" ixy="0" ixz="0" iyy="4.4155e-06" iyz="0" izz="4.4155e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.004175" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017056 0.017056 0.008350"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004175" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017056 0.017056 0.008350"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004175"/><mass value="0.01000"/><inertia ixx="2.9091e-07" ixy="0" ixz="0" iyy="2.9091e-07" iyz="0" izz="2.9091e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008427"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008427"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4203e-07" ixy="0" ixz="0" iyy="1.4203e-07" iyz="0" izz="1.4203e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.016511 -0.007919 -0.015460" rpy="2.357870 0.425644 -0.730846"/><geometry><box size="0.016854 0.016854 0.047930"/></geometry></visual>
    <collision><origin xyz="-0.016511 -0.007919 -0.015460" rpy="2.357870 0.425644 -0.730846"/><geometry><box size="0.016854 0.016854 0.047930"/></geometry></collision>
    <inertial><origin xyz="-0.016511 -0.007919 -0.015460"/><mass value="0.01000"/><inertia ixx="2.2973e-06" ixy="0" ixz="0" iyy="2.2973e-06" iyz="0" izz="2.2973e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.016541" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015506 0.015506 0.033081"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016541" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015506 0.015506 0.033081"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016541"/><mass value="0.01000"/><inertia ixx="1.0944e-06" ixy="0" ixz="0" iyy="1.0944e-06" iyz="0" izz="1.0944e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008427"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008427"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4203e-07" ixy="0" ixz="0" iyy="1.4203e-07" iyz="0" izz="1.4203e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022780" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008427" length="0.045560"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022780" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008427" length="0.045560"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022780"/><mass value="0.01000"/><inertia ixx="8.3029e-06" ixy="0" ixz="0" iyy="8.3029e-06" iyz="0" izz="8.3029e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.014717 -0.006553 0.001655" rpy="-1.393762 0.951625 -1.845042"/><geometry><box size="0.015506 0.015506 0.032390"/></geometry></visual>
    <collision><origin xyz="0.014717 -0.006553 0.001655" rpy="-1.393762 0.951625 -1.845042"/><geometry><box size="0.015506 0.015506 0.032390"/></geometry></collision>
    <inertial><origin xyz="0.014717 -0.006553 0.001655"/><mass value="0.01000"/><inertia ixx="1.0491e-06" ixy="0" ixz="0" iyy="1.0491e-06" iyz="0" izz="1.0491e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.009013 -0.010378 0.003514" rpy="-1.320522 -0.003742 -2.427402"/><geometry><box size="0.014157 0.014157 0.028374"/></geometry></visual>
    <collision><origin xyz="0.009013 -0.010378 0.003514" rpy="-1.320522 -0.003742 -2.427402"/><geometry><box size="0.014157 0.014157 0.028374"/></geometry></collision>
    <inertial><origin xyz="0.009013 -0.010378 0.003514"/><mass value="0.01000"/><inertia ixx="8.0510e-07" ixy="0" ixz="0" iyy="8.0510e-07" iyz="0" izz="8.0510e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008427"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008427"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4203e-07" ixy="0" ixz="0" iyy="1.4203e-07" iyz="0" izz="1.4203e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.022134" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016854 0.016854 0.044268"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022134" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016854 0.016854 0.044268"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022134"/><mass value="0.01000"/><inertia ixx="1.9597e-06" ixy="0" ixz="0" iyy="1.9597e-06" iyz="0" izz="1.9597e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.002010 -0.006726 0.004993" rpy="-0.220860 -0.934795 2.133376"/><geometry><box size="0.015506 0.015506 0.017229"/></geometry></visual>
    <collision><origin xyz="0.002010 -0.006726 0.004993" rpy="-0.220860 -0.934795 2.133376"/><geometry><box size="0.015506 0.015506 0.017229"/></geometry></collision>
    <inertial><origin xyz="0.002010 -0.006726 0.004993"/><mass value="0.01000"/><inertia ixx="2.9685e-07" ixy="0" ixz="0" iyy="2.9685e-07" iyz="0" izz="2.9685e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.075098 -0.077219 0.050139" rpy="-1.332546 -0.259479 -1.865844"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.045564 -0.026297 0.020224" rpy="-1.570796 -0.000000 2.001212"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.14429" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04857" upper="1.20231" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.066449" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.66120" upper="0.04782" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.008350" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.032444 -0.004536 0.074367" rpy="0.000000 0.108335 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.48346" upper="0.48346" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.668228 0.760066 -0.360619"/>
    <axis xyz="0.678171 -0.607941 -0.412907"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.033023 -0.015837 -0.030919" rpy="2.357870 0.425644 -0.730846"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.003506 0.074367" rpy="0.000000 -0.109567 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.46100" upper="0.46100" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.28748" upper="0.09991" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.045560" rpy="-1.323385 -1.140263 1.956914"/>
    <axis xyz="0.157174 0.558672 0.814360"/>
    <limit lower="-0.81469" upper="-0.09617" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.029434 -0.013106 0.003311" rpy="0.777663 -0.630026 0.354576"/>
    <axis xyz="-0.755618 -0.655001 0.003742"/>
    <limit lower="-0.02446" upper="1.01187" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.032444 -0.005673 0.074367" rpy="0.000000 0.090780 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.27657" upper="0.27657" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.044268" rpy="-0.932274 -0.235527 -1.902663"/>
    <axis xyz="0.316813 -0.502439 -0.804478"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
</robot>
