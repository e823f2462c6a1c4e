<?xml version="1.0"?>
<robot name="proc_circle_9000279">
  <link name="palm">
    <visual><origin xyz="-0.007197 0.001574 -0.008964" rpy="-2.483736 -0.218155 1.628552"/><geometry><cylinder radius="0.050250" length="0.023206"/></geometry></visual>
    <collision><origin xyz="-0.007197 0.001574 -0.008964" rpy="-2.483736 -0.218155 1.628552"/><geometry><cylinder radius="0.050250" length="0.023206"/></geometry></collision>
    <inertial><origin xyz="-0.007197 0.001574 -0.008964"/><mass value="0.30000"/><inertia ixx="3.0301e-04" ixy="0" ixz="0" iyy="3.0301e-04" iyz="0" izz="3.0301e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003539 -0.000990 0.001580" rpy="-1.156867 -0.188766 -1.925699"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003539 -0.000990 0.001580" rpy="-1.156867 -0.188766 -1.925699"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003539 -0.000990 0.001580"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.030796" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015779 0.015779 0.061591"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030796" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015779 0.015779 0.061591"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030796"/><mass value="0.01000"/><inertia ixx="3.7935e-06" ixy="0" ixz="0" iyy="3.7935e-06" iyz="0" izz="3.7935e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.019728" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014517 0.014517 0.039457"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019728" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014517 0.014517 0.039457"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019728"/><mass value="0.01000"/><inertia ixx="1.5568e-06" ixy="0" ixz="0" iyy="1.5568e-06" iyz="0" izz="1.5568e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017388" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007890" length="0.034775"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017388" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007890" length="0.034775"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017388"/><mass value="0.01000"/><inertia ixx="4.8373e-06" ixy="0" ixz="0" iyy="4.8373e-06" iyz="0" izz="4.8373e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013716" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007258" length="0.027433"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013716" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007258" length="0.027433"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013716"/><mass value="0.01000"/><inertia ixx="3.0102e-06" ixy="0" ixz="0" iyy="3.0102e-06" iyz="0" izz="3.0102e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.003654 0.011100 0.004208" rpy="1.223865 0.084463 2.793103"/><geometry><box size="0.013254 0.013254 0.024842"/></geometry></visual>
    <collision><origin xyz="0.003654 0.011100 0.004208" rpy="1.223865 0.084463 2.793103"/><geometry><box size="0.013254 0.013254 0.024842"/></geometry></collision>
    <inertial><origin xyz="0.003654 0.011100 0.004208"/><mass value="0.01000"/><inertia ixx="6.1710e-07" ixy="0" ixz="0" iyy="6.1710e-07" iyz="0" izz="6.1710e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.004308" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.011992 0.011992 0.008617"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004308" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.011992 0.011992 0.008617"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004308"/><mass value="0.01000"/><inertia ixx="1.4381e-07" ixy="0" ixz="0" iyy="1.4381e-07" iyz="0" izz="1.4381e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.033263" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007890" length="0.066527"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033263" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007890" length="0.066527"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033263"/><mass value="0.01000"/><inertia ixx="1.7703e-05" ixy="0" ixz="0" iyy="1.7703e-05" iyz="0" izz="1.7703e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018691" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014517 0.014517 0.037383"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018691" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014517 0.014517 0.037383"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018691"/><mass value="0.01000"/><inertia ixx="1.3975e-06" ixy="0" ixz="0" iyy="1.3975e-06" iyz="0" izz="1.3975e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.002255 -0.001386 -0.002058" rpy="2.603360 -0.774425 -1.883768"/><geometry><sphere radius="0.006706"/></geometry></visual>
    <collision><origin xyz="-0.002255 -0.001386 -0.002058" rpy="2.603360 -0.774425 -1.883768"/><geometry><sphere radius="0.006706"/></geometry></collision>
    <inertial><origin xyz="-0.002255 -0.001386 -0.002058"/><mass value="0.00400"/><inertia ixx="7.1955e-08" ixy="0" ixz="0" iyy="7.1955e-08" iyz="0" izz="7.1955e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.013034" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007890" length="0.026067"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013034" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007890" length="0.026067"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013034"/><mass value="0.01000"/><inertia ixx="2.7180e-06" ixy="0" ixz="0" iyy="2.7180e-06" iyz="0" izz="2.7180e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011062" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014517 0.014517 0.022124"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011062" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014517 0.014517 0.022124"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011062"/><mass value="0.01000"/><inertia ixx="4.8947e-07" ixy="0" ixz="0" iyy="4.8947e-07" iyz="0" izz="4.8947e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.004954 -0.007314 -0.003163" rpy="1.924335 -0.230230 0.511281"/><geometry><cylinder radius="0.006627" length="0.018766"/></geometry></visual>
    <collision><origin xyz="0.004954 -0.007314 -0.003163" rpy="1.924335 -0.230230 0.511281"/><geometry><cylinder radius="0.006627" length="0.018766"/></geometry></collision>
    <inertial><origin xyz="0.004954 -0.007314 -0.003163"/><mass value="0.01000"/><inertia ixx="1.4087e-06" ixy="0" ixz="0" iyy="1.4087e-06" iyz="0" izz="1.4087e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 0.000000 0.002364" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005996" length="0.004728"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002364" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005996" length="0.004728"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002364"/><mass value="0.01000"/><inertia ixx="1.4381e-07" ixy="0" ixz="0" iyy="1.4381e-07" iyz="0" izz="1.4381e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.835012 -0.423591 -0.416445"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.273146 -0.639670 -2.918141"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.032685 0.015932 -0.033096" rpy="2.875363 -0.000000 2.024348"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.20011" upper="1.28306" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.061591" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08852" upper="-0.02124" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.65217" offset="-0.20174"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.039457" rpy="-2.619667 0.619735 1.273292"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.019308 -0.030811 -0.033096" rpy="3.001996 -0.000000 0.559784"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50396" upper="0.25966" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.034775" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.05697" upper="0.65697" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.027433" rpy="1.208431 -0.298591 -2.940743"/>
    <axis xyz="-0.936539 0.340262 -0.084363"/>
    <limit lower="-0.03987" upper="0.69604" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.007308 0.022201 0.008416" rpy="1.223865 0.084463 2.793103"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72999" upper="0.19658" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="-0.029508 -0.021246 -0.033096" rpy="3.063208 -0.000000 -0.946769"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.066527" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="-0.000000 -0.000000 0.037383" rpy="-2.548794 0.737695 -1.872768"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="-0.025519 0.025902 -0.033096" rpy="2.986349 -0.000000 -2.363634"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49684" upper="0.65695" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.026067" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.58079" upper="0.94836" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.23864" offset="0.08462"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.022124" rpy="-1.978938 -0.556171 -0.020379"/>
    <axis xyz="-0.849107 -0.476385 -0.228201"/>
    <limit lower="-0.51297" upper="0.46998" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.76525" offset="0.03977"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.009907 -0.014629 -0.006326" rpy="1.924335 -0.230230 0.511281"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02541" upper="0.86404" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.68422" offset="0.36454"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.004728" rpy="2.949387 -0.714300 -2.566320"/>
  </joint>
</robot>
