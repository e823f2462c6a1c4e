<?xml version="1.0"?>
<robot name="proc_row_9000083">
  <link name="palm">
    <visual><origin xyz="-0.028286 -0.010425 0.017541" rpy="0.968024 0.479807 -1.525280"/><geometry><box size="0.090697 0.032421 0.069756"/></geometry></visual>
    <collision><origin xyz="-0.028286 -0.010425 0.017541" rpy="0.968024 0.479807 -1.525280"/><geometry><box size="0.090697 0.032421 0.069756"/></geometry></collision>
    <inertial><origin xyz="-0.028286 -0.010425 0.017541"/><mass value="0.30000"/><inertia ixx="2.4678e-04" ixy="0" ixz="0" iyy="2.4678e-04" iyz="0" izz="2.4678e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.015371 0.014994 0.006918" rpy="-0.821729 1.103705 1.490737"/><geometry><box size="0.018729 0.018729 0.045120"/></geometry></visual>
    <collision><origin xyz="-0.015371 0.014994 0.006918" rpy="-0.821729 1.103705 1.490737"/><geometry><box size="0.018729 0.018729 0.045120"/></geometry></collision>
    <inertial><origin xyz="-0.015371 0.014994 0.006918"/><mass value="0.01000"/><inertia ixx="2.0359e-06" ixy="0" ixz="0" iyy="2.0359e-06" iyz="0" izz="2.0359e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.018052" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017231 0.017231 0.036103"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018052" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017231 0.017231 0.036103"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018052"/><mass value="0.01000"/><inertia ixx="1.3035e-06" ixy="0" ixz="0" iyy="1.3035e-06" iyz="0" izz="1.3035e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="1.438699 0.269197 2.741186"/><geometry><sphere radius="0.008513"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="1.438699 0.269197 2.741186"/><geometry><sphere radius="0.008513"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4495e-07" ixy="0" ixz="0" iyy="1.4495e-07" iyz="0" izz="1.4495e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.012611" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017026 0.017026 0.025223"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012611" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017026 0.017026 0.025223"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012611"/><mass value="0.01000"/><inertia ixx="6.3619e-07" ixy="0" ixz="0" iyy="6.3619e-07" iyz="0" izz="6.3619e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012413" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015664 0.015664 0.024826"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012413" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015664 0.015664 0.024826"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012413"/><mass value="0.01000"/><inertia ixx="6.1634e-07" ixy="0" ixz="0" iyy="6.1634e-07" iyz="0" izz="6.1634e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005896" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014302 0.014302 0.011793"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005896" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014302 0.014302 0.011793"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005896"/><mass value="0.01000"/><inertia ixx="2.0455e-07" ixy="0" ixz="0" iyy="2.0455e-07" iyz="0" izz="2.0455e-07"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.033371 0.044084 0.002314" rpy="2.329011 -0.447503 -1.937064"/>
    <axis xyz="-0.036012 -0.448849 0.892882"/>
    <limit lower="-1.48003" upper="0.09343" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.030743 0.029989 0.013835" rpy="-0.821729 1.103705 1.490737"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18746" upper="0.10070" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.036103" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.069416 -0.021375 0.034964" rpy="0.380067 -0.342233 2.020479"/>
    <axis xyz="0.294128 0.018530 -0.955586"/>
    <limit lower="-0.48231" upper="0.48231" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.438699 0.269197 2.741186"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08579" upper="0.75403" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.025223" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07544" upper="0.82656" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.024826" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07634" upper="0.98857" effort="2" velocity="4"/>
  </joint>
</robot>
