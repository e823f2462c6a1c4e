<?xml version="1.0"?>
<robot name="proc_circle_9000385">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.008544 0.005788 0.008661" rpy="0.672632 -0.606175 2.787131"/><geometry><box size="0.117113 0.117113 0.026945"/></geometry></visual>
    <collision><origin xyz="0.008544 0.005788 0.008661" rpy="0.672632 -0.606175 2.787131"/><geometry><box size="0.117113 0.117113 0.026945"/></geometry></collision>
    <inertial><origin xyz="0.008544 0.005788 0.008661"/><mass value="0.30000"/><inertia ixx="4.1146e-04" ixy="0" ixz="0" iyy="4.1146e-04" iyz="0" izz="4.1146e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.029248" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020548 0.020548 0.058495"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.029248" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020548 0.020548 0.058495"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.029248"/><mass value="0.01000"/><inertia ixx="3.4217e-06" ixy="0" ixz="0" iyy="3.4217e-06" iyz="0" izz="3.4217e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.015396 -0.001120 -0.009870" rpy="2.460320 -0.804491 -2.224668"/><geometry><cylinder radius="0.009452" length="0.036645"/></geometry></visual>
    <collision><origin xyz="-0.015396 -0.001120 -0.009870" rpy="2.460320 -0.804491 -2.224668"/><geometry><cylinder radius="0.009452" length="0.036645"/></geometry></collision>
    <inertial><origin xyz="-0.015396 -0.001120 -0.009870"/><mass value="0.01000"/><inertia ixx="5.3715e-06" ixy="0" ixz="0" iyy="5.3715e-06" iyz="0" izz="5.3715e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.005499 0.014736 0.026919" rpy="0.168100 -0.503791 -1.551653"/><geometry><box size="0.020548 0.020548 0.062355"/></geometry></visual>
    <collision><origin xyz="-0.005499 0.014736 0.026919" rpy="0.168100 -0.503791 -1.551653"/><geometry><box size="0.020548 0.020548 0.062355"/></geometry></collision>
    <inertial><origin xyz="-0.005499 0.014736 0.026919"/><mass value="0.01000"/><inertia ixx="3.8882e-06" ixy="0" ixz="0" iyy="3.8882e-06" iyz="0" izz="3.8882e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.013202" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009452" length="0.026404"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013202" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009452" length="0.026404"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013202"/><mass value="0.01000"/><inertia ixx="2.7887e-06" ixy="0" ixz="0" iyy="2.7887e-06" iyz="0" izz="2.7887e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.046760 -0.018605 -0.006172" rpy="1.705580 -0.437190 1.134766"/><geometry><cylinder radius="0.010274" length="0.101405"/></geometry></visual>
    <collision><origin xyz="0.046760 -0.018605 -0.006172" rpy="1.705580 -0.437190 1.134766"/><geometry><cylinder radius="0.010274" length="0.101405"/></geometry></collision>
    <inertial><origin xyz="0.046760 -0.018605 -0.006172"/><mass value="0.01000"/><inertia ixx="4.1132e-05" ixy="0" ixz="0" iyy="4.1132e-05" iyz="0" izz="4.1132e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.015849" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010274" length="0.031698"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015849" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010274" length="0.031698"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015849"/><mass value="0.01000"/><inertia ixx="4.0191e-06" ixy="0" ixz="0" iyy="4.0191e-06" iyz="0" izz="4.0191e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.015250" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018904 0.018904 0.030500"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.015250" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018904 0.018904 0.030500"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.015250"/><mass value="0.01000"/><inertia ixx="9.3026e-07" ixy="0" ixz="0" iyy="9.3026e-07" iyz="0" izz="9.3026e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.029042 -0.110126 0.034828" rpy="1.146787 -1.119404 0.678979"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.416406 0.537559 1.642357"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.015815 -0.039214 -0.039219" rpy="2.977998 -0.000000 0.383341"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.36832" upper="1.52875" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.058495" rpy="-3.028580 0.997824 -2.462386"/>
    <axis xyz="0.421818 0.550437 -0.720478"/>
    <limit lower="-1.33847" upper="0.02758" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.030793 -0.002240 -0.019740" rpy="2.460320 -0.804491 -2.224668"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.041526 -0.007965 -0.039219" rpy="-2.641938 -0.246217 -2.934800"/>
    <axis xyz="0.016764 -0.875598 0.482749"/>
    <limit lower="-0.43846" upper="1.60389" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.010999 0.029472 0.053838" rpy="0.168100 -0.503791 -1.551653"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.39243" upper="0.15615" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.70927" offset="-0.20484"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.026404" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="-0.015829 0.039208 -0.039219" rpy="1.147631 1.177671 -2.709036"/>
    <axis xyz="0.382620 0.821181 0.423396"/>
    <limit lower="-0.35120" upper="1.48109" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.093520 -0.037210 -0.012345" rpy="1.705580 -0.437190 1.134766"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.041234 0.009358 -0.039219" rpy="3.125640 -0.000000 1.793957"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94635" upper="0.42519" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.031698" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.07496" upper="1.48253" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.030500" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
