<?xml version="1.0"?>
<robot name="proc_opposed_9000437">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018054" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.067299 0.071868 0.036109"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018054" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.067299 0.071868 0.036109"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018054"/><mass value="0.30000"/><inertia ixx="1.5495e-04" ixy="0" ixz="0" iyy="1.5495e-04" iyz="0" izz="1.5495e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008378"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008378"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4038e-07" ixy="0" ixz="0" iyy="1.4038e-07" iyz="0" izz="1.4038e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.036341 0.007841 0.010671" rpy="1.116818 0.890414 1.420757"/><geometry><cylinder radius="0.008378" length="0.077357"/></geometry></visual>
    <collision><origin xyz="0.036341 0.007841 0.010671" rpy="1.116818 0.890414 1.420757"/><geometry><cylinder radius="0.008378" length="0.077357"/></geometry></collision>
    <inertial><origin xyz="0.036341 0.007841 0.010671"/><mass value="0.01000"/><inertia ixx="2.3936e-05" ixy="0" ixz="0" iyy="2.3936e-05" iyz="0" izz="2.3936e-05"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.674435 1.252985 -2.107130"/><geometry><sphere radius="0.008378"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.674435 1.252985 -2.107130"/><geometry><sphere radius="0.008378"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4038e-07" ixy="0" ixz="0" iyy="1.4038e-07" iyz="0" izz="1.4038e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.010938 -0.028491 -0.012110" rpy="-2.999779 1.189005 2.090001"/><geometry><box size="0.016756 0.016756 0.065667"/></geometry></visual>
    <collision><origin xyz="0.010938 -0.028491 -0.012110" rpy="-2.999779 1.189005 2.090001"/><geometry><box size="0.016756 0.016756 0.065667"/></geometry></collision>
    <inertial><origin xyz="0.010938 -0.028491 -0.012110"/><mass value="0.01000"/><inertia ixx="4.3121e-06" ixy="0" ixz="0" iyy="4.3121e-06" iyz="0" izz="4.3121e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="1.974709 0.648905 1.219165"/><geometry><sphere radius="0.008378"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="1.974709 0.648905 1.219165"/><geometry><sphere radius="0.008378"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4038e-07" ixy="0" ixz="0" iyy="1.4038e-07" iyz="0" izz="1.4038e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.012901" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016756 0.016756 0.025803"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012901" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016756 0.016756 0.025803"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012901"/><mass value="0.01000"/><inertia ixx="6.6578e-07" ixy="0" ixz="0" iyy="6.6578e-07" iyz="0" izz="6.6578e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.008404" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015415 0.015415 0.016808"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008404" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015415 0.015415 0.016808"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008404"/><mass value="0.01000"/><inertia ixx="2.8251e-07" ixy="0" ixz="0" iyy="2.8251e-07" iyz="0" izz="2.8251e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.005846" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014075 0.014075 0.011691"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005846" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014075 0.014075 0.011691"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005846"/><mass value="0.01000"/><inertia ixx="1.9810e-07" ixy="0" ixz="0" iyy="1.9810e-07" iyz="0" izz="1.9810e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.004080" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006367"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004080" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006367"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004080"/><mass value="0.01000"/><inertia ixx="1.6216e-07" ixy="0" ixz="0" iyy="1.6216e-07" iyz="0" izz="1.6216e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000409 0.003065 0.001765" rpy="-0.782447 0.797092 0.491093"/><geometry><sphere radius="0.007121"/></geometry></visual>
    <collision><origin xyz="0.000409 0.003065 0.001765" rpy="-0.782447 0.797092 0.491093"/><geometry><sphere radius="0.007121"/></geometry></collision>
    <inertial><origin xyz="0.000409 0.003065 0.001765"/><mass value="0.00400"/><inertia ixx="8.1137e-08" ixy="0" ixz="0" iyy="8.1137e-08" iyz="0" izz="8.1137e-08"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.023556 0.021272 -0.046487" rpy="3.025031 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.42837" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.633722 -1.221368 -1.292554"/>
    <axis xyz="-0.094035 -0.622022 0.777333"/>
    <limit lower="-1.08082" upper="0.15422" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.023556 -0.021272 -0.046487" rpy="2.424048 -1.282821 2.544522"/>
    <axis xyz="0.915900 0.318678 -0.244072"/>
    <limit lower="-0.39082" upper="0.39082" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.518209 -0.452638 -1.498554"/>
    <axis xyz="0.184872 -0.323482 0.927999"/>
    <limit lower="-1.52205" upper="0.41068" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.021876 -0.056982 -0.024221" rpy="-2.999779 1.189005 2.090001"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.023556 0.000000 -0.046487" rpy="0.909980 0.674945 0.359163"/>
    <axis xyz="0.781461 -0.539688 -0.313136"/>
    <limit lower="-0.31546" upper="0.31546" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="1.974709 0.648905 1.219165"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32655" upper="0.62215" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.025803" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93816" upper="0.00441" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.016808" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.58627" upper="0.17548" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.011691" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04650" upper="0.88793" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.008159" rpy="1.048493 -0.115124 -0.901656"/>
  </joint>
</robot>
