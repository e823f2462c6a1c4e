<?xml version="1.0"?>
<robot name="proc_row_9000252">
  <link name="palm">
    <visual><origin xyz="-0.023585 0.030389 -0.030000" rpy="-3.059510 -0.905816 2.126614"/><geometry><box size="0.065665 0.028509 0.097565"/></geometry></visual>
    <collision><origin xyz="-0.023585 0.030389 -0.030000" rpy="-3.059510 -0.905816 2.126614"/><geometry><box size="0.065665 0.028509 0.097565"/></geometry></collision>
    <inertial><origin xyz="-0.023585 0.030389 -0.030000"/><mass value="0.30000"/><inertia ixx="2.8557e-04" ixy="0" ixz="0" iyy="2.8557e-04" iyz="0" izz="2.8557e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-3.088679 0.447283 -2.481678"/><geometry><sphere radius="0.008979"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-3.088679 0.447283 -2.481678"/><geometry><sphere radius="0.008979"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6124e-07" ixy="0" ixz="0" iyy="1.6124e-07" iyz="0" izz="1.6124e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.019012 -0.014489 -0.010602" rpy="-2.073959 -0.572039 -1.932407"/><geometry><cylinder radius="0.008979" length="0.052300"/></geometry></visual>
    <collision><origin xyz="0.019012 -0.014489 -0.010602" rpy="-2.073959 -0.572039 -1.932407"/><geometry><cylinder radius="0.008979" length="0.052300"/></geometry></collision>
    <inertial><origin xyz="0.019012 -0.014489 -0.010602"/><mass value="0.01000"/><inertia ixx="1.0941e-05" ixy="0" ixz="0" iyy="1.0941e-05" iyz="0" izz="1.0941e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.005276" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016521 0.016521 0.010552"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005276" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016521 0.016521 0.010552"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005276"/><mass value="0.01000"/><inertia ixx="2.7295e-07" ixy="0" ixz="0" iyy="2.7295e-07" iyz="0" izz="2.7295e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.018527" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008163" length="0.037053"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018527" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008163" length="0.037053"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018527"/><mass value="0.01000"/><inertia ixx="5.4918e-06" ixy="0" ixz="0" iyy="5.4918e-06" iyz="0" izz="5.4918e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.001114 0.006855 -0.013497" rpy="2.957483 0.440637 -1.821369"/><geometry><cylinder radius="0.007510" length="0.030358"/></geometry></visual>
    <collision><origin xyz="-0.001114 0.006855 -0.013497" rpy="2.957483 0.440637 -1.821369"/><geometry><cylinder radius="0.007510" length="0.030358"/></geometry></collision>
    <inertial><origin xyz="-0.001114 0.006855 -0.013497"/><mass value="0.01000"/><inertia ixx="3.6865e-06" ixy="0" ixz="0" iyy="3.6865e-06" iyz="0" izz="3.6865e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.004276" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006857" length="0.008552"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004276" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006857" length="0.008552"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004276"/><mass value="0.01000"/><inertia ixx="2.9254e-07" ixy="0" ixz="0" iyy="2.9254e-07" iyz="0" izz="2.9254e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.015191" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016325 0.016325 0.030382"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015191" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016325 0.016325 0.030382"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015191"/><mass value="0.01000"/><inertia ixx="9.2304e-07" ixy="0" ixz="0" iyy="9.2304e-07" iyz="0" izz="9.2304e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000600 -0.008924 0.006814" rpy="-0.907024 -0.180988 3.068834"/><geometry><box size="0.015019 0.015019 0.022487"/></geometry></visual>
    <collision><origin xyz="0.000600 -0.008924 0.006814" rpy="-0.907024 -0.180988 3.068834"/><geometry><box size="0.015019 0.015019 0.022487"/></geometry></collision>
    <inertial><origin xyz="0.000600 -0.008924 0.006814"/><mass value="0.01000"/><inertia ixx="5.0568e-07" ixy="0" ixz="0" iyy="5.0568e-07" iyz="0" izz="5.0568e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.004618 0.006139 0.003227" rpy="0.807142 -0.976429 -1.826095"/><geometry><cylinder radius="0.006857" length="0.016665"/></geometry></visual>
    <collision><origin xyz="-0.004618 0.006139 0.003227" rpy="0.807142 -0.976429 -1.826095"/><geometry><cylinder radius="0.006857" length="0.016665"/></geometry></collision>
    <inertial><origin xyz="-0.004618 0.006139 0.003227"/><mass value="0.01000"/><inertia ixx="1.1108e-06" ixy="0" ixz="0" iyy="1.1108e-06" iyz="0" izz="1.1108e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.007061" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012407 0.012407 0.014121"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007061" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012407 0.012407 0.014121"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007061"/><mass value="0.01000"/><inertia ixx="1.9941e-07" ixy="0" ixz="0" iyy="1.9941e-07" iyz="0" izz="1.9941e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.002568 0.026511 -0.018721" rpy="1.652879 -0.905816 2.126614"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.002568 0.026511 -0.018721" rpy="1.652879 -0.905816 2.126614"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.030008 -0.009544 -0.043465" rpy="-1.635791 0.930921 -1.670700"/>
    <axis xyz="-0.594119 0.802963 -0.047686"/>
    <limit lower="0.00000" upper="1.13560" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.378359 0.519504 -0.197488"/>
    <axis xyz="-0.297459 -0.786423 0.541347"/>
    <limit lower="-0.14464" upper="1.13916" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.038025 -0.028979 -0.021204" rpy="-2.073959 -0.572039 -1.932407"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14246" upper="0.82227" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.67357" offset="0.00497"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.010552" rpy="-1.262511 -0.154239 -1.993176"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.018603 -0.078458 -0.011580" rpy="1.570796 -0.000000 0.075363"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77181" upper="-0.09410" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.037053" rpy="2.671658 0.073449 -1.797616"/>
    <axis xyz="-0.224274 -0.876234 -0.426515"/>
    <limit lower="0.06924" upper="0.73615" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.002228 0.013710 -0.026994" rpy="2.957483 0.440637 -1.821369"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63576" upper="-0.06643" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-0.70375" offset="-0.06770"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.018603 -0.078458 -0.012900" rpy="1.570796 -0.000000 0.045561"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.56806" upper="0.06540" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.030382" rpy="-0.918650 -0.053370 -2.954036"/>
    <axis xyz="0.981064 -0.071507 -0.180001"/>
    <limit lower="-0.69788" upper="-0.05919" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.001200 -0.017847 0.013628" rpy="0.468723 1.491772 -2.155259"/>
    <axis xyz="0.141416 0.541835 -0.828503"/>
    <limit lower="-0.54906" upper="0.05094" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.009236 0.012279 0.006454" rpy="0.807142 -0.976429 -1.826095"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02714" upper="0.68750" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.014121" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
