<?xml version="1.0"?>
<robot name="proc_circle_9000331">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.021733" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.064049" length="0.043465"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021733" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.064049" length="0.043465"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021733"/><mass value="0.30000"/><inertia ixx="4.9228e-04" ixy="0" ixz="0" iyy="4.9228e-04" iyz="0" izz="4.9228e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.008465 -0.013445 0.010291" rpy="0.782213 -0.697531 1.135790"/><geometry><cylinder radius="0.007933" length="0.037859"/></geometry></visual>
    <collision><origin xyz="0.008465 -0.013445 0.010291" rpy="0.782213 -0.697531 1.135790"/><geometry><cylinder radius="0.007933" length="0.037859"/></geometry></collision>
    <inertial><origin xyz="0.008465 -0.013445 0.010291"/><mass value="0.01000"/><inertia ixx="5.7333e-06" ixy="0" ixz="0" iyy="5.7333e-06" iyz="0" izz="5.7333e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013219" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007298" length="0.026437"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013219" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007298" length="0.026437"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013219"/><mass value="0.01000"/><inertia ixx="2.7957e-06" ixy="0" ixz="0" iyy="2.7957e-06" iyz="0" izz="2.7957e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.011903" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011903"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011903" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011903"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011903"/><mass value="0.01000"/><inertia ixx="5.6674e-07" ixy="0" ixz="0" iyy="5.6674e-07" iyz="0" izz="5.6674e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.015244" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015866 0.015866 0.030487"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.015244" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015866 0.015866 0.030487"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.015244"/><mass value="0.01000"/><inertia ixx="9.2948e-07" ixy="0" ixz="0" iyy="9.2948e-07" iyz="0" izz="9.2948e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012128" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007298" length="0.024257"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012128" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007298" length="0.024257"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012128"/><mass value="0.01000"/><inertia ixx="2.3535e-06" ixy="0" ixz="0" iyy="2.3535e-06" iyz="0" izz="2.3535e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.005702 0.003387 0.000231" rpy="-1.412119 1.348544 -0.879914"/><geometry><box size="0.013327 0.013327 0.013273"/></geometry></visual>
    <collision><origin xyz="0.005702 0.003387 0.000231" rpy="-1.412119 1.348544 -0.879914"/><geometry><box size="0.013327 0.013327 0.013273"/></geometry></collision>
    <inertial><origin xyz="0.005702 0.003387 0.000231"/><mass value="0.01000"/><inertia ixx="1.7761e-07" ixy="0" ixz="0" iyy="1.7761e-07" iyz="0" izz="1.7761e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.004785" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006029"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004785" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006029"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004785"/><mass value="0.01000"/><inertia ixx="1.4539e-07" ixy="0" ixz="0" iyy="1.4539e-07" iyz="0" izz="1.4539e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017625" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015866 0.015866 0.035249"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017625" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015866 0.015866 0.035249"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017625"/><mass value="0.01000"/><inertia ixx="1.2425e-06" ixy="0" ixz="0" iyy="1.2425e-06" iyz="0" izz="1.2425e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017155" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014596 0.014596 0.034310"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017155" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014596 0.014596 0.034310"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017155"/><mass value="0.01000"/><inertia ixx="1.1772e-06" ixy="0" ixz="0" iyy="1.1772e-06" iyz="0" izz="1.1772e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.004523 -0.002088 -0.001279" rpy="-1.841962 0.381243 -2.106296"/><geometry><cylinder radius="0.006664" length="0.010286"/></geometry></visual>
    <collision><origin xyz="0.004523 -0.002088 -0.001279" rpy="-1.841962 0.381243 -2.106296"/><geometry><cylinder radius="0.006664" length="0.010286"/></geometry></collision>
    <inertial><origin xyz="0.004523 -0.002088 -0.001279"/><mass value="0.01000"/><inertia ixx="4.2320e-07" ixy="0" ixz="0" iyy="4.2320e-07" iyz="0" izz="4.2320e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 -0.000000 0.000966" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006029"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000966" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006029"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000966"/><mass value="0.01000"/><inertia ixx="1.4539e-07" ixy="0" ixz="0" iyy="1.4539e-07" iyz="0" izz="1.4539e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.071903 0.083063 -0.069468" rpy="2.456621 -0.015579 -1.526397"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.005105 -0.049856 -0.053398" rpy="2.139455 0.638593 1.054768"/>
    <axis xyz="0.322986 0.695051 0.642327"/>
    <limit lower="-0.32166" upper="0.92631" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.016930 -0.026889 0.020583" rpy="0.782213 -0.697531 1.135790"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.39505" upper="0.79057" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.86991" offset="-0.06523"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.026437" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84518" upper="0.11230" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.68710" offset="-0.15872"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.000000 -0.000000 0.023806" rpy="1.991071 0.330939 -1.037837"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.042670 0.026285 -0.053398" rpy="3.056904 -0.000000 -2.122903"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.41171" upper="0.61782" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.030487" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.52083" upper="0.07917" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.024257" rpy="1.502665 -1.033730 -1.292683"/>
    <axis xyz="0.140460 -0.169880 -0.975403"/>
    <limit lower="-0.14730" upper="0.50015" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.011404 0.006775 0.000462" rpy="-1.412119 1.348544 -0.879914"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00685" upper="0.66863" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.009571" rpy="-0.198128 -1.076716 1.092997"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.048346 0.013204 -0.053398" rpy="2.965368 -0.000000 1.837406"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.90001" upper="0.44521" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.035249" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17349" upper="1.20609" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.95120" offset="0.30000"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.034310" rpy="-2.120358 -1.074690 -3.041769"/>
    <axis xyz="0.473635 0.798267 0.372075"/>
    <limit lower="-1.11054" upper="0.13318" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.85021" offset="-0.29534"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.009046 -0.004175 -0.002557" rpy="-1.841962 0.381243 -2.106296"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19404" upper="0.79474" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.66070" offset="0.15010"/>
  </joint>
</robot>
