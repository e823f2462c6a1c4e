<?xml version="1.0"?>
<robot name="proc_circle_9000307">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014901" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.060264" length="0.029802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014901" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.060264" length="0.029802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014901"/><mass value="0.30000"/><inertia ixx="4.3581e-04" ixy="0" ixz="0" iyy="4.3581e-04" iyz="0" izz="4.3581e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016902" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008228" length="0.033804"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016902" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008228" length="0.033804"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016902"/><mass value="0.01000"/><inertia ixx="4.5708e-06" ixy="0" ixz="0" iyy="4.5708e-06" iyz="0" izz="4.5708e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.012200" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007570" length="0.024401"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.012200" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007570" length="0.024401"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.012200"/><mass value="0.01000"/><inertia ixx="2.3816e-06" ixy="0" ixz="0" iyy="2.3816e-06" iyz="0" izz="2.3816e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.002160 0.001200 -0.000098" rpy="1.611913 -0.285701 2.066270"/><geometry><sphere radius="0.006912"/></geometry></visual>
    <collision><origin xyz="0.002160 0.001200 -0.000098" rpy="1.611913 -0.285701 2.066270"/><geometry><sphere radius="0.006912"/></geometry></collision>
    <inertial><origin xyz="0.002160 0.001200 -0.000098"/><mass value="0.01000"/><inertia ixx="1.9109e-07" ixy="0" ixz="0" iyy="1.9109e-07" iyz="0" izz="1.9109e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.018167 -0.004114 -0.000524" rpy="1.768879 -1.427468 -1.544192"/><geometry><cylinder radius="0.008228" length="0.037269"/></geometry></visual>
    <collision><origin xyz="-0.018167 -0.004114 -0.000524" rpy="1.768879 -1.427468 -1.544192"/><geometry><cylinder radius="0.008228" length="0.037269"/></geometry></collision>
    <inertial><origin xyz="-0.018167 -0.004114 -0.000524"/><mass value="0.01000"/><inertia ixx="5.5558e-06" ixy="0" ixz="0" iyy="5.5558e-06" iyz="0" izz="5.5558e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.014653 -0.004670 0.004445" rpy="-1.224495 -0.612718 -2.083937"/><geometry><cylinder radius="0.007570" length="0.032017"/></geometry></visual>
    <collision><origin xyz="0.014653 -0.004670 0.004445" rpy="-1.224495 -0.612718 -2.083937"/><geometry><cylinder radius="0.007570" length="0.032017"/></geometry></collision>
    <inertial><origin xyz="0.014653 -0.004670 0.004445"/><mass value="0.01000"/><inertia ixx="4.1003e-06" ixy="0" ixz="0" iyy="4.1003e-06" iyz="0" izz="4.1003e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.015398" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013824 0.013824 0.030797"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015398" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013824 0.013824 0.030797"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015398"/><mass value="0.01000"/><inertia ixx="9.4844e-07" ixy="0" ixz="0" iyy="9.4844e-07" iyz="0" izz="9.4844e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.016397" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.016457 0.016457 0.032793"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016397" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.016457 0.016457 0.032793"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016397"/><mass value="0.01000"/><inertia ixx="1.0754e-06" ixy="0" ixz="0" iyy="1.0754e-06" iyz="0" izz="1.0754e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016084" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007570" length="0.032169"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016084" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007570" length="0.032169"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016084"/><mass value="0.01000"/><inertia ixx="4.1393e-06" ixy="0" ixz="0" iyy="4.1393e-06" iyz="0" izz="4.1393e-06"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.008880 -0.045171 -0.040031" rpy="2.952597 -0.000000 -0.194104"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.33312" upper="1.07444" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.033804" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.86148" upper="0.41642" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.83684" offset="0.08765"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.024401" rpy="1.651895 -1.062330 2.784787"/>
    <axis xyz="-0.456176 0.844083 0.281830"/>
    <limit lower="-0.10364" upper="0.84405" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.60224" offset="0.14698"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.004319 0.002400 -0.000195" rpy="-2.428977 0.010849 -1.197905"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.026812 0.037422 -0.040031" rpy="1.438484 -1.237262 -0.960698"/>
    <axis xyz="-0.003800 0.142788 -0.989746"/>
    <limit lower="-0.78265" upper="0.49482" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.036334 -0.008228 -0.001048" rpy="-1.047668 0.432345 -3.013868"/>
    <axis xyz="-0.401612 -0.712724 0.575093"/>
    <limit lower="-0.17113" upper="0.98167" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.029305 -0.009340 0.008890" rpy="-1.224495 -0.612718 -2.083937"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82598" upper="-0.00134" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-0.62859" offset="-0.15892"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.046021 0.001181 -0.040031" rpy="2.877846 -0.000000 1.596456"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.45841" upper="1.29318" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.032793" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12488" upper="1.00148" effort="2" velocity="4"/>
  </joint>
</robot>
