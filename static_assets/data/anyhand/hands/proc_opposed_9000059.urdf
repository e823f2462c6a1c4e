<?xml version="1.0"?>
<robot name="proc_opposed_9000059">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012650" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062475 0.108139 0.025300"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012650" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062475 0.108139 0.025300"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012650"/><mass value="0.30000"/><inertia ixx="3.5082e-04" ixy="0" ixz="0" iyy="3.5082e-04" iyz="0" izz="3.5082e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.004124 -0.001265 0.005513" rpy="0.265901 0.615828 0.143000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.004124 -0.001265 0.005513" rpy="0.265901 0.615828 0.143000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.004124 -0.001265 0.005513"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.018305 0.008694 0.020424" rpy="0.436786 0.670649 -2.940755"/><geometry><box size="0.017612 0.017612 0.057544"/></geometry></visual>
    <collision><origin xyz="-0.018305 0.008694 0.020424" rpy="0.436786 0.670649 -2.940755"/><geometry><box size="0.017612 0.017612 0.057544"/></geometry></collision>
    <inertial><origin xyz="-0.018305 0.008694 0.020424"/><mass value="0.01000"/><inertia ixx="3.3113e-06" ixy="0" ixz="0" iyy="3.3113e-06" iyz="0" izz="3.3113e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.021923" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016203 0.016203 0.043847"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021923" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016203 0.016203 0.043847"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021923"/><mass value="0.01000"/><inertia ixx="1.9225e-06" ixy="0" ixz="0" iyy="1.9225e-06" iyz="0" izz="1.9225e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019307" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008806" length="0.038613"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019307" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008806" length="0.038613"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019307"/><mass value="0.01000"/><inertia ixx="5.9640e-06" ixy="0" ixz="0" iyy="5.9640e-06" iyz="0" izz="5.9640e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.006779" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016203 0.016203 0.013557"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006779" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016203 0.016203 0.013557"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006779"/><mass value="0.01000"/><inertia ixx="2.6254e-07" ixy="0" ixz="0" iyy="2.6254e-07" iyz="0" izz="2.6254e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.004621" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007397" length="0.009242"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004621" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007397" length="0.009242"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004621"/><mass value="0.01000"/><inertia ixx="3.4169e-07" ixy="0" ixz="0" iyy="3.4169e-07" iyz="0" izz="3.4169e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003743" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007485"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003743" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007485"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003743"/><mass value="0.00400"/><inertia ixx="8.9644e-08" ixy="0" ixz="0" iyy="8.9644e-08" iyz="0" izz="8.9644e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.022260 0.004229 0.009083" rpy="0.109323 -1.187121 -3.071660"/><geometry><cylinder radius="0.008806" length="0.048822"/></geometry></visual>
    <collision><origin xyz="0.022260 0.004229 0.009083" rpy="0.109323 -1.187121 -3.071660"/><geometry><cylinder radius="0.008806" length="0.048822"/></geometry></collision>
    <inertial><origin xyz="0.022260 0.004229 0.009083"/><mass value="0.01000"/><inertia ixx="9.5345e-06" ixy="0" ixz="0" iyy="9.5345e-06" iyz="0" izz="9.5345e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017620" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016203 0.016203 0.035240"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017620" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016203 0.016203 0.035240"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017620"/><mass value="0.01000"/><inertia ixx="1.2419e-06" ixy="0" ixz="0" iyy="1.2419e-06" iyz="0" izz="1.2419e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.004775" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007397"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004775" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007397"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004775"/><mass value="0.01000"/><inertia ixx="2.1887e-07" ixy="0" ixz="0" iyy="2.1887e-07" iyz="0" izz="2.1887e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.002005 0.027937 -0.030181" rpy="-2.773619 0.667158 -0.941928"/><geometry><cylinder radius="0.008806" length="0.082350"/></geometry></visual>
    <collision><origin xyz="-0.002005 0.027937 -0.030181" rpy="-2.773619 0.667158 -0.941928"/><geometry><cylinder radius="0.008806" length="0.082350"/></geometry></collision>
    <inertial><origin xyz="-0.002005 0.027937 -0.030181"/><mass value="0.01000"/><inertia ixx="2.7126e-05" ixy="0" ixz="0" iyy="2.7126e-05" iyz="0" izz="2.7126e-05"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.025173" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017612 0.017612 0.050346"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025173" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017612 0.017612 0.050346"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025173"/><mass value="0.01000"/><inertia ixx="2.5348e-06" ixy="0" ixz="0" iyy="2.5348e-06" iyz="0" izz="2.5348e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.009383" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016203 0.016203 0.018766"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009383" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016203 0.016203 0.018766"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009383"/><mass value="0.01000"/><inertia ixx="3.5216e-07" ixy="0" ixz="0" iyy="3.5216e-07" iyz="0" izz="3.5216e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.916105 0.629938 -1.586557"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.054375 0.019724 -0.000649" rpy="-1.777763 -0.616049 0.926889"/>
    <axis xyz="-0.767671 -0.156284 -0.621495"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.036610 0.017389 0.040848" rpy="0.436786 0.670649 -2.940755"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.043847" rpy="-2.554292 0.900527 1.226810"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.054609 0.001723 -0.004603" rpy="2.440695 0.216185 -1.583836"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86168" upper="0.34283" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.038613" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09366" upper="0.95434" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.013557" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.95883" upper="0.13499" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.009242" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="-0.054844 -0.016278 -0.008556" rpy="-2.046134 0.418968 2.586010"/>
    <axis xyz="0.373416 0.026157 -0.927295"/>
    <limit lower="-0.88161" upper="0.21210" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.044520 0.008458 0.018167" rpy="0.109323 -1.187121 -3.071660"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86477" upper="-0.03107" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.035240" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07674" upper="0.97421" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-1.14064" offset="-0.06218"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.009550" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.012304 0.029325 -0.048319" rpy="-0.686464 -0.638694 2.688255"/>
    <axis xyz="-0.462104 0.635296 0.618756"/>
    <limit lower="-1.29790" upper="0.33782" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="finger_mount"/><child link="f4_l1"/>
    <origin xyz="0.011834 -0.006677 -0.056226" rpy="-2.711476 -0.216185 1.557757"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.33969" upper="1.64344" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.050346" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18395" upper="0.18810" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.018766" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
