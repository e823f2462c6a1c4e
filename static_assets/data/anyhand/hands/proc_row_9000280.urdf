<?xml version="1.0"?>
<robot name="proc_row_9000280">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.030560" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.095048 0.025405 0.061120"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030560" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.095048 0.025405 0.061120"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030560"/><mass value="0.30000"/><inertia ixx="2.7102e-04" ixy="0" ixz="0" iyy="2.7102e-04" iyz="0" izz="2.7102e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.063368 -0.341133 0.407209"/><geometry><sphere radius="0.008542"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.063368 -0.341133 0.407209"/><geometry><sphere radius="0.008542"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4594e-07" ixy="0" ixz="0" iyy="1.4594e-07" iyz="0" izz="1.4594e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.023697" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017084 0.017084 0.047395"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023697" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017084 0.017084 0.047395"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023697"/><mass value="0.01000"/><inertia ixx="2.2463e-06" ixy="0" ixz="0" iyy="2.2463e-06" iyz="0" izz="2.2463e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017153" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015718 0.015718 0.034306"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017153" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015718 0.015718 0.034306"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017153"/><mass value="0.01000"/><inertia ixx="1.1769e-06" ixy="0" ixz="0" iyy="1.1769e-06" iyz="0" izz="1.1769e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.050329" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015531 0.015531 0.100657"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050329" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015531 0.015531 0.100657"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050329"/><mass value="0.01000"/><inertia ixx="1.0132e-05" ixy="0" ixz="0" iyy="1.0132e-05" iyz="0" izz="1.0132e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003300" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006601"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003300" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006601"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003300"/><mass value="0.00400"/><inertia ixx="6.9712e-08" ixy="0" ixz="0" iyy="6.9712e-08" iyz="0" izz="6.9712e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.007827 0.002892 -0.013725" rpy="-3.056907 0.540276 -2.624132"/><geometry><cylinder radius="0.007766" length="0.032125"/></geometry></visual>
    <collision><origin xyz="0.007827 0.002892 -0.013725" rpy="-3.056907 0.540276 -2.624132"/><geometry><cylinder radius="0.007766" length="0.032125"/></geometry></collision>
    <inertial><origin xyz="0.007827 0.002892 -0.013725"/><mass value="0.01000"/><inertia ixx="4.1282e-06" ixy="0" ixz="0" iyy="4.1282e-06" iyz="0" izz="4.1282e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.011090" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007144" length="0.022180"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011090" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007144" length="0.022180"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011090"/><mass value="0.01000"/><inertia ixx="1.9678e-06" ixy="0" ixz="0" iyy="1.9678e-06" iyz="0" izz="1.9678e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.008963" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006523" length="0.017926"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008963" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006523" length="0.017926"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008963"/><mass value="0.01000"/><inertia ixx="1.2854e-06" ixy="0" ixz="0" iyy="1.2854e-06" iyz="0" izz="1.2854e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.005685" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011804 0.011804 0.011370"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005685" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011804 0.011804 0.011370"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005685"/><mass value="0.01000"/><inertia ixx="1.3933e-07" ixy="0" ixz="0" iyy="1.3933e-07" iyz="0" izz="1.3933e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.008689 -0.018812 -0.007741" rpy="-1.981605 0.502768 2.502015"/><geometry><box size="0.015531 0.015531 0.044242"/></geometry></visual>
    <collision><origin xyz="-0.008689 -0.018812 -0.007741" rpy="-1.981605 0.502768 2.502015"/><geometry><box size="0.015531 0.015531 0.044242"/></geometry></collision>
    <inertial><origin xyz="-0.008689 -0.018812 -0.007741"/><mass value="0.01000"/><inertia ixx="1.9573e-06" ixy="0" ixz="0" iyy="1.9573e-06" iyz="0" izz="1.9573e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.010462 0.006065 0.006997" rpy="0.974279 0.470203 -2.394588"/><geometry><box size="0.014289 0.014289 0.027943"/></geometry></visual>
    <collision><origin xyz="-0.010462 0.006065 0.006997" rpy="0.974279 0.470203 -2.394588"/><geometry><box size="0.014289 0.014289 0.027943"/></geometry></collision>
    <inertial><origin xyz="-0.010462 0.006065 0.006997"/><mass value="0.01000"/><inertia ixx="7.8078e-07" ixy="0" ixz="0" iyy="7.8078e-07" iyz="0" izz="7.8078e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.004958 -0.002232 0.005096" rpy="-0.217280 0.794961 -3.018466"/><geometry><cylinder radius="0.006523" length="0.014904"/></geometry></visual>
    <collision><origin xyz="-0.004958 -0.002232 0.005096" rpy="-0.217280 0.794961 -3.018466"/><geometry><cylinder radius="0.006523" length="0.014904"/></geometry></collision>
    <inertial><origin xyz="-0.004958 -0.002232 0.005096"/><mass value="0.01000"/><inertia ixx="8.8853e-07" ixy="0" ixz="0" iyy="8.8853e-07" iyz="0" izz="8.8853e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.003222 0.000715 0.000034" rpy="1.528396 -1.326649 -1.748156"/><geometry><sphere radius="0.006601"/></geometry></visual>
    <collision><origin xyz="-0.003222 0.000715 0.000034" rpy="1.528396 -1.326649 -1.748156"/><geometry><sphere radius="0.006601"/></geometry></collision>
    <inertial><origin xyz="-0.003222 0.000715 0.000034"/><mass value="0.00400"/><inertia ixx="6.9712e-08" ixy="0" ixz="0" iyy="6.9712e-08" iyz="0" izz="6.9712e-08"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.044477 -0.027698 0.022674" rpy="-1.636425 -0.427620 1.717842"/>
    <axis xyz="-0.414706 0.907996 0.059676"/>
    <limit lower="-0.87935" upper="0.87935" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.063368 -0.341133 0.407209"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08994" upper="0.07661" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.047395" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.38461" upper="-0.05171" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.032182 -0.003265 0.070886" rpy="0.000000 0.039421 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15357" upper="1.35453" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.100657" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.002681 0.070886" rpy="2.867144 -0.598503 -2.558226"/>
    <axis xyz="-0.745292 -0.424217 -0.514373"/>
    <limit lower="-0.01385" upper="0.64598" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.015654 0.005783 -0.027451" rpy="-3.056907 0.540276 -2.624132"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80823" upper="-0.00667" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.022180" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61354" upper="0.16734" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.017926" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63558" upper="0.13281" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.85595" offset="-0.06042"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.011370" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.032182 -0.003063 0.070886" rpy="-1.927060 0.365703 2.453871"/>
    <axis xyz="0.703059 -0.522997 0.481853"/>
    <limit lower="-0.92317" upper="0.10486" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.017378 -0.037625 -0.015482" rpy="2.253494 -0.513849 0.352689"/>
    <axis xyz="-0.654101 -0.605708 -0.453067"/>
    <limit lower="0.05399" upper="0.73359" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.020925 0.012129 0.013994" rpy="-0.971519 -0.183820 -0.050507"/>
    <axis xyz="0.695011 0.086009 0.713836"/>
    <limit lower="-1.04312" upper="-0.09175" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-1.25274" offset="-0.07412"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="-0.009916 -0.004465 0.010192" rpy="2.903650 0.733171 0.126723"/>
  </joint>
</robot>
