<?xml version="1.0"?>
<robot name="proc_row_9000305">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.035372" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.039448" length="0.070744"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035372" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.039448" length="0.070744"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035372"/><mass value="0.30000"/><inertia ixx="6.0056e-04" ixy="0" ixz="0" iyy="6.0056e-04" iyz="0" izz="6.0056e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.001100 -0.006442 0.002507" rpy="1.102648 0.653855 -0.129234"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.001100 -0.006442 0.002507" rpy="1.102648 0.653855 -0.129234"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.001100 -0.006442 0.002507"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008304"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008304"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3791e-07" ixy="0" ixz="0" iyy="1.3791e-07" iyz="0" izz="1.3791e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.003421 -0.017425 0.005411" rpy="-1.272911 -0.117541 -2.983692"/><geometry><box size="0.016608 0.016608 0.037127"/></geometry></visual>
    <collision><origin xyz="0.003421 -0.017425 0.005411" rpy="-1.272911 -0.117541 -2.983692"/><geometry><box size="0.016608 0.016608 0.037127"/></geometry></collision>
    <inertial><origin xyz="0.003421 -0.017425 0.005411"/><mass value="0.01000"/><inertia ixx="1.3784e-06" ixy="0" ixz="0" iyy="1.3784e-06" iyz="0" izz="1.3784e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014836" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015279 0.015279 0.029672"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014836" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015279 0.015279 0.029672"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014836"/><mass value="0.01000"/><inertia ixx="8.8042e-07" ixy="0" ixz="0" iyy="8.8042e-07" iyz="0" izz="8.8042e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.003999" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006975"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003999" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006975"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003999"/><mass value="0.01000"/><inertia ixx="1.9462e-07" ixy="0" ixz="0" iyy="1.9462e-07" iyz="0" izz="1.9462e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-3.078646 0.920615 -1.527282"/><geometry><sphere radius="0.007549"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-3.078646 0.920615 -1.527282"/><geometry><sphere radius="0.007549"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1398e-07" ixy="0" ixz="0" iyy="1.1398e-07" iyz="0" izz="1.1398e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.031641" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007549" length="0.063282"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031641" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007549" length="0.063282"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031641"/><mass value="0.01000"/><inertia ixx="1.6018e-05" ixy="0" ixz="0" iyy="1.6018e-05" iyz="0" izz="1.6018e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.023145" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013890 0.013890 0.046290"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023145" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013890 0.013890 0.046290"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023145"/><mass value="0.01000"/><inertia ixx="2.1428e-06" ixy="0" ixz="0" iyy="2.1428e-06" iyz="0" izz="2.1428e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.039448 0.021223" rpy="-2.651927 0.639049 0.197079"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.041500 0.092756 -0.013059" rpy="1.365412 -0.761865 -2.284186"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.16373" upper="1.16373" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.269714 -0.185371 -3.075860"/>
    <axis xyz="-0.980745 -0.156161 0.117271"/>
    <limit lower="0.06831" upper="0.77787" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.006843 -0.034849 0.010821" rpy="-1.272911 -0.117541 -2.983692"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67345" upper="0.18610" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.029672" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29467" upper="0.65333" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.98656" offset="-0.06107"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.007999" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.042260 0.018863 -0.057861" rpy="-0.189369 0.404953 1.739210"/>
    <axis xyz="0.999253 -0.006609 0.038078"/>
    <limit lower="-0.29015" upper="0.29015" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-3.078646 0.920615 -1.527282"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.32719" upper="-0.04494" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.063282" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.22276" upper="-0.26630" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.66794" offset="-0.28628"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.046290" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
