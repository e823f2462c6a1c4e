<?xml version="1.0"?>
<robot name="proc_row_9000461">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.069608" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017612" length="0.139216"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.069608" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017612" length="0.139216"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.069608"/><mass value="0.50000"/><inertia ixx="3.8762e-03" ixy="0" ixz="0" iyy="3.8762e-03" iyz="0" izz="3.8762e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.018846 -0.020500 0.015667" rpy="-0.871038 -0.705388 1.898582"/><geometry><box size="0.094126 0.031422 0.063902"/></geometry></visual>
    <collision><origin xyz="-0.018846 -0.020500 0.015667" rpy="-0.871038 -0.705388 1.898582"/><geometry><box size="0.094126 0.031422 0.063902"/></geometry></collision>
    <inertial><origin xyz="-0.018846 -0.020500 0.015667"/><mass value="0.30000"/><inertia ixx="2.6579e-04" ixy="0" ixz="0" iyy="2.6579e-04" iyz="0" izz="2.6579e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.002848 0.005053 0.003918" rpy="-0.963891 0.192773 -0.380982"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.002848 0.005053 0.003918" rpy="-0.963891 0.192773 -0.380982"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.002848 0.005053 0.003918"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008413"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008413"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4156e-07" ixy="0" ixz="0" iyy="1.4156e-07" iyz="0" izz="1.4156e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.011860 0.004403 -0.014001" rpy="2.564767 -0.483809 1.305593"/><geometry><cylinder radius="0.008413" length="0.037740"/></geometry></visual>
    <collision><origin xyz="0.011860 0.004403 -0.014001" rpy="2.564767 -0.483809 1.305593"/><geometry><cylinder radius="0.008413" length="0.037740"/></geometry></collision>
    <inertial><origin xyz="0.011860 0.004403 -0.014001"/><mass value="0.01000"/><inertia ixx="5.6972e-06" ixy="0" ixz="0" iyy="5.6972e-06" iyz="0" izz="5.6972e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.015227 -0.000338 0.001724" rpy="-1.431747 0.623786 -1.511445"/><geometry><cylinder radius="0.007740" length="0.030657"/></geometry></visual>
    <collision><origin xyz="0.015227 -0.000338 0.001724" rpy="-1.431747 0.623786 -1.511445"/><geometry><cylinder radius="0.007740" length="0.030657"/></geometry></collision>
    <inertial><origin xyz="0.015227 -0.000338 0.001724"/><mass value="0.01000"/><inertia ixx="3.7594e-06" ixy="0" ixz="0" iyy="3.7594e-06" iyz="0" izz="3.7594e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005049" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007067" length="0.010098"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005049" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007067" length="0.010098"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005049"/><mass value="0.01000"/><inertia ixx="4.0788e-07" ixy="0" ixz="0" iyy="4.0788e-07" iyz="0" izz="4.0788e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007648"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007648"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1700e-07" ixy="0" ixz="0" iyy="1.1700e-07" iyz="0" izz="1.1700e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000437 0.047577 0.008469" rpy="1.043069 1.215353 2.632313"/><geometry><cylinder radius="0.007648" length="0.096654"/></geometry></visual>
    <collision><origin xyz="0.000437 0.047577 0.008469" rpy="1.043069 1.215353 2.632313"/><geometry><cylinder radius="0.007648" length="0.096654"/></geometry></collision>
    <inertial><origin xyz="0.000437 0.047577 0.008469"/><mass value="0.01000"/><inertia ixx="3.7368e-05" ixy="0" ixz="0" iyy="3.7368e-05" iyz="0" izz="3.7368e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.019171 -0.017711" rpy="2.718566 0.877931 1.964650"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.023396 -0.008180 0.000249" rpy="-1.628827 -0.327177 2.123889"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.057487 -0.015697 -0.026178" rpy="-1.922797 -0.537750 2.081146"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.71404" upper="0.71404" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.836937 -0.679614 1.267884"/>
    <axis xyz="0.232023 0.854281 0.465154"/>
    <limit lower="-0.05590" upper="0.94233" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.023719 0.008805 -0.028003" rpy="-3.037350 0.726798 0.305235"/>
    <axis xyz="0.048145 -0.810243 -0.584113"/>
    <limit lower="0.04662" upper="0.87110" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.030455 -0.000677 0.003449" rpy="-1.431747 0.623786 -1.511445"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86834" upper="-0.00338" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.011502 -0.046014 0.032954" rpy="0.622861 0.285403 -0.313700"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.49392" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.394634 -0.009036 -1.879533"/>
    <axis xyz="0.303843 -0.169670 0.937492"/>
    <limit lower="-1.62885" upper="0.13564" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000873 0.095155 0.016938" rpy="-0.690470 0.062136 -0.857274"/>
  </joint>
</robot>
