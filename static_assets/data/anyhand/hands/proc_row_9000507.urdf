<?xml version="1.0"?>
<robot name="proc_row_9000507">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.037634" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019153" length="0.075269"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037634" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019153" length="0.075269"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037634"/><mass value="0.50000"/><inertia ixx="1.1331e-03" ixy="0" ixz="0" iyy="1.1331e-03" iyz="0" izz="1.1331e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.026660 -0.008959 0.018083" rpy="0.541303 -0.887910 2.158090"/><geometry><cylinder radius="0.037327" length="0.066873"/></geometry></visual>
    <collision><origin xyz="0.026660 -0.008959 0.018083" rpy="0.541303 -0.887910 2.158090"/><geometry><cylinder radius="0.037327" length="0.066873"/></geometry></collision>
    <inertial><origin xyz="0.026660 -0.008959 0.018083"/><mass value="0.30000"/><inertia ixx="5.3664e-04" ixy="0" ixz="0" iyy="5.3664e-04" iyz="0" izz="5.3664e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.003718 -0.016417 -0.011735" rpy="-2.888392 0.938831 2.103851"/><geometry><box size="0.019527 0.019527 0.041038"/></geometry></visual>
    <collision><origin xyz="0.003718 -0.016417 -0.011735" rpy="-2.888392 0.938831 2.103851"/><geometry><box size="0.019527 0.019527 0.041038"/></geometry></collision>
    <inertial><origin xyz="0.003718 -0.016417 -0.011735"/><mass value="0.01000"/><inertia ixx="1.6841e-06" ixy="0" ixz="0" iyy="1.6841e-06" iyz="0" izz="1.6841e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.016192" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017965 0.017965 0.032385"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016192" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017965 0.017965 0.032385"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016192"/><mass value="0.01000"/><inertia ixx="1.0488e-06" ixy="0" ixz="0" iyy="1.0488e-06" iyz="0" izz="1.0488e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008876"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008876"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5756e-07" ixy="0" ixz="0" iyy="1.5756e-07" iyz="0" izz="1.5756e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018929" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008876" length="0.037859"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018929" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008876" length="0.037859"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018929"/><mass value="0.01000"/><inertia ixx="5.7331e-06" ixy="0" ixz="0" iyy="5.7331e-06" iyz="0" izz="5.7331e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.001164 -0.016012 0.002889" rpy="-1.168829 1.101018 -2.851813"/><geometry><sphere radius="0.016312"/></geometry></visual>
    <collision><origin xyz="-0.001164 -0.016012 0.002889" rpy="-1.168829 1.101018 -2.851813"/><geometry><sphere radius="0.016312"/></geometry></collision>
    <inertial><origin xyz="-0.001164 -0.016012 0.002889"/><mass value="0.01000"/><inertia ixx="1.0644e-06" ixy="0" ixz="0" iyy="1.0644e-06" iyz="0" izz="1.0644e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.020062 -0.039327" rpy="-1.188060 0.514331 -1.984086"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.002367 -0.035522 0.022986" rpy="-1.029493 -0.887910 2.158090"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.031775 0.002890 -0.094060" rpy="1.659066 0.338493 1.451130"/>
    <axis xyz="0.300190 -0.508773 0.806868"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.007436 -0.032833 -0.023470" rpy="-2.888392 0.938831 2.103851"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.032385" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.057687 -0.042072" rpy="1.570796 -0.000000 0.068725"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.28351" upper="0.28351" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06331" upper="0.17992" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.037859" rpy="-1.392292 0.071398 2.020749"/>
    <axis xyz="-0.433815 -0.129352 -0.891669"/>
    <limit lower="0.00308" upper="1.14502" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.83809" offset="0.20387"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.002327 -0.032024 0.005778" rpy="-1.168829 1.101018 -2.851813"/>
  </joint>
</robot>
