<?xml version="1.0"?>
<robot name="proc_opposed_9000232">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.095281" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014254" length="0.190562"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.095281" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014254" length="0.190562"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.095281"/><mass value="0.50000"/><inertia ixx="7.2628e-03" ixy="0" ixz="0" iyy="7.2628e-03" iyz="0" izz="7.2628e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012939" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062544 0.086473 0.025878"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012939" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062544 0.086473 0.025878"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012939"/><mass value="0.30000"/><inertia ixx="2.2433e-04" ixy="0" ixz="0" iyy="2.2433e-04" iyz="0" izz="2.2433e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010452"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010452"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1850e-07" ixy="0" ixz="0" iyy="2.1850e-07" iyz="0" izz="2.1850e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.014169 0.015416 0.001051" rpy="1.114957 1.456652 -2.851567"/><geometry><box size="0.020905 0.020905 0.041929"/></geometry></visual>
    <collision><origin xyz="-0.014169 0.015416 0.001051" rpy="1.114957 1.456652 -2.851567"/><geometry><box size="0.020905 0.020905 0.041929"/></geometry></collision>
    <inertial><origin xyz="-0.014169 0.015416 0.001051"/><mass value="0.01000"/><inertia ixx="1.7581e-06" ixy="0" ixz="0" iyy="1.7581e-06" iyz="0" izz="1.7581e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.006624 0.012288 0.000519" rpy="1.269714 -1.445102 -2.348352"/><geometry><cylinder radius="0.009616" length="0.027939"/></geometry></visual>
    <collision><origin xyz="-0.006624 0.012288 0.000519" rpy="1.269714 -1.445102 -2.348352"/><geometry><cylinder radius="0.009616" length="0.027939"/></geometry></collision>
    <inertial><origin xyz="-0.006624 0.012288 0.000519"/><mass value="0.01000"/><inertia ixx="3.1224e-06" ixy="0" ixz="0" iyy="3.1224e-06" iyz="0" izz="3.1224e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.004205" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017560 0.017560 0.008411"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004205" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017560 0.017560 0.008411"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004205"/><mass value="0.01000"/><inertia ixx="3.0835e-07" ixy="0" ixz="0" iyy="3.0835e-07" iyz="0" izz="3.0835e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004442" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008884"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004442" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008884"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004442"/><mass value="0.00400"/><inertia ixx="1.2629e-07" ixy="0" ixz="0" iyy="1.2629e-07" iyz="0" izz="1.2629e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.028078 -0.563405 0.400183"/><geometry><sphere radius="0.010452"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.028078 -0.563405 0.400183"/><geometry><sphere radius="0.010452"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1850e-07" ixy="0" ixz="0" iyy="2.1850e-07" iyz="0" izz="2.1850e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.007557 0.019475 -0.012238" rpy="2.143048 -0.366861 -2.998528"/><geometry><cylinder radius="0.010452" length="0.048421"/></geometry></visual>
    <collision><origin xyz="-0.007557 0.019475 -0.012238" rpy="2.143048 -0.366861 -2.998528"/><geometry><cylinder radius="0.010452" length="0.048421"/></geometry></collision>
    <inertial><origin xyz="-0.007557 0.019475 -0.012238"/><mass value="0.01000"/><inertia ixx="9.3784e-06" ixy="0" ixz="0" iyy="9.3784e-06" iyz="0" izz="9.3784e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.008471" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019232 0.019232 0.016942"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008471" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019232 0.019232 0.016942"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008471"/><mass value="0.01000"/><inertia ixx="3.6988e-07" ixy="0" ixz="0" iyy="3.6988e-07" iyz="0" izz="3.6988e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.005820 -0.003433 -0.004307" rpy="-2.226597 -0.491883 2.452213"/><geometry><cylinder radius="0.008780" length="0.016025"/></geometry></visual>
    <collision><origin xyz="-0.005820 -0.003433 -0.004307" rpy="-2.226597 -0.491883 2.452213"/><geometry><cylinder radius="0.008780" length="0.016025"/></geometry></collision>
    <inertial><origin xyz="-0.005820 -0.003433 -0.004307"/><mass value="0.01000"/><inertia ixx="1.0272e-06" ixy="0" ixz="0" iyy="1.0272e-06" iyz="0" izz="1.0272e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.028784 0.000000 -0.038330" rpy="2.990947 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.39142" upper="0.39142" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.502715 0.742134 -1.719423"/>
    <axis xyz="0.109139 0.032572 0.993493"/>
    <limit lower="-0.99116" upper="0.46070" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.028338 0.030831 0.002102" rpy="2.957766 -0.153795 -1.888254"/>
    <axis xyz="-0.087947 -0.089338 0.992111"/>
    <limit lower="0.02686" upper="1.01163" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.013248 0.024577 0.001039" rpy="1.269714 -1.445102 -2.348352"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.16510" upper="0.94480" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.69021" offset="0.19656"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.008411" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.028784 0.000000 -0.038330" rpy="2.802904 -0.468744 2.080714"/>
    <axis xyz="0.502615 0.182127 -0.845108"/>
    <limit lower="-0.39142" upper="0.39142" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.974644 0.867108 -3.075882"/>
    <axis xyz="0.923921 0.133090 -0.358687"/>
    <limit lower="-0.99116" upper="0.46070" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.015113 0.038950 -0.024477" rpy="2.143048 -0.366861 -2.998528"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02230" upper="0.06933" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.016942" rpy="-2.468682 0.812989 2.997014"/>
    <axis xyz="-0.680159 0.560650 0.472287"/>
    <limit lower="-0.01408" upper="1.10603" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.011640 -0.006865 -0.008614" rpy="-2.226597 -0.491883 2.452213"/>
  </joint>
</robot>
