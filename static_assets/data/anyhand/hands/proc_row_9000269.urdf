<?xml version="1.0"?>
<robot name="proc_row_9000269">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.054940" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.031185" length="0.109881"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054940" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.031185" length="0.109881"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054940"/><mass value="0.30000"/><inertia ixx="1.4489e-03" ixy="0" ixz="0" iyy="1.4489e-03" iyz="0" izz="1.4489e-03"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007279"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007279"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0597e-07" ixy="0" ixz="0" iyy="1.0597e-07" iyz="0" izz="1.0597e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.027799" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007279" length="0.055598"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027799" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007279" length="0.055598"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027799"/><mass value="0.01000"/><inertia ixx="1.2365e-05" ixy="0" ixz="0" iyy="1.2365e-05" iyz="0" izz="1.2365e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.009937 0.000519 0.004370" rpy="1.156837 -0.027044 1.634893"/><geometry><cylinder radius="0.006697" length="0.021736"/></geometry></visual>
    <collision><origin xyz="0.009937 0.000519 0.004370" rpy="1.156837 -0.027044 1.634893"/><geometry><cylinder radius="0.006697" length="0.021736"/></geometry></collision>
    <inertial><origin xyz="0.009937 0.000519 0.004370"/><mass value="0.01000"/><inertia ixx="1.8899e-06" ixy="0" ixz="0" iyy="1.8899e-06" iyz="0" izz="1.8899e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.024056" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006617" length="0.048112"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024056" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006617" length="0.048112"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024056"/><mass value="0.01000"/><inertia ixx="9.2591e-06" ixy="0" ixz="0" iyy="9.2591e-06" iyz="0" izz="9.2591e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.022088" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012176 0.012176 0.044175"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022088" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012176 0.012176 0.044175"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022088"/><mass value="0.01000"/><inertia ixx="1.9514e-06" ixy="0" ixz="0" iyy="1.9514e-06" iyz="0" izz="1.9514e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000438 -0.001443 0.002374" rpy="-0.342715 -0.459913 2.542772"/><geometry><sphere radius="0.005625"/></geometry></visual>
    <collision><origin xyz="0.000438 -0.001443 0.002374" rpy="-0.342715 -0.459913 2.542772"/><geometry><sphere radius="0.005625"/></geometry></collision>
    <inertial><origin xyz="0.000438 -0.001443 0.002374"/><mass value="0.00400"/><inertia ixx="5.0621e-08" ixy="0" ixz="0" iyy="5.0621e-08" iyz="0" izz="5.0621e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.012307 0.019513 -0.014260" rpy="-2.269702 0.614212 0.111667"/><geometry><cylinder radius="0.006617" length="0.054243"/></geometry></visual>
    <collision><origin xyz="-0.012307 0.019513 -0.014260" rpy="-2.269702 0.614212 0.111667"/><geometry><cylinder radius="0.006617" length="0.054243"/></geometry></collision>
    <inertial><origin xyz="-0.012307 0.019513 -0.014260"/><mass value="0.01000"/><inertia ixx="1.1769e-05" ixy="0" ixz="0" iyy="1.1769e-05" iyz="0" izz="1.1769e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.024103" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012176 0.012176 0.048205"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024103" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012176 0.012176 0.048205"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024103"/><mass value="0.01000"/><inertia ixx="2.3238e-06" ixy="0" ixz="0" iyy="2.3238e-06" iyz="0" izz="2.3238e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.027209 -0.046432 0.043436" rpy="-1.570796 -0.000000 2.210268"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.65467" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27796" upper="-0.00781" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.055598" rpy="0.118294 -1.153905 -1.729590"/>
    <axis xyz="0.064029 -0.997582 -0.027040"/>
    <limit lower="-1.49692" upper="0.15659" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.014397 -0.004770 0.118498" rpy="0.000000 0.049426 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.048112" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.044175" rpy="-0.546350 -0.156535 -2.417852"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.014397 -0.000586 0.118498" rpy="2.237329 0.398396 -0.409244"/>
    <axis xyz="0.812138 0.091068 -0.576314"/>
    <limit lower="0.09547" upper="1.49032" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.024615 0.039026 -0.028520" rpy="-2.269702 0.614212 0.111667"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02899" upper="1.35198" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.048205" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
