<?xml version="1.0"?>
<robot name="proc_opposed_9000046">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014834" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.047129 0.075148 0.029667"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014834" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.047129 0.075148 0.029667"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014834"/><mass value="0.30000"/><inertia ixx="1.6942e-04" ixy="0" ixz="0" iyy="1.6942e-04" iyz="0" izz="1.6942e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008545"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008545"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4603e-07" ixy="0" ixz="0" iyy="1.4603e-07" iyz="0" izz="1.4603e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.051141" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017089 0.017089 0.102282"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.051141" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017089 0.017089 0.102282"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.051141"/><mass value="0.01000"/><inertia ixx="1.0462e-05" ixy="0" ixz="0" iyy="1.0462e-05" iyz="0" izz="1.0462e-05"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008545"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008545"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4603e-07" ixy="0" ixz="0" iyy="1.4603e-07" iyz="0" izz="1.4603e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.011834 0.008961 0.019881" rpy="0.585416 0.278830 1.825397"/><geometry><box size="0.017089 0.017089 0.049621"/></geometry></visual>
    <collision><origin xyz="0.011834 0.008961 0.019881" rpy="0.585416 0.278830 1.825397"/><geometry><box size="0.017089 0.017089 0.049621"/></geometry></collision>
    <inertial><origin xyz="0.011834 0.008961 0.019881"/><mass value="0.01000"/><inertia ixx="2.4623e-06" ixy="0" ixz="0" iyy="2.4623e-06" iyz="0" izz="2.4623e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.020819" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015722 0.015722 0.041638"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020819" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015722 0.015722 0.041638"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020819"/><mass value="0.01000"/><inertia ixx="1.7338e-06" ixy="0" ixz="0" iyy="1.7338e-06" iyz="0" izz="1.7338e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.008388 0.001021 0.003751" rpy="0.993056 0.733308 -2.103407"/><geometry><box size="0.014355 0.014355 0.018490"/></geometry></visual>
    <collision><origin xyz="-0.008388 0.001021 0.003751" rpy="0.993056 0.733308 -2.103407"/><geometry><box size="0.014355 0.014355 0.018490"/></geometry></collision>
    <inertial><origin xyz="-0.008388 0.001021 0.003751"/><mass value="0.01000"/><inertia ixx="3.4188e-07" ixy="0" ixz="0" iyy="3.4188e-07" iyz="0" izz="3.4188e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="2.618465 0.879856 2.530620"/><geometry><sphere radius="0.008545"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="2.618465 0.879856 2.530620"/><geometry><sphere radius="0.008545"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4603e-07" ixy="0" ixz="0" iyy="1.4603e-07" iyz="0" izz="1.4603e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.031426" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017089 0.017089 0.062852"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031426" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017089 0.017089 0.062852"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031426"/><mass value="0.01000"/><inertia ixx="3.9504e-06" ixy="0" ixz="0" iyy="3.9504e-06" iyz="0" izz="3.9504e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.044169 0.066519 0.005518" rpy="-1.968614 -0.110836 -0.652556"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.011020 0.025029 0.040212" rpy="-0.196653 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.43012" upper="0.43012" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.55219" upper="0.30951" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.011020 0.025029 0.040212" rpy="-0.151733 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.22413" upper="0.22413" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.423463 -0.497190 -1.849891"/>
    <axis xyz="0.242132 -0.930387 0.275231"/>
    <limit lower="-0.81923" upper="0.49293" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.023667 0.017922 0.039761" rpy="0.585416 0.278830 1.825397"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15941" upper="0.73674" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.041638" rpy="0.265791 1.136774 2.684031"/>
    <axis xyz="0.377265 0.640052 0.669331"/>
    <limit lower="-0.87529" upper="0.01414" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.000000 -0.025029 0.040212" rpy="-2.912674 -0.907199 -0.559681"/>
    <axis xyz="0.833408 0.026243 -0.552035"/>
    <limit lower="-0.33062" upper="0.33062" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.618465 0.879856 2.530620"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.21594" upper="1.21376" effort="2" velocity="4"/>
  </joint>
</robot>
