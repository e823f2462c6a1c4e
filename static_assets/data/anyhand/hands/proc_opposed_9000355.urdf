<?xml version="1.0"?>
<robot name="proc_opposed_9000355">
  <link name="post">
    <visual><origin xyz="0.018111 -0.086119 -0.040110" rpy="2.236326 0.834343 0.734044"/><geometry><cylinder radius="0.020317" length="0.193425"/></geometry></visual>
    <collision><origin xyz="0.018111 -0.086119 -0.040110" rpy="2.236326 0.834343 0.734044"/><geometry><cylinder radius="0.020317" length="0.193425"/></geometry></collision>
    <inertial><origin xyz="0.018111 -0.086119 -0.040110"/><mass value="0.50000"/><inertia ixx="7.4827e-03" ixy="0" ixz="0" iyy="7.4827e-03" iyz="0" izz="7.4827e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017874" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.061633 0.077386 0.035749"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017874" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.061633 0.077386 0.035749"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017874"/><mass value="0.30000"/><inertia ixx="1.7966e-04" ixy="0" ixz="0" iyy="1.7966e-04" iyz="0" izz="1.7966e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.005077 -0.002107 0.004334" rpy="-0.312929 0.862231 3.132184"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.005077 -0.002107 0.004334" rpy="-0.312929 0.862231 3.132184"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.005077 -0.002107 0.004334"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.802418 0.123462 -0.426953"/><geometry><sphere radius="0.009336"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.802418 0.123462 -0.426953"/><geometry><sphere radius="0.009336"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7432e-07" ixy="0" ixz="0" iyy="1.7432e-07" iyz="0" izz="1.7432e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.031534" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018672 0.018672 0.063068"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031534" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018672 0.018672 0.063068"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031534"/><mass value="0.01000"/><inertia ixx="3.9776e-06" ixy="0" ixz="0" iyy="3.9776e-06" iyz="0" izz="3.9776e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.004963 0.005461 -0.001390" rpy="-1.757127 0.045154 0.729223"/><geometry><box size="0.017178 0.017178 0.015018"/></geometry></visual>
    <collision><origin xyz="-0.004963 0.005461 -0.001390" rpy="-1.757127 0.045154 0.729223"/><geometry><box size="0.017178 0.017178 0.015018"/></geometry></collision>
    <inertial><origin xyz="-0.004963 0.005461 -0.001390"/><mass value="0.01000"/><inertia ixx="2.9509e-07" ixy="0" ixz="0" iyy="2.9509e-07" iyz="0" izz="2.9509e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="1.740184 0.254356 -1.104936"/><geometry><sphere radius="0.009336"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="1.740184 0.254356 -1.104936"/><geometry><sphere radius="0.009336"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7432e-07" ixy="0" ixz="0" iyy="1.7432e-07" iyz="0" izz="1.7432e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.025119 0.018633 -0.002524" rpy="-1.716030 -0.981542 -0.811567"/><geometry><cylinder radius="0.009336" length="0.062754"/></geometry></visual>
    <collision><origin xyz="0.025119 0.018633 -0.002524" rpy="-1.716030 -0.981542 -0.811567"/><geometry><cylinder radius="0.009336" length="0.062754"/></geometry></collision>
    <inertial><origin xyz="0.025119 0.018633 -0.002524"/><mass value="0.01000"/><inertia ixx="1.5752e-05" ixy="0" ixz="0" iyy="1.5752e-05" iyz="0" izz="1.5752e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.024584 -0.008135 2.004717"/>
    <axis xyz="0.192537 0.301116 -0.933948"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.674413 1.205304 1.001901"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.689033 -0.811450 1.903406"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.050650 0.014019 -0.009898" rpy="-2.437488 0.171629 1.561647"/>
    <axis xyz="0.377309 0.897631 -0.227809"/>
    <limit lower="-0.23748" upper="0.23748" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.802418 0.123462 -0.426953"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.063068" rpy="1.819992 0.722142 0.120704"/>
    <axis xyz="-0.744932 -0.665612 0.045139"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.009927 0.010921 -0.002779" rpy="-2.794185 -0.218059 -0.034724"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.017649 0.014329 -0.048406" rpy="2.197283 -0.615713 -2.151078"/>
    <axis xyz="-0.899703 -0.404865 -0.163155"/>
    <limit lower="-0.23748" upper="0.23748" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-2.400305 -0.214817 -2.196281"/>
    <axis xyz="-0.382552 0.403117 -0.831355"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.050238 0.037266 -0.005047" rpy="-1.716030 -0.981542 -0.811567"/>
  </joint>
</robot>
