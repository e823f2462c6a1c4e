<?xml version="1.0"?>
<robot name="proc_opposed_9000494">
  <link name="palm">
    <visual><origin xyz="0.004363 0.006334 -0.021212" rpy="-2.877040 0.228533 -1.299688"/><geometry><box size="0.052945 0.078290 0.045126"/></geometry></visual>
    <collision><origin xyz="0.004363 0.006334 -0.021212" rpy="-2.877040 0.228533 -1.299688"/><geometry><box size="0.052945 0.078290 0.045126"/></geometry></collision>
    <inertial><origin xyz="0.004363 0.006334 -0.021212"/><mass value="0.30000"/><inertia ixx="1.8388e-04" ixy="0" ixz="0" iyy="1.8388e-04" iyz="0" izz="1.8388e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.003674 0.019094 0.004901" rpy="-0.994863 -1.105384 -0.335734"/><geometry><cylinder radius="0.008863" length="0.040105"/></geometry></visual>
    <collision><origin xyz="-0.003674 0.019094 0.004901" rpy="-0.994863 -1.105384 -0.335734"/><geometry><cylinder radius="0.008863" length="0.040105"/></geometry></collision>
    <inertial><origin xyz="-0.003674 0.019094 0.004901"/><mass value="0.01000"/><inertia ixx="6.4335e-06" ixy="0" ixz="0" iyy="6.4335e-06" iyz="0" izz="6.4335e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.016546" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008154" length="0.033092"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016546" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008154" length="0.033092"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016546"/><mass value="0.01000"/><inertia ixx="4.3804e-06" ixy="0" ixz="0" iyy="4.3804e-06" iyz="0" izz="4.3804e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.008241" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014890 0.014890 0.016483"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008241" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014890 0.014890 0.016483"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008241"/><mass value="0.01000"/><inertia ixx="2.7167e-07" ixy="0" ixz="0" iyy="2.7167e-07" iyz="0" izz="2.7167e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.018993" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017726 0.017726 0.037987"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018993" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017726 0.017726 0.037987"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018993"/><mass value="0.01000"/><inertia ixx="1.4430e-06" ixy="0" ixz="0" iyy="1.4430e-06" iyz="0" izz="1.4430e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.007933 -0.000010 -0.008793" rpy="2.902210 -0.700856 -2.778546"/><geometry><box size="0.016308 0.016308 0.023685"/></geometry></visual>
    <collision><origin xyz="-0.007933 -0.000010 -0.008793" rpy="2.902210 -0.700856 -2.778546"/><geometry><box size="0.016308 0.016308 0.023685"/></geometry></collision>
    <inertial><origin xyz="-0.007933 -0.000010 -0.008793"/><mass value="0.01000"/><inertia ixx="5.6097e-07" ixy="0" ixz="0" iyy="5.6097e-07" iyz="0" izz="5.6097e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.009502" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014890 0.014890 0.019004"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009502" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014890 0.014890 0.019004"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009502"/><mass value="0.01000"/><inertia ixx="3.6115e-07" ixy="0" ixz="0" iyy="3.6115e-07" iyz="0" izz="3.6115e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.022274" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017726 0.017726 0.044549"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022274" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017726 0.017726 0.044549"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022274"/><mass value="0.01000"/><inertia ixx="1.9846e-06" ixy="0" ixz="0" iyy="1.9846e-06" iyz="0" izz="1.9846e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.018399" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016308 0.016308 0.036799"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.018399" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016308 0.016308 0.036799"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.018399"/><mass value="0.01000"/><inertia ixx="1.3541e-06" ixy="0" ixz="0" iyy="1.3541e-06" iyz="0" izz="1.3541e-06"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.017581 0.023194 -0.056246" rpy="-1.946494 0.087253 -2.441045"/>
    <axis xyz="-0.423735 0.147860 -0.893636"/>
    <limit lower="-0.69672" upper="0.24232" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.007347 0.038188 0.009802" rpy="-0.994863 -1.105384 -0.335734"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90694" upper="-0.02534" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.033092" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85497" upper="-0.06053" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.016483" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.010482 -0.002349 -0.062413" rpy="-3.042288 0.228533 -1.299688"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79105" upper="0.28552" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.037987" rpy="-3.140474 0.734006 -2.865977"/>
    <axis xyz="0.714473 0.271418 -0.644872"/>
    <limit lower="-0.63533" upper="-0.02971" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.015865 -0.000020 -0.017586" rpy="2.902210 -0.700856 -2.778546"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00950" upper="0.90057" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.019004" rpy="2.298931 -0.029880 2.946104"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.035684 0.021010 -0.045943" rpy="2.727496 -0.228533 1.841905"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.044549" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
</robot>
