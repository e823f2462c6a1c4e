<?xml version="1.0"?>
<robot name="proc_row_9000419">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.032222 0.000313 -0.019582" rpy="-2.135519 -0.244012 1.712963"/><geometry><cylinder radius="0.047482" length="0.075414"/></geometry></visual>
    <collision><origin xyz="-0.032222 0.000313 -0.019582" rpy="-2.135519 -0.244012 1.712963"/><geometry><cylinder radius="0.047482" length="0.075414"/></geometry></collision>
    <inertial><origin xyz="-0.032222 0.000313 -0.019582"/><mass value="0.30000"/><inertia ixx="6.8247e-04" ixy="0" ixz="0" iyy="6.8247e-04" iyz="0" izz="6.8247e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016951" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018952 0.018952 0.033902"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016951" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018952 0.018952 0.033902"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016951"/><mass value="0.01000"/><inertia ixx="1.1494e-06" ixy="0" ixz="0" iyy="1.1494e-06" iyz="0" izz="1.1494e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016291" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017436 0.017436 0.032582"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016291" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017436 0.017436 0.032582"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016291"/><mass value="0.01000"/><inertia ixx="1.0616e-06" ixy="0" ixz="0" iyy="1.0616e-06" iyz="0" izz="1.0616e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.001642 -0.002177 -0.000032" rpy="1.588747 0.868310 -0.632509"/><geometry><cylinder radius="0.007960" length="0.005454"/></geometry></visual>
    <collision><origin xyz="-0.001642 -0.002177 -0.000032" rpy="1.588747 0.868310 -0.632509"/><geometry><cylinder radius="0.007960" length="0.005454"/></geometry></collision>
    <inertial><origin xyz="-0.001642 -0.002177 -0.000032"/><mass value="0.01000"/><inertia ixx="2.5343e-07" ixy="0" ixz="0" iyy="2.5343e-07" iyz="0" izz="2.5343e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.004027" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008054"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004027" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008054"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004027"/><mass value="0.00400"/><inertia ixx="1.0380e-07" ixy="0" ixz="0" iyy="1.0380e-07" iyz="0" izz="1.0380e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.961941 -0.411757 -1.025401"/><geometry><sphere radius="0.008614"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.961941 -0.411757 -1.025401"/><geometry><sphere radius="0.008614"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4842e-07" ixy="0" ixz="0" iyy="1.4842e-07" iyz="0" izz="1.4842e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021461" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017229 0.017229 0.042922"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021461" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017229 0.017229 0.042922"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021461"/><mass value="0.01000"/><inertia ixx="1.8423e-06" ixy="0" ixz="0" iyy="1.8423e-06" iyz="0" izz="1.8423e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015479" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.015479"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015479" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.015479"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015479"/><mass value="0.01000"/><inertia ixx="9.5841e-07" ixy="0" ixz="0" iyy="9.5841e-07" iyz="0" izz="9.5841e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003661" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007322"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003661" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007322"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003661"/><mass value="0.00400"/><inertia ixx="8.5784e-08" ixy="0" ixz="0" iyy="8.5784e-08" iyz="0" izz="8.5784e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.119113 -0.049033 -0.021251" rpy="-3.085538 0.842677 -1.662724"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.043955 -0.059410 0.032846" rpy="0.980194 0.895357 -0.719441"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13138" upper="1.18237" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.033902" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03887" upper="1.15169" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.032582" rpy="-1.585323 0.646160 0.859642"/>
    <axis xyz="0.521124 -0.381966 -0.763238"/>
    <limit lower="-0.13250" upper="0.96268" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="-0.003284 -0.004354 -0.000063" rpy="1.588747 0.868310 -0.632509"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.072409 0.001327 -0.046485" rpy="-2.542693 -0.283086 0.599317"/>
    <axis xyz="-0.318646 -0.577364 -0.751741"/>
    <limit lower="-0.23092" upper="0.23092" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.961941 -0.411757 -1.025401"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.57913" upper="0.16473" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.042922" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.22556" upper="0.08478" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.69405" offset="-0.07956"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.030958" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
