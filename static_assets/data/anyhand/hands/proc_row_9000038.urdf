<?xml version="1.0"?>
<robot name="proc_row_9000038">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.054332" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.098879 0.016104 0.108664"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054332" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.098879 0.016104 0.108664"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054332"/><mass value="0.30000"/><inertia ixx="3.5424e-04" ixy="0" ixz="0" iyy="3.5424e-04" iyz="0" izz="3.5424e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.027553" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007434" length="0.055105"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027553" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007434" length="0.055105"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027553"/><mass value="0.01000"/><inertia ixx="1.2146e-05" ixy="0" ixz="0" iyy="1.2146e-05" iyz="0" izz="1.2146e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012526" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006840" length="0.025051"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012526" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006840" length="0.025051"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012526"/><mass value="0.01000"/><inertia ixx="2.5103e-06" ixy="0" ixz="0" iyy="2.5103e-06" iyz="0" izz="2.5103e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.091816 -0.878560 0.791865"/><geometry><sphere radius="0.006759"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.091816 -0.878560 0.791865"/><geometry><sphere radius="0.006759"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.1358e-08" ixy="0" ixz="0" iyy="9.1358e-08" iyz="0" izz="9.1358e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.011589 0.008725 -0.020585" rpy="-2.535063 0.101261 -1.070155"/><geometry><cylinder radius="0.006759" length="0.050366"/></geometry></visual>
    <collision><origin xyz="0.011589 0.008725 -0.020585" rpy="-2.535063 0.101261 -1.070155"/><geometry><cylinder radius="0.006759" length="0.050366"/></geometry></collision>
    <inertial><origin xyz="0.011589 0.008725 -0.020585"/><mass value="0.01000"/><inertia ixx="1.0147e-05" ixy="0" ixz="0" iyy="1.0147e-05" iyz="0" izz="1.0147e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.005768 0.007402 -0.011193" rpy="2.672515 0.537232 -1.689386"/><geometry><cylinder radius="0.006218" length="0.029212"/></geometry></visual>
    <collision><origin xyz="-0.005768 0.007402 -0.011193" rpy="2.672515 0.537232 -1.689386"/><geometry><cylinder radius="0.006218" length="0.029212"/></geometry></collision>
    <inertial><origin xyz="-0.005768 0.007402 -0.011193"/><mass value="0.01000"/><inertia ixx="3.4134e-06" ixy="0" ixz="0" iyy="3.4134e-06" iyz="0" izz="3.4134e-06"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.042019 -0.026376 0.026267" rpy="-1.570796 -0.000000 2.665871"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.055105" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.025051" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.001391 0.117423" rpy="-0.789999 0.505901 -1.048816"/>
    <axis xyz="0.758252 -0.649329 -0.058520"/>
    <limit lower="-0.43155" upper="0.43155" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.499211 -0.664037 -0.772787"/>
    <axis xyz="0.477530 -0.872781 -0.101088"/>
    <limit lower="0.05218" upper="1.28445" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.023178 0.017450 -0.041170" rpy="-0.512396 -1.017647 0.530553"/>
    <axis xyz="0.101645 0.853095 0.511760"/>
    <limit lower="-1.52532" upper="-0.03096" effort="2" velocity="4"/>
  </joint>
</robot>
