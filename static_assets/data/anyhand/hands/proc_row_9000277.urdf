<?xml version="1.0"?>
<robot name="proc_row_9000277">
  <link name="palm">
    <visual><origin xyz="-0.024551 0.014761 0.019746" rpy="0.663920 0.766117 -2.837246"/><geometry><box size="0.071070 0.024408 0.069585"/></geometry></visual>
    <collision><origin xyz="-0.024551 0.014761 0.019746" rpy="0.663920 0.766117 -2.837246"/><geometry><box size="0.071070 0.024408 0.069585"/></geometry></collision>
    <inertial><origin xyz="-0.024551 0.014761 0.019746"/><mass value="0.30000"/><inertia ixx="1.5153e-04" ixy="0" ixz="0" iyy="1.5153e-04" iyz="0" izz="1.5153e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.865645 -0.971246 -3.030528"/><geometry><sphere radius="0.009215"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.865645 -0.971246 -3.030528"/><geometry><sphere radius="0.009215"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6983e-07" ixy="0" ixz="0" iyy="1.6983e-07" iyz="0" izz="1.6983e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.002270 -0.009154 0.010005" rpy="-0.305783 0.702761 -1.782042"/><geometry><box size="0.018430 0.018430 0.027498"/></geometry></visual>
    <collision><origin xyz="0.002270 -0.009154 0.010005" rpy="-0.305783 0.702761 -1.782042"/><geometry><box size="0.018430 0.018430 0.027498"/></geometry></collision>
    <inertial><origin xyz="0.002270 -0.009154 0.010005"/><mass value="0.01000"/><inertia ixx="7.5615e-07" ixy="0" ixz="0" iyy="7.5615e-07" iyz="0" izz="7.5615e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.013484" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016956 0.016956 0.026968"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013484" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016956 0.016956 0.026968"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013484"/><mass value="0.01000"/><inertia ixx="7.2729e-07" ixy="0" ixz="0" iyy="7.2729e-07" iyz="0" izz="7.2729e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.011831" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007741" length="0.023662"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011831" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007741" length="0.023662"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011831"/><mass value="0.01000"/><inertia ixx="2.2396e-06" ixy="0" ixz="0" iyy="2.2396e-06" iyz="0" izz="2.2396e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000881 -0.003640 -0.001147" rpy="2.797785 -1.254411 -0.973059"/><geometry><sphere radius="0.007833"/></geometry></visual>
    <collision><origin xyz="0.000881 -0.003640 -0.001147" rpy="2.797785 -1.254411 -0.973059"/><geometry><sphere radius="0.007833"/></geometry></collision>
    <inertial><origin xyz="0.000881 -0.003640 -0.001147"/><mass value="0.00400"/><inertia ixx="9.8163e-08" ixy="0" ixz="0" iyy="9.8163e-08" iyz="0" izz="9.8163e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.018675" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016755 0.016755 0.037350"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018675" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016755 0.016755 0.037350"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018675"/><mass value="0.01000"/><inertia ixx="1.3950e-06" ixy="0" ixz="0" iyy="1.3950e-06" iyz="0" izz="1.3950e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.011735 -0.003972 0.008139" rpy="-0.967073 -0.257016 -2.070661"/><geometry><cylinder radius="0.007707" length="0.029647"/></geometry></visual>
    <collision><origin xyz="0.011735 -0.003972 0.008139" rpy="-0.967073 -0.257016 -2.070661"/><geometry><cylinder radius="0.007707" length="0.029647"/></geometry></collision>
    <inertial><origin xyz="0.011735 -0.003972 0.008139"/><mass value="0.01000"/><inertia ixx="3.5159e-06" ixy="0" ixz="0" iyy="3.5159e-06" iyz="0" izz="3.5159e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.027947" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008377" length="0.055895"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027947" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008377" length="0.055895"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027947"/><mass value="0.01000"/><inertia ixx="1.2497e-05" ixy="0" ixz="0" iyy="1.2497e-05" iyz="0" izz="1.2497e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.026290" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015414 0.015414 0.052579"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026290" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015414 0.015414 0.052579"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026290"/><mass value="0.01000"/><inertia ixx="2.7646e-06" ixy="0" ixz="0" iyy="2.7646e-06" iyz="0" izz="2.7646e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.049498" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016755 0.016755 0.098997"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.049498" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016755 0.016755 0.098997"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.049498"/><mass value="0.01000"/><inertia ixx="9.8004e-06" ixy="0" ixz="0" iyy="9.8004e-06" iyz="0" izz="9.8004e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.026491" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008377" length="0.052982"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026491" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008377" length="0.052982"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026491"/><mass value="0.01000"/><inertia ixx="1.1228e-05" ixy="0" ixz="0" iyy="1.1228e-05" iyz="0" izz="1.1228e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.013561 -0.000860 0.003023" rpy="-1.328769 0.436570 -1.530087"/><geometry><sphere radius="0.013921"/></geometry></visual>
    <collision><origin xyz="0.013561 -0.000860 0.003023" rpy="-1.328769 0.436570 -1.530087"/><geometry><sphere radius="0.013921"/></geometry></collision>
    <inertial><origin xyz="0.013561 -0.000860 0.003023"/><mass value="0.01000"/><inertia ixx="7.7512e-07" ixy="0" ixz="0" iyy="7.7512e-07" iyz="0" izz="7.7512e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.016825 -0.001876 0.017267" rpy="-0.906876 0.766117 -2.837246"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.032949 0.003327 -0.038996" rpy="-0.472391 0.746165 1.892346"/>
    <axis xyz="-0.696662 0.574473 -0.429700"/>
    <limit lower="-0.99511" upper="0.99511" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.971818 -0.353821 -0.457472"/>
    <axis xyz="0.159997 0.746098 0.646327"/>
    <limit lower="-0.87662" upper="0.19989" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.004540 -0.018307 0.020009" rpy="-0.305783 0.702761 -1.782042"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72920" upper="0.10367" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.026968" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.15474" upper="-0.07543" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.000000 0.000000 0.023662" rpy="-1.876147 -0.226852 -1.390113"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.020842 -0.059087 -0.013409" rpy="1.570796 -0.000000 0.007526"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.35473" upper="-0.06472" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.037350" rpy="-0.453975 -0.913541 2.432207"/>
    <axis xyz="0.463563 0.848819 -0.254196"/>
    <limit lower="-1.40290" upper="0.08090" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.023471 -0.007943 0.016278" rpy="2.163252 0.612455 -3.085607"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.006947 -0.059087 -0.015361" rpy="1.570796 -0.000000 0.052904"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.055895" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.006947 -0.059087 -0.012918" rpy="1.570796 -0.000000 -0.021434"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.38931" upper="-0.01862" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.098997" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.020842 -0.059087 -0.016741" rpy="1.570796 -0.000000 -0.059558"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17993" upper="1.01540" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.052982" rpy="-0.276981 -1.343034 1.406725"/>
    <axis xyz="-0.036881 0.905456 0.422834"/>
    <limit lower="-1.21499" upper="0.37396" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.24564" offset="0.09983"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.027122 -0.001719 0.006047" rpy="0.550893 0.347887 -1.306702"/>
  </joint>
</robot>
