<?xml version="1.0"?>
<robot name="proc_opposed_9000121">
  <link name="palm">
    <visual><origin xyz="-0.013852 0.014725 0.009205" rpy="-0.570941 -1.055839 -0.180149"/><geometry><box size="0.070425 0.086565 0.044426"/></geometry></visual>
    <collision><origin xyz="-0.013852 0.014725 0.009205" rpy="-0.570941 -1.055839 -0.180149"/><geometry><box size="0.070425 0.086565 0.044426"/></geometry></collision>
    <inertial><origin xyz="-0.013852 0.014725 0.009205"/><mass value="0.30000"/><inertia ixx="2.2481e-04" ixy="0" ixz="0" iyy="2.2481e-04" iyz="0" izz="2.2481e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.037260" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015846 0.015846 0.074520"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037260" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015846 0.015846 0.074520"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037260"/><mass value="0.01000"/><inertia ixx="5.5532e-06" ixy="0" ixz="0" iyy="5.5532e-06" iyz="0" izz="5.5532e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.032665" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015846 0.015846 0.065330"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032665" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015846 0.015846 0.065330"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032665"/><mass value="0.01000"/><inertia ixx="4.2680e-06" ixy="0" ixz="0" iyy="4.2680e-06" iyz="0" izz="4.2680e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.013243" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007923" length="0.026486"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013243" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007923" length="0.026486"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013243"/><mass value="0.01000"/><inertia ixx="2.8060e-06" ixy="0" ixz="0" iyy="2.8060e-06" iyz="0" izz="2.8060e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.002981 -0.005630 -0.008323" rpy="-2.495874 -0.106966 2.795337"/><geometry><box size="0.014578 0.014578 0.020963"/></geometry></visual>
    <collision><origin xyz="-0.002981 -0.005630 -0.008323" rpy="-2.495874 -0.106966 2.795337"/><geometry><box size="0.014578 0.014578 0.020963"/></geometry></collision>
    <inertial><origin xyz="-0.002981 -0.005630 -0.008323"/><mass value="0.01000"/><inertia ixx="4.3944e-07" ixy="0" ixz="0" iyy="4.3944e-07" iyz="0" izz="4.3944e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.005334 0.006754 -0.000638" rpy="1.644780 0.030349 -2.470847"/><geometry><box size="0.013311 0.013311 0.017259"/></geometry></visual>
    <collision><origin xyz="-0.005334 0.006754 -0.000638" rpy="1.644780 0.030349 -2.470847"/><geometry><box size="0.013311 0.013311 0.017259"/></geometry></collision>
    <inertial><origin xyz="-0.005334 0.006754 -0.000638"/><mass value="0.01000"/><inertia ixx="2.9788e-07" ixy="0" ixz="0" iyy="2.9788e-07" iyz="0" izz="2.9788e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003367" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006735"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003367" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006735"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003367"/><mass value="0.00400"/><inertia ixx="7.2566e-08" ixy="0" ixz="0" iyy="7.2566e-08" iyz="0" izz="7.2566e-08"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.015168 -0.269405 -2.260672"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.031360 0.023290 -0.054349" rpy="2.972189 -0.000000 -1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.53761" upper="0.28313" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.074520" rpy="0.971621 0.325306 1.716324"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.031360 -0.023290 -0.054349" rpy="2.913581 -0.000000 -1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.44622" upper="0.38948" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.065330" rpy="0.883216 -0.127287 -1.873460"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.031360 0.000000 -0.054349" rpy="3.100370 -0.000000 1.570796"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15741" upper="0.98656" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.026486" rpy="-2.546891 0.288417 2.920095"/>
    <axis xyz="-0.935274 0.337438 0.106762"/>
    <limit lower="-0.19733" upper="0.85069" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.005963 -0.011260 -0.016647" rpy="-2.221099 -0.465561 0.015605"/>
    <axis xyz="0.782998 0.621284 0.030344"/>
    <limit lower="-0.89195" upper="0.36709" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-1.10593" offset="0.09885"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="-0.010668 0.013507 -0.001275" rpy="1.644780 0.030349 -2.470847"/>
  </joint>
</robot>
