<?xml version="1.0"?>
<robot name="proc_opposed_9000426">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.009573 0.008514 0.009893" rpy="-0.446560 -0.826290 -0.149783"/><geometry><box size="0.071756 0.072589 0.032373"/></geometry></visual>
    <collision><origin xyz="-0.009573 0.008514 0.009893" rpy="-0.446560 -0.826290 -0.149783"/><geometry><box size="0.071756 0.072589 0.032373"/></geometry></collision>
    <inertial><origin xyz="-0.009573 0.008514 0.009893"/><mass value="0.30000"/><inertia ixx="1.5807e-04" ixy="0" ixz="0" iyy="1.5807e-04" iyz="0" izz="1.5807e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.015667" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009992" length="0.031334"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015667" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009992" length="0.031334"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015667"/><mass value="0.01000"/><inertia ixx="3.9274e-06" ixy="0" ixz="0" iyy="3.9274e-06" iyz="0" izz="3.9274e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008610" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009193" length="0.017221"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008610" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009193" length="0.017221"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008610"/><mass value="0.01000"/><inertia ixx="1.1862e-06" ixy="0" ixz="0" iyy="1.1862e-06" iyz="0" izz="1.1862e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000249 -0.004114 0.000138" rpy="1.537176 -0.050882 -0.058819"/><geometry><box size="0.016787 0.016787 0.008248"/></geometry></visual>
    <collision><origin xyz="-0.000249 -0.004114 0.000138" rpy="1.537176 -0.050882 -0.058819"/><geometry><box size="0.016787 0.016787 0.008248"/></geometry></collision>
    <inertial><origin xyz="-0.000249 -0.004114 0.000138"/><mass value="0.01000"/><inertia ixx="2.8181e-07" ixy="0" ixz="0" iyy="2.8181e-07" iyz="0" izz="2.8181e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.003995" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007594" length="0.007990"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003995" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007594" length="0.007990"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003995"/><mass value="0.01000"/><inertia ixx="2.5535e-07" ixy="0" ixz="0" iyy="2.5535e-07" iyz="0" izz="2.5535e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.033535" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019985 0.019985 0.067071"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033535" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019985 0.019985 0.067071"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033535"/><mass value="0.01000"/><inertia ixx="4.4985e-06" ixy="0" ixz="0" iyy="4.4985e-06" iyz="0" izz="4.4985e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.007833 -0.135055 -0.002959" rpy="-2.999514 -0.131459 1.882777"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.016234 0.042170 0.020588" rpy="-0.642283 -0.826290 -0.149783"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93331" upper="0.22612" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.031334" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61673" upper="0.05503" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.017221" rpy="-1.537158 0.060496 -0.048876"/>
    <axis xyz="0.996979 -0.058709 0.050860"/>
    <limit lower="-0.18604" upper="0.81092" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000499 -0.008228 0.000277" rpy="1.537176 -0.050882 -0.058819"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83591" upper="-0.06864" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.007990" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.036245 0.004504 0.033641" rpy="0.201641 0.826290 2.991810"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49507" upper="1.22459" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.067071" rpy="-2.130438 -0.256267 1.832668"/>
  </joint>
</robot>
