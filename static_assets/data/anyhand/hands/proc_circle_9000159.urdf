<?xml version="1.0"?>
<robot name="proc_circle_9000159">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.070153" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013959" length="0.140306"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.070153" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013959" length="0.140306"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.070153"/><mass value="0.50000"/><inertia ixx="3.9372e-03" ixy="0" ixz="0" iyy="3.9372e-03" iyz="0" izz="3.9372e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.011676 -0.003569 0.010123" rpy="0.833406 -0.319846 -0.995953"/><geometry><cylinder radius="0.058041" length="0.031719"/></geometry></visual>
    <collision><origin xyz="-0.011676 -0.003569 0.010123" rpy="0.833406 -0.319846 -0.995953"/><geometry><cylinder radius="0.058041" length="0.031719"/></geometry></collision>
    <inertial><origin xyz="-0.011676 -0.003569 0.010123"/><mass value="0.30000"/><inertia ixx="4.0425e-04" ixy="0" ixz="0" iyy="4.0425e-04" iyz="0" izz="4.0425e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.049925" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007233" length="0.099850"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.049925" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007233" length="0.099850"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.049925"/><mass value="0.01000"/><inertia ixx="3.9880e-05" ixy="0" ixz="0" iyy="3.9880e-05" iyz="0" izz="3.9880e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.012186 -0.003588 0.010205" rpy="-0.893952 0.014847 -1.845240"/><geometry><cylinder radius="0.007233" length="0.032589"/></geometry></visual>
    <collision><origin xyz="0.012186 -0.003588 0.010205" rpy="-0.893952 0.014847 -1.845240"/><geometry><cylinder radius="0.007233" length="0.032589"/></geometry></collision>
    <inertial><origin xyz="0.012186 -0.003588 0.010205"/><mass value="0.01000"/><inertia ixx="4.2481e-06" ixy="0" ixz="0" iyy="4.2481e-06" iyz="0" izz="4.2481e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014983" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006654" length="0.029965"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014983" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006654" length="0.029965"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014983"/><mass value="0.01000"/><inertia ixx="3.5917e-06" ixy="0" ixz="0" iyy="3.5917e-06" iyz="0" izz="3.5917e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.012766 0.001838 0.005856" rpy="1.111081 -0.371643 -1.535936"/><geometry><cylinder radius="0.007233" length="0.028329"/></geometry></visual>
    <collision><origin xyz="-0.012766 0.001838 0.005856" rpy="1.111081 -0.371643 -1.535936"/><geometry><cylinder radius="0.007233" length="0.028329"/></geometry></collision>
    <inertial><origin xyz="-0.012766 0.001838 0.005856"/><mass value="0.01000"/><inertia ixx="3.2101e-06" ixy="0" ixz="0" iyy="3.2101e-06" iyz="0" izz="3.2101e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011686" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013308 0.013308 0.023371"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011686" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013308 0.013308 0.023371"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011686"/><mass value="0.01000"/><inertia ixx="5.4622e-07" ixy="0" ixz="0" iyy="5.4622e-07" iyz="0" izz="5.4622e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.007086 -0.002129 0.003108" rpy="-0.760744 -1.006651 1.136664"/><geometry><cylinder radius="0.006075" length="0.016050"/></geometry></visual>
    <collision><origin xyz="-0.007086 -0.002129 0.003108" rpy="-0.760744 -1.006651 1.136664"/><geometry><cylinder radius="0.006075" length="0.016050"/></geometry></collision>
    <inertial><origin xyz="-0.007086 -0.002129 0.003108"/><mass value="0.01000"/><inertia ixx="1.0304e-06" ixy="0" ixz="0" iyy="1.0304e-06" iyz="0" izz="1.0304e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000000 0.000000 0.005467" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005497" length="0.010935"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005467" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005497" length="0.010935"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005467"/><mass value="0.01000"/><inertia ixx="4.7828e-07" ixy="0" ixz="0" iyy="4.7828e-07" iyz="0" izz="4.7828e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.024733" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014465 0.014465 0.049467"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024733" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014465 0.014465 0.049467"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024733"/><mass value="0.01000"/><inertia ixx="2.4470e-06" ixy="0" ixz="0" iyy="2.4470e-06" iyz="0" izz="2.4470e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.019598" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006654" length="0.039196"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019598" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006654" length="0.039196"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019598"/><mass value="0.01000"/><inertia ixx="6.1455e-06" ixy="0" ixz="0" iyy="6.1455e-06" iyz="0" izz="6.1455e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009657" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.012151 0.012151 0.019314"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009657" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.012151 0.012151 0.019314"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009657"/><mass value="0.01000"/><inertia ixx="3.7305e-07" ixy="0" ixz="0" iyy="3.7305e-07" iyz="0" izz="3.7305e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="2.802622 -0.827431 -2.274214"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.003950 -0.039974 0.045511" rpy="0.384802 0.690514 -2.028750"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.16190" upper="0.27379" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.099850" rpy="-2.214204 -1.151155 2.636909"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.022336 0.028790 0.048550" rpy="-1.276103 -0.624524 2.138180"/>
    <axis xyz="-0.270981 -0.962470 -0.014846"/>
    <limit lower="-0.36595" upper="1.34118" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.024372 -0.007177 0.020409" rpy="-0.893952 0.014847 -1.845240"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.12281" upper="1.15907" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.029965" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.056226 0.021786 0.006990" rpy="-1.481695 0.807107 0.732821"/>
    <axis xyz="-0.032474 0.931166 -0.363147"/>
    <limit lower="-0.71035" upper="0.25933" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.025531 0.003677 0.011711" rpy="1.111081 -0.371643 -1.535936"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.05143" upper="0.83139" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.023371" rpy="-0.600604 1.082132 -1.071186"/>
    <axis xyz="0.224905 0.485093 0.845046"/>
    <limit lower="-0.14026" upper="0.66126" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.014172 -0.004258 0.006216" rpy="-0.760744 -1.006651 1.136664"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.02288" upper="0.68601" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.010935" rpy="-1.319081 0.541836 0.489463"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.043575 -0.042250 -0.000996" rpy="-0.803251 0.495328 2.331893"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.34740" upper="0.84581" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.049467" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05599" upper="1.25485" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.039196" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03722" upper="1.22816" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.019314" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
</robot>
