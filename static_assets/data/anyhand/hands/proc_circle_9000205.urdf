<?xml version="1.0"?>
<robot name="proc_circle_9000205">
  <link name="post">
    <visual><origin xyz="0.093187 0.057048 0.039277" rpy="1.008637 -0.883231 2.573182"/><geometry><cylinder radius="0.024637" length="0.232216"/></geometry></visual>
    <collision><origin xyz="0.093187 0.057048 0.039277" rpy="1.008637 -0.883231 2.573182"/><geometry><cylinder radius="0.024637" length="0.232216"/></geometry></collision>
    <inertial><origin xyz="0.093187 0.057048 0.039277"/><mass value="0.50000"/><inertia ixx="1.0785e-02" ixy="0" ixz="0" iyy="1.0785e-02" iyz="0" izz="1.0785e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.015612 0.002627 -0.022072" rpy="3.074197 -0.619025 3.090692"/><geometry><cylinder radius="0.050517" length="0.054326"/></geometry></visual>
    <collision><origin xyz="-0.015612 0.002627 -0.022072" rpy="3.074197 -0.619025 3.090692"/><geometry><cylinder radius="0.050517" length="0.054326"/></geometry></collision>
    <inertial><origin xyz="-0.015612 0.002627 -0.022072"/><mass value="0.30000"/><inertia ixx="3.5415e-04" ixy="0" ixz="0" iyy="3.5415e-04" iyz="0" izz="3.5415e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008397"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008397"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4104e-07" ixy="0" ixz="0" iyy="1.4104e-07" iyz="0" izz="1.4104e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.018256" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016795 0.016795 0.036511"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018256" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016795 0.016795 0.036511"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018256"/><mass value="0.01000"/><inertia ixx="1.3331e-06" ixy="0" ixz="0" iyy="1.3331e-06" iyz="0" izz="1.3331e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012854" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015451 0.015451 0.025708"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012854" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015451 0.015451 0.025708"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012854"/><mass value="0.01000"/><inertia ixx="6.6090e-07" ixy="0" ixz="0" iyy="6.6090e-07" iyz="0" izz="6.6090e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.230850 -0.570401 -0.522826"/><geometry><sphere radius="0.008397"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.230850 -0.570401 -0.522826"/><geometry><sphere radius="0.008397"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4104e-07" ixy="0" ixz="0" iyy="1.4104e-07" iyz="0" izz="1.4104e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014056" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.016795 0.016795 0.028113"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014056" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.016795 0.016795 0.028113"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014056"/><mass value="0.01000"/><inertia ixx="7.9032e-07" ixy="0" ixz="0" iyy="7.9032e-07" iyz="0" izz="7.9032e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.010237" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007726" length="0.020475"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010237" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007726" length="0.020475"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010237"/><mass value="0.01000"/><inertia ixx="1.6768e-06" ixy="0" ixz="0" iyy="1.6768e-06" iyz="0" izz="1.6768e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.004674 -0.006088 -0.001606" rpy="-1.787648 -0.311216 -2.419408"/><geometry><cylinder radius="0.007054" length="0.015683"/></geometry></visual>
    <collision><origin xyz="0.004674 -0.006088 -0.001606" rpy="-1.787648 -0.311216 -2.419408"/><geometry><cylinder radius="0.007054" length="0.015683"/></geometry></collision>
    <inertial><origin xyz="0.004674 -0.006088 -0.001606"/><mass value="0.01000"/><inertia ixx="9.8378e-07" ixy="0" ixz="0" iyy="9.8378e-07" iyz="0" izz="9.8378e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.004218" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006382"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004218" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006382"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004218"/><mass value="0.01000"/><inertia ixx="1.6292e-07" ixy="0" ixz="0" iyy="1.6292e-07" iyz="0" izz="1.6292e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008397"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008397"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4104e-07" ixy="0" ixz="0" iyy="1.4104e-07" iyz="0" izz="1.4104e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.037738" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016795 0.016795 0.075475"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037738" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016795 0.016795 0.075475"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037738"/><mass value="0.01000"/><inertia ixx="5.6965e-06" ixy="0" ixz="0" iyy="5.6965e-06" iyz="0" izz="5.6965e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016055" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007726" length="0.032110"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016055" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007726" length="0.032110"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016055"/><mass value="0.01000"/><inertia ixx="4.1242e-06" ixy="0" ixz="0" iyy="4.1242e-06" iyz="0" izz="4.1242e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.001996 -0.000207 -0.002951" rpy="-2.552055 0.101516 -1.824594"/><geometry><sphere radius="0.007138"/></geometry></visual>
    <collision><origin xyz="0.001996 -0.000207 -0.002951" rpy="-2.552055 0.101516 -1.824594"/><geometry><sphere radius="0.007138"/></geometry></collision>
    <inertial><origin xyz="0.001996 -0.000207 -0.002951"/><mass value="0.00400"/><inertia ixx="8.1519e-08" ixy="0" ixz="0" iyy="8.1519e-08" iyz="0" izz="8.1519e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001605 -0.000983 -0.000677" rpy="-1.666538 -0.596583 -0.504603"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.620099 0.054876 -1.660842"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.035871 0.004228 -0.064723" rpy="2.927471 -0.000000 -1.688121"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.48685" upper="0.48685" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.16554" upper="1.11283" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.036511" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.09810" upper="1.14231" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 -0.000000 0.025708" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.014655 0.033013 -0.064723" rpy="-1.925089 0.276385 2.013274"/>
    <axis xyz="0.314762 0.906731 0.280649"/>
    <limit lower="0.00000" upper="0.22475" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.230850 -0.570401 -0.522826"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.48403" upper="0.75195" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.028113" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63668" upper="0.21325" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.60675" offset="-0.13043"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.020475" rpy="-1.828746 -0.638644 -2.667410"/>
    <axis xyz="0.714317 0.629272 -0.306216"/>
    <limit lower="-0.89818" upper="0.48110" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.03504" offset="-0.06989"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.009349 -0.012175 -0.003212" rpy="-1.787648 -0.311216 -2.419408"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89908" upper="0.17741" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.79006" offset="-0.25500"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.016658 -0.032049 -0.064723" rpy="2.967907 -0.000000 0.479346"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.29241" upper="0.29241" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.075475" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="-0.000000 0.000000 0.032110" rpy="-3.071496 -0.593561 -1.876884"/>
  </joint>
</robot>
