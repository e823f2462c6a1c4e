<?xml version="1.0"?>
<robot name="proc_circle_9000427">
  <link name="palm">
    <visual><origin xyz="-0.003641 -0.002521 0.021214" rpy="-0.078777 0.190308 -2.931223"/><geometry><cylinder radius="0.053824" length="0.043343"/></geometry></visual>
    <collision><origin xyz="-0.003641 -0.002521 0.021214" rpy="-0.078777 0.190308 -2.931223"/><geometry><cylinder radius="0.053824" length="0.043343"/></geometry></collision>
    <inertial><origin xyz="-0.003641 -0.002521 0.021214"/><mass value="0.30000"/><inertia ixx="3.4764e-04" ixy="0" ixz="0" iyy="3.4764e-04" iyz="0" izz="3.4764e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009722"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009722"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8903e-07" ixy="0" ixz="0" iyy="1.8903e-07" iyz="0" izz="1.8903e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.021444 0.017301 0.010704" rpy="1.188214 0.245418 2.152227"/><geometry><box size="0.019444 0.019444 0.059119"/></geometry></visual>
    <collision><origin xyz="0.021444 0.017301 0.010704" rpy="1.188214 0.245418 2.152227"/><geometry><box size="0.019444 0.019444 0.059119"/></geometry></collision>
    <inertial><origin xyz="0.021444 0.017301 0.010704"/><mass value="0.01000"/><inertia ixx="3.4950e-06" ixy="0" ixz="0" iyy="3.4950e-06" iyz="0" izz="3.4950e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.019011" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017888 0.017888 0.038022"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019011" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017888 0.017888 0.038022"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019011"/><mass value="0.01000"/><inertia ixx="1.4457e-06" ixy="0" ixz="0" iyy="1.4457e-06" iyz="0" izz="1.4457e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009722"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009722"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8903e-07" ixy="0" ixz="0" iyy="1.8903e-07" iyz="0" izz="1.8903e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.007678 0.010302 -0.028895" rpy="2.730709 -0.081316 -2.685459"/><geometry><box size="0.019444 0.019444 0.063245"/></geometry></visual>
    <collision><origin xyz="-0.007678 0.010302 -0.028895" rpy="2.730709 -0.081316 -2.685459"/><geometry><box size="0.019444 0.019444 0.063245"/></geometry></collision>
    <inertial><origin xyz="-0.007678 0.010302 -0.028895"/><mass value="0.01000"/><inertia ixx="4.0000e-06" ixy="0" ixz="0" iyy="4.0000e-06" iyz="0" izz="4.0000e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.004842" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008944"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004842" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008944"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004842"/><mass value="0.01000"/><inertia ixx="3.1999e-07" ixy="0" ixz="0" iyy="3.1999e-07" iyz="0" izz="3.1999e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.011917 -0.044093 0.048967" rpy="-0.401942 0.158676 3.050048"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.31332" upper="0.31332" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.016741 -0.811682 -2.456011"/>
    <axis xyz="0.532763 -0.810637 0.242962"/>
    <limit lower="-1.24271" upper="0.21813" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.042888 0.034603 0.021409" rpy="1.188214 0.245418 2.152227"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.59934" upper="-0.04413" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.99615" offset="-0.31141"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.003140 0.030803 0.059374" rpy="-0.105491 -0.145908 -0.184073"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.35973" upper="0.35973" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="2.799105 0.245240 -2.745031"/>
    <axis xyz="0.894796 0.439025 -0.081227"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.015355 0.020604 -0.057790" rpy="2.730709 -0.081316 -2.685459"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.009683" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
