<?xml version="1.0"?>
<robot name="proc_circle_9000260">
  <link name="palm">
    <visual><origin xyz="-0.004393 0.010098 -0.019601" rpy="2.630304 -0.025123 -2.776007"/><geometry><cylinder radius="0.049324" length="0.044965"/></geometry></visual>
    <collision><origin xyz="-0.004393 0.010098 -0.019601" rpy="2.630304 -0.025123 -2.776007"/><geometry><cylinder radius="0.049324" length="0.044965"/></geometry></collision>
    <inertial><origin xyz="-0.004393 0.010098 -0.019601"/><mass value="0.30000"/><inertia ixx="2.9194e-04" ixy="0" ixz="0" iyy="2.9194e-04" iyz="0" izz="2.9194e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.031450" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.021258 0.021258 0.062901"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.031450" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.021258 0.021258 0.062901"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.031450"/><mass value="0.01000"/><inertia ixx="3.9565e-06" ixy="0" ixz="0" iyy="3.9565e-06" iyz="0" izz="3.9565e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000370 0.011446 0.024690" rpy="-0.288360 0.329385 0.796341"/><geometry><cylinder radius="0.010629" length="0.054433"/></geometry></visual>
    <collision><origin xyz="0.000370 0.011446 0.024690" rpy="-0.288360 0.329385 0.796341"/><geometry><cylinder radius="0.010629" length="0.054433"/></geometry></collision>
    <inertial><origin xyz="0.000370 0.011446 0.024690"/><mass value="0.01000"/><inertia ixx="1.1852e-05" ixy="0" ixz="0" iyy="1.1852e-05" iyz="0" izz="1.1852e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015925" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.019557 0.019557 0.031850"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015925" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.019557 0.019557 0.031850"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015925"/><mass value="0.01000"/><inertia ixx="1.0144e-06" ixy="0" ixz="0" iyy="1.0144e-06" iyz="0" izz="1.0144e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.015158" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.021258 0.021258 0.030317"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.015158" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.021258 0.021258 0.030317"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.015158"/><mass value="0.01000"/><inertia ixx="9.1910e-07" ixy="0" ixz="0" iyy="9.1910e-07" iyz="0" izz="9.1910e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014964" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009779" length="0.029928"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014964" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009779" length="0.029928"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014964"/><mass value="0.01000"/><inertia ixx="3.5828e-06" ixy="0" ixz="0" iyy="3.5828e-06" iyz="0" izz="3.5828e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 -0.000000 0.013793" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.013793"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013793" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.013793"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013793"/><mass value="0.01000"/><inertia ixx="7.6100e-07" ixy="0" ixz="0" iyy="7.6100e-07" iyz="0" izz="7.6100e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.005733 0.055002 -0.036441" rpy="2.556875 -0.252615 3.074516"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.39132" upper="1.31738" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.062901" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.013489 0.009637 -0.064119" rpy="-2.757203 -0.305143 1.753343"/>
    <axis xyz="0.661732 0.676375 -0.323461"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000740 0.022891 0.049380" rpy="-0.288360 0.329385 0.796341"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.031850" rpy="1.355825 -0.644489 0.618384"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.038972 0.008728 -0.052831" rpy="2.976101 0.504308 -0.972637"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.48737" upper="0.93349" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.030317" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.29761" upper="0.06063" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 -0.000000 0.029928" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.16422" upper="1.49325" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-0.90488" offset="0.26908"/>
  </joint>
</robot>
