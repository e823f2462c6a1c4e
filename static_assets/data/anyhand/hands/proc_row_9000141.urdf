<?xml version="1.0"?>
<robot name="proc_row_9000141">
  <link name="palm">
    <visual><origin xyz="0.040725 0.022246 0.027327" rpy="1.030322 -0.166426 2.169847"/><geometry><box size="0.078951 0.032054 0.107707"/></geometry></visual>
    <collision><origin xyz="0.040725 0.022246 0.027327" rpy="1.030322 -0.166426 2.169847"/><geometry><box size="0.078951 0.032054 0.107707"/></geometry></collision>
    <inertial><origin xyz="0.040725 0.022246 0.027327"/><mass value="0.30000"/><inertia ixx="3.4802e-04" ixy="0" ixz="0" iyy="3.4802e-04" iyz="0" izz="3.4802e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006873"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006873"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="9.4484e-08" ixy="0" ixz="0" iyy="9.4484e-08" iyz="0" izz="9.4484e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.030697" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013747 0.013747 0.061394"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.030697" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013747 0.013747 0.061394"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.030697"/><mass value="0.01000"/><inertia ixx="3.7692e-06" ixy="0" ixz="0" iyy="3.7692e-06" iyz="0" izz="3.7692e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.001389 0.003704 -0.006711" rpy="2.609532 0.025083 2.825469"/><geometry><sphere radius="0.007790"/></geometry></visual>
    <collision><origin xyz="0.001389 0.003704 -0.006711" rpy="2.609532 0.025083 2.825469"/><geometry><sphere radius="0.007790"/></geometry></collision>
    <inertial><origin xyz="0.001389 0.003704 -0.006711"/><mass value="0.01000"/><inertia ixx="2.4273e-07" ixy="0" ixz="0" iyy="2.4273e-07" iyz="0" izz="2.4273e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000000 0.000000 0.002921" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005842"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002921" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005842"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002921"/><mass value="0.00400"/><inertia ixx="5.4612e-08" ixy="0" ixz="0" iyy="5.4612e-08" iyz="0" izz="5.4612e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.022189" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012497 0.012497 0.044378"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022189" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012497 0.012497 0.044378"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022189"/><mass value="0.01000"/><inertia ixx="1.9694e-06" ixy="0" ixz="0" iyy="1.9694e-06" iyz="0" izz="1.9694e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.009925" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005749" length="0.019851"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009925" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005749" length="0.019851"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009925"/><mass value="0.01000"/><inertia ixx="1.5762e-06" ixy="0" ixz="0" iyy="1.5762e-06" iyz="0" izz="1.5762e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.002764 -0.002510 0.001678" rpy="1.144497 0.130743 -0.892646"/><geometry><box size="0.010497 0.010497 0.008186"/></geometry></visual>
    <collision><origin xyz="-0.002764 -0.002510 0.001678" rpy="1.144497 0.130743 -0.892646"/><geometry><box size="0.010497 0.010497 0.008186"/></geometry></collision>
    <inertial><origin xyz="-0.002764 -0.002510 0.001678"/><mass value="0.01000"/><inertia ixx="1.1019e-07" ixy="0" ixz="0" iyy="1.1019e-07" iyz="0" izz="1.1019e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.028365" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006248" length="0.056730"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028365" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006248" length="0.056730"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028365"/><mass value="0.01000"/><inertia ixx="1.2873e-05" ixy="0" ixz="0" iyy="1.2873e-05" iyz="0" izz="1.2873e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014894" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011497 0.011497 0.029788"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014894" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011497 0.011497 0.029788"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014894"/><mass value="0.01000"/><inertia ixx="8.8730e-07" ixy="0" ixz="0" iyy="8.8730e-07" iyz="0" izz="8.8730e-07"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.057914 0.000500 -0.014365" rpy="-2.539675 -0.459737 -1.366692"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.24577" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08811" upper="1.42038" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.061394" rpy="2.637297 -0.179215 2.878591"/>
    <axis xyz="0.950149 -0.310787 0.025080"/>
    <limit lower="-1.09822" upper="0.04709" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="0.002777 0.007407 -0.013422" rpy="2.609532 0.025083 2.825469"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.104855 0.029479 0.048251" rpy="1.040366 -0.198699 2.114545"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07939" upper="1.20728" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.044378" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01798" upper="0.94599" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.019851" rpy="-0.981458 0.741263 0.567485"/>
    <axis xyz="0.621999 -0.772089 -0.130371"/>
    <limit lower="-0.01629" upper="1.00595" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.074133 0.070591 0.060566" rpy="1.022168 -0.133774 2.224358"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11025" upper="-0.04237" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.056730" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13505" upper="-0.23766" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.74671" offset="-0.25602"/>
  </joint>
</robot>
