<?xml version="1.0"?>
<robot name="proc_opposed_9000099">
  <link name="post">
    <visual><origin xyz="-0.023931 0.012308 0.004381" rpy="1.405514 -0.216428 -2.010037"/><geometry><cylinder radius="0.020644" length="0.054530"/></geometry></visual>
    <collision><origin xyz="-0.023931 0.012308 0.004381" rpy="1.405514 -0.216428 -2.010037"/><geometry><cylinder radius="0.020644" length="0.054530"/></geometry></collision>
    <inertial><origin xyz="-0.023931 0.012308 0.004381"/><mass value="0.50000"/><inertia ixx="5.9471e-04" ixy="0" ixz="0" iyy="5.9471e-04" iyz="0" izz="5.9471e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.024931" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070136 0.098847 0.049862"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024931" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070136 0.098847 0.049862"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024931"/><mass value="0.30000"/><inertia ixx="2.9312e-04" ixy="0" ixz="0" iyy="2.9312e-04" iyz="0" izz="2.9312e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.024046" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010052" length="0.048092"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024046" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010052" length="0.048092"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024046"/><mass value="0.01000"/><inertia ixx="9.2513e-06" ixy="0" ixz="0" iyy="9.2513e-06" iyz="0" izz="9.2513e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017439" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009247" length="0.034879"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017439" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009247" length="0.034879"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017439"/><mass value="0.01000"/><inertia ixx="4.8661e-06" ixy="0" ixz="0" iyy="4.8661e-06" iyz="0" izz="4.8661e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.004004 0.049491 -0.006043" rpy="-1.774953 0.932397 -0.084031"/><geometry><cylinder radius="0.010052" length="0.100038"/></geometry></visual>
    <collision><origin xyz="-0.004004 0.049491 -0.006043" rpy="-1.774953 0.932397 -0.084031"/><geometry><cylinder radius="0.010052" length="0.100038"/></geometry></collision>
    <inertial><origin xyz="-0.004004 0.049491 -0.006043"/><mass value="0.01000"/><inertia ixx="4.0031e-05" ixy="0" ixz="0" iyy="4.0031e-05" iyz="0" izz="4.0031e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.004272" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008544"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004272" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008544"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004272"/><mass value="0.00400"/><inertia ixx="1.1680e-07" ixy="0" ixz="0" iyy="1.1680e-07" iyz="0" izz="1.1680e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.042997" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020103 0.020103 0.085995"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042997" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020103 0.020103 0.085995"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042997"/><mass value="0.01000"/><inertia ixx="7.3951e-06" ixy="0" ixz="0" iyy="7.3951e-06" iyz="0" izz="7.3951e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.006486 0.009945 0.001453" rpy="-1.448884 -0.047838 -0.583821"/><geometry><sphere radius="0.011962"/></geometry></visual>
    <collision><origin xyz="0.006486 0.009945 0.001453" rpy="-1.448884 -0.047838 -0.583821"/><geometry><sphere radius="0.011962"/></geometry></collision>
    <inertial><origin xyz="0.006486 0.009945 0.001453"/><mass value="0.01000"/><inertia ixx="5.7232e-07" ixy="0" ixz="0" iyy="5.7232e-07" iyz="0" izz="5.7232e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.052212" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010052" length="0.104423"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052212" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010052" length="0.104423"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052212"/><mass value="0.01000"/><inertia ixx="4.3617e-05" ixy="0" ixz="0" iyy="4.3617e-05" iyz="0" izz="4.3617e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.004272" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008544"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004272" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008544"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004272"/><mass value="0.00400"/><inertia ixx="1.1680e-07" ixy="0" ixz="0" iyy="1.1680e-07" iyz="0" izz="1.1680e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.001755 -0.000903 -0.000321" rpy="-2.213210 1.299263 -2.670447"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.035372 0.021016 -0.061914" rpy="3.068617 -0.000000 -1.570796"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19966" upper="1.25746" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.048092" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.46644" upper="-0.02698" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.91924" offset="-0.26052"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.035372 -0.021016 -0.061914" rpy="-1.467228 -0.055976 -0.636942"/>
    <axis xyz="-0.593808 0.050016 0.803051"/>
    <limit lower="-1.25746" upper="0.19966" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="-0.008008 0.098982 -0.012086" rpy="-1.774953 0.932397 -0.084031"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.035372 0.021016 -0.061914" rpy="2.984096 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.085995" rpy="1.425713 -0.573140 0.127261"/>
    <axis xyz="-0.833408 0.550586 -0.047819"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.035372 -0.021016 -0.061914" rpy="3.053163 -0.000000 1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.25746" upper="0.19966" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.104423" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
