<?xml version="1.0"?>
<robot name="proc_opposed_9000317">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.011696" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062784 0.102757 0.023393"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011696" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062784 0.102757 0.023393"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011696"/><mass value="0.30000"/><inertia ixx="3.1677e-04" ixy="0" ixz="0" iyy="3.1677e-04" iyz="0" izz="3.1677e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.019602" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010655" length="0.039204"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019602" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010655" length="0.039204"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019602"/><mass value="0.01000"/><inertia ixx="6.1477e-06" ixy="0" ixz="0" iyy="6.1477e-06" iyz="0" izz="6.1477e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008242" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019605 0.019605 0.016483"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008242" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019605 0.019605 0.016483"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008242"/><mass value="0.01000"/><inertia ixx="3.8434e-07" ixy="0" ixz="0" iyy="3.8434e-07" iyz="0" izz="3.8434e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000585 0.004262 0.000281" rpy="-1.479907 -0.770592 -0.199761"/><geometry><cylinder radius="0.008950" length="0.008623"/></geometry></visual>
    <collision><origin xyz="0.000585 0.004262 0.000281" rpy="-1.479907 -0.770592 -0.199761"/><geometry><cylinder radius="0.008950" length="0.008623"/></geometry></collision>
    <inertial><origin xyz="0.000585 0.004262 0.000281"/><mass value="0.01000"/><inertia ixx="3.2040e-07" ixy="0" ixz="0" iyy="3.2040e-07" iyz="0" izz="3.2040e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.011203 -0.035919 -0.028626" rpy="-2.652740 0.815079 1.899600"/><geometry><cylinder radius="0.010655" length="0.094555"/></geometry></visual>
    <collision><origin xyz="-0.011203 -0.035919 -0.028626" rpy="-2.652740 0.815079 1.899600"/><geometry><cylinder radius="0.010655" length="0.094555"/></geometry></collision>
    <inertial><origin xyz="-0.011203 -0.035919 -0.028626"/><mass value="0.01000"/><inertia ixx="3.5762e-05" ixy="0" ixz="0" iyy="3.5762e-05" iyz="0" izz="3.5762e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.004528" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009056"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004528" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009056"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004528"/><mass value="0.00400"/><inertia ixx="1.3123e-07" ixy="0" ixz="0" iyy="1.3123e-07" iyz="0" izz="1.3123e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.024700" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021309 0.021309 0.049401"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024700" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021309 0.021309 0.049401"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024700"/><mass value="0.01000"/><inertia ixx="2.4404e-06" ixy="0" ixz="0" iyy="2.4404e-06" iyz="0" izz="2.4404e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005494 0.011902 0.005557" rpy="1.168670 0.073848 -2.740494"/><geometry><box size="0.019605 0.019605 0.028476"/></geometry></visual>
    <collision><origin xyz="-0.005494 0.011902 0.005557" rpy="1.168670 0.073848 -2.740494"/><geometry><box size="0.019605 0.019605 0.028476"/></geometry></collision>
    <inertial><origin xyz="-0.005494 0.011902 0.005557"/><mass value="0.01000"/><inertia ixx="8.1090e-07" ixy="0" ixz="0" iyy="8.1090e-07" iyz="0" izz="8.1090e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.012930" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017900 0.017900 0.025860"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012930" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017900 0.017900 0.025860"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012930"/><mass value="0.01000"/><inertia ixx="6.6873e-07" ixy="0" ixz="0" iyy="6.6873e-07" iyz="0" izz="6.6873e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.033722" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010655" length="0.067445"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033722" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010655" length="0.067445"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033722"/><mass value="0.01000"/><inertia ixx="1.8195e-05" ixy="0" ixz="0" iyy="1.8195e-05" iyz="0" izz="1.8195e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.016401" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021309 0.021309 0.032802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016401" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021309 0.021309 0.032802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016401"/><mass value="0.01000"/><inertia ixx="1.0760e-06" ixy="0" ixz="0" iyy="1.0760e-06" iyz="0" izz="1.0760e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.008775 -0.003522 0.010785" rpy="-0.718039 0.055321 2.015653"/><geometry><cylinder radius="0.009802" length="0.028685"/></geometry></visual>
    <collision><origin xyz="-0.008775 -0.003522 0.010785" rpy="-0.718039 0.055321 2.015653"/><geometry><cylinder radius="0.009802" length="0.028685"/></geometry></collision>
    <inertial><origin xyz="-0.008775 -0.003522 0.010785"/><mass value="0.01000"/><inertia ixx="3.2914e-06" ixy="0" ixz="0" iyy="3.2914e-06" iyz="0" izz="3.2914e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.010197" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008950" length="0.020395"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010197" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008950" length="0.020395"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010197"/><mass value="0.01000"/><inertia ixx="1.6638e-06" ixy="0" ixz="0" iyy="1.6638e-06" iyz="0" izz="1.6638e-06"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="0.000000 0.000000 0.007830" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016195 0.016195 0.015661"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007830" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016195 0.016195 0.015661"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007830"/><mass value="0.01000"/><inertia ixx="2.6228e-07" ixy="0" ixz="0" iyy="2.6228e-07" iyz="0" izz="2.6228e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.016738 0.036724 0.036047" rpy="-0.128143 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32131" upper="0.80817" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.039204" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90740" upper="0.52592" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.18047" offset="0.09662"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.016483" rpy="1.505018 -0.136070 0.781595"/>
    <axis xyz="-0.703230 0.142377 -0.696560"/>
    <limit lower="-0.59159" upper="0.24710" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.65401" offset="-0.01304"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.001170 0.008525 0.000562" rpy="-0.785967 -0.168641 -2.591931"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.036724 0.036047" rpy="-2.180285 0.481035 1.823275"/>
    <axis xyz="0.221456 -0.649072 0.727780"/>
    <limit lower="-1.17943" upper="0.43812" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="-0.022407 -0.071839 -0.057251" rpy="-2.652740 0.815079 1.899600"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.016738 0.036724 0.036047" rpy="-0.142406 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69411" upper="0.33373" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.049401" rpy="1.133960 0.396151 3.043557"/>
    <axis xyz="-0.918123 -0.389366 -0.073781"/>
    <limit lower="0.09806" upper="0.83714" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.010988 0.023804 0.011115" rpy="1.168670 0.073848 -2.740494"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.39136" upper="1.31925" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="1.12015" offset="0.33152"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.016738 -0.036724 0.036047" rpy="-0.033245 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.27836" upper="1.51850" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.067445" rpy="2.719541 -0.692195 -0.616288"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.016738 -0.036724 0.036047" rpy="-0.159570 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66116" upper="0.16926" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.032802" rpy="-0.315611 0.658328 -2.145026"/>
    <axis xyz="0.429671 -0.901291 0.055292"/>
    <limit lower="-0.62451" upper="-0.01718" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.017550 -0.007043 0.021570" rpy="-0.718039 0.055321 2.015653"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69741" upper="-0.09741" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="0.000000 0.000000 0.020395" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94255" upper="-0.08845" effort="2" velocity="4"/>
    <mimic joint="f4_j3" multiplier="1.25683" offset="-0.01603"/>
  </joint>
</robot>
