<?xml version="1.0"?>
<robot name="proc_circle_9000376">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.028706" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.086833 0.086833 0.057413"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028706" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.086833 0.086833 0.057413"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028706"/><mass value="0.30000"/><inertia ixx="2.2620e-04" ixy="0" ixz="0" iyy="2.2620e-04" iyz="0" izz="2.2620e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010373"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010373"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1518e-07" ixy="0" ixz="0" iyy="2.1518e-07" iyz="0" izz="2.1518e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.012685" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020745 0.020745 0.025369"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012685" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020745 0.020745 0.025369"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012685"/><mass value="0.01000"/><inertia ixx="6.4361e-07" ixy="0" ixz="0" iyy="6.4361e-07" iyz="0" izz="6.4361e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.011380 0.002655 0.002575" rpy="1.273501 0.745865 1.595052"/><geometry><cylinder radius="0.009543" length="0.023932"/></geometry></visual>
    <collision><origin xyz="0.011380 0.002655 0.002575" rpy="1.273501 0.745865 1.595052"/><geometry><cylinder radius="0.009543" length="0.023932"/></geometry></collision>
    <inertial><origin xyz="0.011380 0.002655 0.002575"/><mass value="0.01000"/><inertia ixx="2.2909e-06" ixy="0" ixz="0" iyy="2.2909e-06" iyz="0" izz="2.2909e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010470" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017426 0.017426 0.020940"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010470" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017426 0.017426 0.020940"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010470"/><mass value="0.01000"/><inertia ixx="4.3848e-07" ixy="0" ixz="0" iyy="4.3848e-07" iyz="0" izz="4.3848e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.007186 -0.002038 -0.005592" rpy="-2.837022 -0.891545 -0.660389"/><geometry><cylinder radius="0.007883" length="0.018661"/></geometry></visual>
    <collision><origin xyz="0.007186 -0.002038 -0.005592" rpy="-2.837022 -0.891545 -0.660389"/><geometry><cylinder radius="0.007883" length="0.018661"/></geometry></collision>
    <inertial><origin xyz="0.007186 -0.002038 -0.005592"/><mass value="0.01000"/><inertia ixx="1.3929e-06" ixy="0" ixz="0" iyy="1.3929e-06" iyz="0" izz="1.3929e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010373"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010373"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1518e-07" ixy="0" ixz="0" iyy="2.1518e-07" iyz="0" izz="2.1518e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017432" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010373" length="0.034865"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017432" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010373" length="0.034865"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017432"/><mass value="0.01000"/><inertia ixx="4.8622e-06" ixy="0" ixz="0" iyy="4.8622e-06" iyz="0" izz="4.8622e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016190" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019085 0.019085 0.032379"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016190" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019085 0.019085 0.032379"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016190"/><mass value="0.01000"/><inertia ixx="1.0484e-06" ixy="0" ixz="0" iyy="1.0484e-06" iyz="0" izz="1.0484e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.014090" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017426 0.017426 0.028180"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014090" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017426 0.017426 0.028180"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014090"/><mass value="0.01000"/><inertia ixx="7.9410e-07" ixy="0" ixz="0" iyy="7.9410e-07" iyz="0" izz="7.9410e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.003180 0.000526 0.003008" rpy="-0.816937 0.080634 -1.331459"/><geometry><sphere radius="0.008817"/></geometry></visual>
    <collision><origin xyz="0.003180 0.000526 0.003008" rpy="-0.816937 0.080634 -1.331459"/><geometry><sphere radius="0.008817"/></geometry></collision>
    <inertial><origin xyz="0.003180 0.000526 0.003008"/><mass value="0.00400"/><inertia ixx="1.2437e-07" ixy="0" ixz="0" iyy="1.2437e-07" iyz="0" izz="1.2437e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.041007 0.042824 0.119528" rpy="-2.699710 0.032421 0.128211"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.026960 0.002129 0.069785" rpy="-0.040671 0.000000 -1.491993"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.41478" upper="0.41478" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83556" upper="0.47201" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.025369" rpy="0.800857 -1.256551 -1.628460"/>
    <axis xyz="0.017814 -0.734285 0.678607"/>
    <limit lower="-0.69191" upper="-0.02368" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.022760 0.005311 0.005149" rpy="1.273501 0.745865 1.595052"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72632" upper="0.03631" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.020940" rpy="-2.792021 -0.879057 -0.679661"/>
    <axis xyz="0.496132 -0.385360 0.778043"/>
    <limit lower="0.04597" upper="1.06492" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-1.20497" offset="0.13972"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.026944 0.002328 0.069785" rpy="-0.256182 -0.000000 1.484615"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.48469" upper="0.48469" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17059" upper="1.03675" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.034865" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.24057" upper="1.07584" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.60900" offset="0.39446"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.032379" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06690" upper="0.02103" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.81827" offset="-0.16856"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.028180" rpy="0.173072 -0.805736 1.222634"/>
  </joint>
</robot>
