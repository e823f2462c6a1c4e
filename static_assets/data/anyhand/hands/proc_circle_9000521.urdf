<?xml version="1.0"?>
<robot name="proc_circle_9000521">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.011753 -0.018006 -0.008462" rpy="3.071262 -1.194904 -2.073494"/><geometry><cylinder radius="0.042088" length="0.046213"/></geometry></visual>
    <collision><origin xyz="-0.011753 -0.018006 -0.008462" rpy="3.071262 -1.194904 -2.073494"/><geometry><cylinder radius="0.042088" length="0.046213"/></geometry></collision>
    <inertial><origin xyz="-0.011753 -0.018006 -0.008462"/><mass value="0.30000"/><inertia ixx="2.5628e-04" ixy="0" ixz="0" iyy="2.5628e-04" iyz="0" izz="2.5628e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.002904 0.002750 0.000031" rpy="1.560113 -0.774213 2.336414"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.002904 0.002750 0.000031" rpy="1.560113 -0.774213 2.336414"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.002904 0.002750 0.000031"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.033059" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016023 0.016023 0.066117"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033059" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016023 0.016023 0.066117"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033059"/><mass value="0.01000"/><inertia ixx="4.3715e-06" ixy="0" ixz="0" iyy="4.3715e-06" iyz="0" izz="4.3715e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.030190" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016023 0.016023 0.060379"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030190" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016023 0.016023 0.060379"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030190"/><mass value="0.01000"/><inertia ixx="3.6456e-06" ixy="0" ixz="0" iyy="3.6456e-06" iyz="0" izz="3.6456e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.001026 -0.011294 0.004446" rpy="-0.420814 1.159394 -2.115648"/><geometry><box size="0.014741 0.014741 0.024362"/></geometry></visual>
    <collision><origin xyz="-0.001026 -0.011294 0.004446" rpy="-0.420814 1.159394 -2.115648"/><geometry><box size="0.014741 0.014741 0.024362"/></geometry></collision>
    <inertial><origin xyz="-0.001026 -0.011294 0.004446"/><mass value="0.01000"/><inertia ixx="5.9350e-07" ixy="0" ixz="0" iyy="5.9350e-07" iyz="0" izz="5.9350e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005532" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006730"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005532" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006730"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005532"/><mass value="0.01000"/><inertia ixx="1.8115e-07" ixy="0" ixz="0" iyy="1.8115e-07" iyz="0" izz="1.8115e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.050932 0.009274 0.055183" rpy="0.881421 0.728507 -2.181530"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.331850 0.165567 1.534146"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.020959 -0.059226 0.001600" rpy="1.921175 0.513477 -0.354499"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.33962" upper="1.07425" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.041680 -0.026776 -0.038669" rpy="-2.165097 -0.736538 2.928186"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92682" upper="0.37385" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.060379" rpy="-1.195757 0.084347 1.780328"/>
    <axis xyz="0.207262 0.341992 0.916561"/>
    <limit lower="-0.82969" upper="0.18999" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.002052 -0.022588 0.008892" rpy="-0.420814 1.159394 -2.115648"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14418" upper="-0.04578" effort="2" velocity="4"/>
  </joint>
</robot>
