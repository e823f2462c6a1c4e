<?xml version="1.0"?>
<robot name="proc_circle_9000379">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.027449" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.115478 0.115478 0.054898"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027449" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.115478 0.115478 0.054898"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027449"/><mass value="0.30000"/><inertia ixx="4.0006e-04" ixy="0" ixz="0" iyy="4.0006e-04" iyz="0" izz="4.0006e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.001738 -0.002382 0.002703" rpy="0.507351 0.687188 -0.220852"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.001738 -0.002382 0.002703" rpy="0.507351 0.687188 -0.220852"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.001738 -0.002382 0.002703"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.052201" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018796 0.018796 0.104402"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.052201" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018796 0.018796 0.104402"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.052201"/><mass value="0.01000"/><inertia ixx="1.0900e-05" ixy="0" ixz="0" iyy="1.0900e-05" iyz="0" izz="1.0900e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.011547" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018796 0.018796 0.023095"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011547" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018796 0.018796 0.023095"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011547"/><mass value="0.01000"/><inertia ixx="5.3338e-07" ixy="0" ixz="0" iyy="5.3338e-07" iyz="0" izz="5.3338e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.011102" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017292 0.017292 0.022205"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011102" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017292 0.017292 0.022205"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011102"/><mass value="0.01000"/><inertia ixx="4.9304e-07" ixy="0" ixz="0" iyy="4.9304e-07" iyz="0" izz="4.9304e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.007580 0.005692 -0.000090" rpy="-1.600352 -1.243870 -0.898737"/><geometry><sphere radius="0.009480"/></geometry></visual>
    <collision><origin xyz="0.007580 0.005692 -0.000090" rpy="-1.600352 -1.243870 -0.898737"/><geometry><sphere radius="0.009480"/></geometry></collision>
    <inertial><origin xyz="0.007580 0.005692 -0.000090"/><mass value="0.01000"/><inertia ixx="3.5948e-07" ixy="0" ixz="0" iyy="3.5948e-07" iyz="0" izz="3.5948e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.032810 0.047460 -0.082055" rpy="0.881014 0.630305 2.679162"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.419151 0.449546 -2.148968"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.013106 0.040262 0.066295" rpy="-0.063420 0.000000 -0.314695"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.65576" upper="0.26808" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.104402" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.017729 -0.038451 0.066295" rpy="-0.080339 0.000000 2.709570"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94018" upper="0.24852" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.023095" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.07102" upper="0.81473" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.022205" rpy="1.586601 -0.926669 1.231365"/>
    <axis xyz="-0.199937 0.251300 -0.947034"/>
    <limit lower="-0.69278" upper="-0.07026" effort="2" velocity="4"/>
  </joint>
</robot>
