<?xml version="1.0"?>
<robot name="proc_opposed_9000346">
  <link name="palm">
    <visual><origin xyz="0.000752 0.015166 0.005037" rpy="-1.242413 -0.218721 -0.123309"/><geometry><box size="0.048812 0.089310 0.031996"/></geometry></visual>
    <collision><origin xyz="0.000752 0.015166 0.005037" rpy="-1.242413 -0.218721 -0.123309"/><geometry><box size="0.048812 0.089310 0.031996"/></geometry></collision>
    <inertial><origin xyz="0.000752 0.015166 0.005037"/><mass value="0.30000"/><inertia ixx="2.3929e-04" ixy="0" ixz="0" iyy="2.3929e-04" iyz="0" izz="2.3929e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.012343 0.002463 -0.006899" rpy="2.742073 -1.021902 -2.878973"/><geometry><cylinder radius="0.007630" length="0.028705"/></geometry></visual>
    <collision><origin xyz="-0.012343 0.002463 -0.006899" rpy="2.742073 -1.021902 -2.878973"/><geometry><cylinder radius="0.007630" length="0.028705"/></geometry></collision>
    <inertial><origin xyz="-0.012343 0.002463 -0.006899"/><mass value="0.01000"/><inertia ixx="3.2960e-06" ixy="0" ixz="0" iyy="3.2960e-06" iyz="0" izz="3.2960e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.006064 -0.011464 0.000488" rpy="1.533184 -0.031533 0.487742"/><geometry><cylinder radius="0.007020" length="0.025956"/></geometry></visual>
    <collision><origin xyz="0.006064 -0.011464 0.000488" rpy="1.533184 -0.031533 0.487742"/><geometry><cylinder radius="0.007020" length="0.025956"/></geometry></collision>
    <inertial><origin xyz="0.006064 -0.011464 0.000488"/><mass value="0.01000"/><inertia ixx="2.6948e-06" ixy="0" ixz="0" iyy="2.6948e-06" iyz="0" izz="2.6948e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.004239 -0.009389 0.001577" rpy="-1.216885 1.119069 -2.396556"/><geometry><box size="0.012819 0.012819 0.020842"/></geometry></visual>
    <collision><origin xyz="0.004239 -0.009389 0.001577" rpy="-1.216885 1.119069 -2.396556"/><geometry><box size="0.012819 0.012819 0.020842"/></geometry></collision>
    <inertial><origin xyz="0.004239 -0.009389 0.001577"/><mass value="0.01000"/><inertia ixx="4.3440e-07" ixy="0" ixz="0" iyy="4.3440e-07" iyz="0" izz="4.3440e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.022335" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015261 0.015261 0.044670"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022335" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015261 0.015261 0.044670"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022335"/><mass value="0.01000"/><inertia ixx="1.9954e-06" ixy="0" ixz="0" iyy="1.9954e-06" iyz="0" izz="1.9954e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.019008" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007020" length="0.038015"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019008" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007020" length="0.038015"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019008"/><mass value="0.01000"/><inertia ixx="5.7806e-06" ixy="0" ixz="0" iyy="5.7806e-06" iyz="0" izz="5.7806e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.007129 0.000975 -0.006203" rpy="2.283514 -0.053966 -1.753235"/><geometry><sphere radius="0.009500"/></geometry></visual>
    <collision><origin xyz="-0.007129 0.000975 -0.006203" rpy="2.283514 -0.053966 -1.753235"/><geometry><sphere radius="0.009500"/></geometry></collision>
    <inertial><origin xyz="-0.007129 0.000975 -0.006203"/><mass value="0.01000"/><inertia ixx="3.6099e-07" ixy="0" ixz="0" iyy="3.6099e-07" iyz="0" izz="3.6099e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.022450" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015261 0.015261 0.044900"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022450" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015261 0.015261 0.044900"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022450"/><mass value="0.01000"/><inertia ixx="2.0160e-06" ixy="0" ixz="0" iyy="2.0160e-06" iyz="0" izz="2.0160e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.007619" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014040 0.014040 0.015239"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007619" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014040 0.014040 0.015239"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007619"/><mass value="0.01000"/><inertia ixx="2.3221e-07" ixy="0" ixz="0" iyy="2.3221e-07" iyz="0" izz="2.3221e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.538151 -1.178448 -2.261168"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.002380 0.050731 -0.020182" rpy="-1.694263 0.386196 -2.179785"/>
    <axis xyz="0.503855 0.135451 -0.853102"/>
    <limit lower="-0.98212" upper="0.18068" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.024685 0.004926 -0.013797" rpy="1.320647 -0.546192 -3.043405"/>
    <axis xyz="0.882954 0.468399 0.031528"/>
    <limit lower="0.04774" upper="1.27550" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.012128 -0.022927 0.000976" rpy="2.576225 -1.034217 -1.832216"/>
    <axis xyz="0.320870 0.295960 0.899695"/>
    <limit lower="-0.85467" upper="-0.01523" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.008478 -0.018777 0.003153" rpy="1.930727 -0.602534 2.994079"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.022373 0.047663 -0.014638" rpy="-1.268128 -0.218721 -0.123309"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.28969" upper="0.96418" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.044670" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81999" upper="0.09159" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.038015" rpy="2.985761 0.848713 -1.848446"/>
    <axis xyz="-0.181164 -0.981973 0.053940"/>
    <limit lower="-0.17024" upper="0.85173" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.014258 0.001949 -0.012406" rpy="2.283514 -0.053966 -1.753235"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.006086 0.029725 0.043620" rpy="1.205090 0.218721 3.018283"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29146" upper="1.39551" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.044900" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02221" upper="1.07203" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.015239" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
