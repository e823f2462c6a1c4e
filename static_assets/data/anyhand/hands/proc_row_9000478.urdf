<?xml version="1.0"?>
<robot name="proc_row_9000478">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.003236 0.014927 0.041847" rpy="0.308432 0.168095 2.871555"/><geometry><box size="0.089070 0.016478 0.089094"/></geometry></visual>
    <collision><origin xyz="-0.003236 0.014927 0.041847" rpy="0.308432 0.168095 2.871555"/><geometry><box size="0.089070 0.016478 0.089094"/></geometry></collision>
    <inertial><origin xyz="-0.003236 0.014927 0.041847"/><mass value="0.30000"/><inertia ixx="2.3813e-04" ixy="0" ixz="0" iyy="2.3813e-04" iyz="0" izz="2.3813e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019483" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018969 0.018969 0.038966"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019483" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018969 0.018969 0.038966"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019483"/><mass value="0.01000"/><inertia ixx="1.5183e-06" ixy="0" ixz="0" iyy="1.5183e-06" iyz="0" izz="1.5183e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.013778 0.006011 -0.000834" rpy="1.626618 0.115039 -1.975765"/><geometry><cylinder radius="0.008726" length="0.030111"/></geometry></visual>
    <collision><origin xyz="-0.013778 0.006011 -0.000834" rpy="1.626618 0.115039 -1.975765"/><geometry><cylinder radius="0.008726" length="0.030111"/></geometry></collision>
    <inertial><origin xyz="-0.013778 0.006011 -0.000834"/><mass value="0.01000"/><inertia ixx="3.6268e-06" ixy="0" ixz="0" iyy="3.6268e-06" iyz="0" izz="3.6268e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.005135 -0.005179 0.004171" rpy="-0.897071 -0.650594 -2.810845"/><geometry><sphere radius="0.008402"/></geometry></visual>
    <collision><origin xyz="0.005135 -0.005179 0.004171" rpy="-0.897071 -0.650594 -2.810845"/><geometry><sphere radius="0.008402"/></geometry></collision>
    <inertial><origin xyz="0.005135 -0.005179 0.004171"/><mass value="0.01000"/><inertia ixx="2.8239e-07" ixy="0" ixz="0" iyy="2.8239e-07" iyz="0" izz="2.8239e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.002134 -0.003310 0.000857" rpy="-0.988181 1.173921 -2.022917"/><geometry><sphere radius="0.008062"/></geometry></visual>
    <collision><origin xyz="0.002134 -0.003310 0.000857" rpy="-0.988181 1.173921 -2.022917"/><geometry><sphere radius="0.008062"/></geometry></collision>
    <inertial><origin xyz="0.002134 -0.003310 0.000857"/><mass value="0.00400"/><inertia ixx="1.0398e-07" ixy="0" ixz="0" iyy="1.0398e-07" iyz="0" izz="1.0398e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008622"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008622"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4868e-07" ixy="0" ixz="0" iyy="1.4868e-07" iyz="0" izz="1.4868e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.048543" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008622" length="0.097085"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.048543" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008622" length="0.097085"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.048543"/><mass value="0.01000"/><inertia ixx="3.7702e-05" ixy="0" ixz="0" iyy="3.7702e-05" iyz="0" izz="3.7702e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008622"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008622"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4868e-07" ixy="0" ixz="0" iyy="1.4868e-07" iyz="0" izz="1.4868e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.052270" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017244 0.017244 0.104540"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052270" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017244 0.017244 0.104540"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052270"/><mass value="0.01000"/><inertia ixx="1.0929e-05" ixy="0" ixz="0" iyy="1.0929e-05" iyz="0" izz="1.0929e-05"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.052451 0.064590 0.023718" rpy="-0.863729 -0.107028 0.261737"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.044387 0.021665 0.031336" rpy="-1.533215 -0.348035 -1.467092"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.70732" upper="0.10506" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.038966" rpy="1.708732 1.155904 -2.900014"/>
    <axis xyz="0.391386 0.913040 0.114785"/>
    <limit lower="-0.87724" upper="0.10358" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.027557 0.012022 -0.001669" rpy="-2.384953 0.191719 1.818981"/>
    <axis xyz="-0.752595 -0.258412 0.605660"/>
    <limit lower="-0.01113" upper="0.89906" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.010271 -0.010359 0.008343" rpy="-1.844206 0.364448 -1.303320"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.020147 0.026162 0.098377" rpy="0.315751 0.269921 2.905194"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.20433" upper="0.20433" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19302" upper="1.12675" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.097085" rpy="-0.396735 0.090444 1.941973"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.033146 0.045114 0.087495" rpy="0.307338 0.146383 2.864565"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.26183" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.33348" upper="0.17691" effort="2" velocity="4"/>
  </joint>
</robot>
