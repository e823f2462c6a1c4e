<?xml version="1.0"?>
<robot name="proc_opposed_9000408">
  <link name="palm">
    <visual><origin xyz="0.012757 -0.006426 0.008725" rpy="0.986137 -0.334801 1.318321"/><geometry><box size="0.043305 0.088404 0.033475"/></geometry></visual>
    <collision><origin xyz="0.012757 -0.006426 0.008725" rpy="0.986137 -0.334801 1.318321"/><geometry><box size="0.043305 0.088404 0.033475"/></geometry></collision>
    <inertial><origin xyz="0.012757 -0.006426 0.008725"/><mass value="0.30000"/><inertia ixx="2.3446e-04" ixy="0" ixz="0" iyy="2.3446e-04" iyz="0" izz="2.3446e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.031148" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015063 0.015063 0.062295"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.031148" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015063 0.015063 0.062295"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.031148"/><mass value="0.01000"/><inertia ixx="3.8807e-06" ixy="0" ixz="0" iyy="3.8807e-06" iyz="0" izz="3.8807e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.017557" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006929" length="0.035114"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017557" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006929" length="0.035114"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017557"/><mass value="0.01000"/><inertia ixx="4.9319e-06" ixy="0" ixz="0" iyy="4.9319e-06" iyz="0" izz="4.9319e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.047402" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007531" length="0.094803"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.047402" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007531" length="0.094803"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.047402"/><mass value="0.01000"/><inertia ixx="3.5951e-05" ixy="0" ixz="0" iyy="3.5951e-05" iyz="0" izz="3.5951e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.579158 0.906902 0.208337"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.032670 0.000000 -0.043006" rpy="3.062458 -0.000000 -1.570796"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.25944" upper="1.35274" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.062295" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01571" upper="0.13597" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.65234" offset="-0.08327"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.032670 0.000000 -0.043006" rpy="3.032772 -0.000000 1.570796"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.25223" upper="1.63411" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.094803" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
