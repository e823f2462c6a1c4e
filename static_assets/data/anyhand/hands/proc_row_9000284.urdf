<?xml version="1.0"?>
<robot name="proc_row_9000284">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.051840" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.092440 0.026376 0.103680"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051840" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.092440 0.026376 0.103680"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051840"/><mass value="0.30000"/><inertia ixx="3.2249e-04" ixy="0" ixz="0" iyy="3.2249e-04" iyz="0" izz="3.2249e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006696"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006696"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="8.9676e-08" ixy="0" ixz="0" iyy="8.9676e-08" iyz="0" izz="8.9676e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.017974 -0.000073 -0.016918" rpy="-2.384894 0.340382 1.234985"/><geometry><box size="0.013392 0.013392 0.049367"/></geometry></visual>
    <collision><origin xyz="-0.017974 -0.000073 -0.016918" rpy="-2.384894 0.340382 1.234985"/><geometry><box size="0.013392 0.013392 0.049367"/></geometry></collision>
    <inertial><origin xyz="-0.017974 -0.000073 -0.016918"/><mass value="0.01000"/><inertia ixx="2.4371e-06" ixy="0" ixz="0" iyy="2.4371e-06" iyz="0" izz="2.4371e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000991 -0.000172 0.015102" rpy="-0.041490 0.052020 -0.845755"/><geometry><box size="0.012321 0.012321 0.030271"/></geometry></visual>
    <collision><origin xyz="0.000991 -0.000172 0.015102" rpy="-0.041490 0.052020 -0.845755"/><geometry><box size="0.012321 0.012321 0.030271"/></geometry></collision>
    <inertial><origin xyz="0.000991 -0.000172 0.015102"/><mass value="0.01000"/><inertia ixx="9.1634e-07" ixy="0" ixz="0" iyy="9.1634e-07" iyz="0" izz="9.1634e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.001289 0.000365 -0.003286" rpy="-2.823442 0.224732 0.699763"/><geometry><box size="0.011249 0.011249 0.007097"/></geometry></visual>
    <collision><origin xyz="-0.001289 0.000365 -0.003286" rpy="-2.823442 0.224732 0.699763"/><geometry><box size="0.011249 0.011249 0.007097"/></geometry></collision>
    <inertial><origin xyz="-0.001289 0.000365 -0.003286"/><mass value="0.01000"/><inertia ixx="1.2655e-07" ixy="0" ixz="0" iyy="1.2655e-07" iyz="0" izz="1.2655e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.021646" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006087" length="0.043291"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021646" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006087" length="0.043291"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021646"/><mass value="0.01000"/><inertia ixx="7.4965e-06" ixy="0" ixz="0" iyy="7.4965e-06" iyz="0" izz="7.4965e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004595 0.009587 -0.017381" rpy="2.722313 0.365433 -2.912732"/><geometry><cylinder radius="0.005600" length="0.040749"/></geometry></visual>
    <collision><origin xyz="0.004595 0.009587 -0.017381" rpy="2.722313 0.365433 -2.912732"/><geometry><cylinder radius="0.005600" length="0.040749"/></geometry></collision>
    <inertial><origin xyz="0.004595 0.009587 -0.017381"/><mass value="0.01000"/><inertia ixx="6.6418e-06" ixy="0" ixz="0" iyy="6.6418e-06" iyz="0" izz="6.6418e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.042218 -0.027887 0.037355" rpy="-1.570796 -0.000000 2.214745"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.92000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-3.137289 0.815648 1.100432"/>
    <axis xyz="0.310629 0.889975 -0.333847"/>
    <limit lower="0.01848" upper="1.28351" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.035948 -0.000146 -0.033836" rpy="-2.878205 0.846567 0.385037"/>
    <axis xyz="-0.662269 0.747460 0.051997"/>
    <limit lower="-0.98483" upper="0.11329" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.001983 -0.000344 0.030204" rpy="3.028628 0.438393 -0.202841"/>
    <axis xyz="-0.745758 -0.627842 0.222845"/>
    <limit lower="-0.94671" upper="0.17912" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.002579 0.000731 -0.006571" rpy="2.126240 -1.297763 -3.000872"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.007727 0.111768" rpy="0.000000 0.065496 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.043291" rpy="2.637537 -0.227489 -2.775328"/>
    <axis xyz="-0.909616 -0.211888 -0.357354"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.009190 0.019174 -0.034761" rpy="2.722313 0.365433 -2.912732"/>
  </joint>
</robot>
