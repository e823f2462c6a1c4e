<?xml version="1.0"?>
<robot name="proc_row_9000080">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.033923" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074068 0.032795 0.067846"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033923" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074068 0.032795 0.067846"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033923"/><mass value="0.30000"/><inertia ixx="1.6458e-04" ixy="0" ixz="0" iyy="1.6458e-04" iyz="0" izz="1.6458e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007922"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007922"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2553e-07" ixy="0" ixz="0" iyy="1.2553e-07" iyz="0" izz="1.2553e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016587" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015845 0.015845 0.033174"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016587" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015845 0.015845 0.033174"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016587"/><mass value="0.01000"/><inertia ixx="1.1005e-06" ixy="0" ixz="0" iyy="1.1005e-06" iyz="0" izz="1.1005e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.007837 0.010388 -0.008945" rpy="-2.226277 0.378071 0.369770"/><geometry><cylinder radius="0.007289" length="0.031582"/></geometry></visual>
    <collision><origin xyz="-0.007837 0.010388 -0.008945" rpy="-2.226277 0.378071 0.369770"/><geometry><cylinder radius="0.007289" length="0.031582"/></geometry></collision>
    <inertial><origin xyz="-0.007837 0.010388 -0.008945"/><mass value="0.01000"/><inertia ixx="3.9896e-06" ixy="0" ixz="0" iyy="3.9896e-06" iyz="0" izz="3.9896e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.050180" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014405 0.014405 0.100361"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.050180" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014405 0.014405 0.100361"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.050180"/><mass value="0.01000"/><inertia ixx="1.0072e-05" ixy="0" ixz="0" iyy="1.0072e-05" iyz="0" izz="1.0072e-05"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.046464" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007202" length="0.092928"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.046464" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007202" length="0.092928"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.046464"/><mass value="0.01000"/><inertia ixx="3.4542e-05" ixy="0" ixz="0" iyy="3.4542e-05" iyz="0" izz="3.4542e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.100569 0.028936 -0.036427" rpy="0.883950 -0.637229 1.158897"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.030546 -0.034664 0.018227" rpy="-1.570796 -0.000000 2.557843"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.94126" upper="0.94126" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06582" upper="-0.06745" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.033174" rpy="2.281710 0.519325 -0.060581"/>
    <axis xyz="-0.866562 -0.335878 0.369129"/>
    <limit lower="-1.06439" upper="-0.09157" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.023249 0.000088 0.077048" rpy="0.000000 0.011548 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.50054" upper="-0.08532" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.023249 0.000891 0.077048" rpy="0.000000 0.067000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18948" upper="1.33105" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.092928" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
