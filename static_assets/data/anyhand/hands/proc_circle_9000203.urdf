<?xml version="1.0"?>
<robot name="proc_circle_9000203">
  <link name="palm">
    <visual><origin xyz="0.006058 0.005672 0.025137" rpy="0.290783 -0.132829 2.739927"/><geometry><cylinder radius="0.057471" length="0.052943"/></geometry></visual>
    <collision><origin xyz="0.006058 0.005672 0.025137" rpy="0.290783 -0.132829 2.739927"/><geometry><cylinder radius="0.057471" length="0.052943"/></geometry></collision>
    <inertial><origin xyz="0.006058 0.005672 0.025137"/><mass value="0.30000"/><inertia ixx="3.9635e-04" ixy="0" ixz="0" iyy="3.9635e-04" iyz="0" izz="3.9635e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.048594" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009520" length="0.097187"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.048594" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009520" length="0.097187"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.048594"/><mass value="0.01000"/><inertia ixx="3.7781e-05" ixy="0" ixz="0" iyy="3.7781e-05" iyz="0" izz="3.7781e-05"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019770" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019041 0.019041 0.039541"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019770" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019041 0.019041 0.039541"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019770"/><mass value="0.01000"/><inertia ixx="1.5635e-06" ixy="0" ixz="0" iyy="1.5635e-06" iyz="0" izz="1.5635e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018852" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008759" length="0.037705"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018852" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008759" length="0.037705"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018852"/><mass value="0.01000"/><inertia ixx="5.6867e-06" ixy="0" ixz="0" iyy="5.6867e-06" iyz="0" izz="5.6867e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.001881 0.001725 -0.005803" rpy="-2.859242 -0.307274 -0.022397"/><geometry><box size="0.015994 0.015994 0.012679"/></geometry></visual>
    <collision><origin xyz="0.001881 0.001725 -0.005803" rpy="-2.859242 -0.307274 -0.022397"/><geometry><box size="0.015994 0.015994 0.012679"/></geometry></collision>
    <inertial><origin xyz="0.001881 0.001725 -0.005803"/><mass value="0.01000"/><inertia ixx="2.5582e-07" ixy="0" ixz="0" iyy="2.5582e-07" iyz="0" izz="2.5582e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.050492 -0.007836 0.057485" rpy="-0.165275 -0.305387 -2.087321"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.68938" upper="0.24065" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.018187 0.039705 0.063310" rpy="-0.038796 0.314681 0.920921"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32958" upper="0.89438" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.039541" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03040" upper="0.88573" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.037705" rpy="2.852731 -0.301185 0.065745"/>
    <axis xyz="0.952922 -0.021346 0.302462"/>
    <limit lower="-0.18975" upper="0.89945" effort="2" velocity="4"/>
  </joint>
</robot>
