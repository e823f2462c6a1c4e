<?xml version="1.0"?>
<robot name="proc_row_9000217">
  <link name="palm">
    <visual><origin xyz="-0.002705 -0.036968 0.025321" rpy="0.258265 -0.947863 1.183291"/><geometry><box size="0.099087 0.032264 0.089780"/></geometry></visual>
    <collision><origin xyz="-0.002705 -0.036968 0.025321" rpy="0.258265 -0.947863 1.183291"/><geometry><box size="0.099087 0.032264 0.089780"/></geometry></collision>
    <inertial><origin xyz="-0.002705 -0.036968 0.025321"/><mass value="0.30000"/><inertia ixx="2.9455e-04" ixy="0" ixz="0" iyy="2.9455e-04" iyz="0" izz="2.9455e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007329"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007329"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0744e-07" ixy="0" ixz="0" iyy="1.0744e-07" iyz="0" izz="1.0744e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.022716" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007329" length="0.045432"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022716" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007329" length="0.045432"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022716"/><mass value="0.01000"/><inertia ixx="8.2563e-06" ixy="0" ixz="0" iyy="8.2563e-06" iyz="0" izz="8.2563e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011684" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013486 0.013486 0.023367"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011684" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013486 0.013486 0.023367"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011684"/><mass value="0.01000"/><inertia ixx="5.4603e-07" ixy="0" ixz="0" iyy="5.4603e-07" iyz="0" izz="5.4603e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.030431 -0.013938 -0.010130" rpy="1.921235 -0.566611 -1.335031"/><geometry><box size="0.013326 0.013326 0.069941"/></geometry></visual>
    <collision><origin xyz="-0.030431 -0.013938 -0.010130" rpy="1.921235 -0.566611 -1.335031"/><geometry><box size="0.013326 0.013326 0.069941"/></geometry></collision>
    <inertial><origin xyz="-0.030431 -0.013938 -0.010130"/><mass value="0.01000"/><inertia ixx="4.8918e-06" ixy="0" ixz="0" iyy="4.8918e-06" iyz="0" izz="4.8918e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.019384 -0.058678 -0.021509" rpy="-2.461783 0.457225 -2.871868"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.29025" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08991" upper="1.22018" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.045432" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.32324" upper="0.04767" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.12443" offset="0.09877"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.007029 -0.080875 0.055697" rpy="-1.170258 0.483020 0.942775"/>
    <axis xyz="0.197083 -0.820384 0.536776"/>
    <limit lower="-0.03079" upper="1.11704" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.060862 -0.027877 -0.020259" rpy="1.921235 -0.566611 -1.335031"/>
  </joint>
</robot>
