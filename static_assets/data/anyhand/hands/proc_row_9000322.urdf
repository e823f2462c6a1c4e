<?xml version="1.0"?>
<robot name="proc_row_9000322">
  <link name="post">
    <visual><origin xyz="0.086086 0.030268 -0.050912" rpy="-2.083760 0.120163 -1.300112"/><geometry><cylinder radius="0.018931" length="0.208989"/></geometry></visual>
    <collision><origin xyz="0.086086 0.030268 -0.050912" rpy="-2.083760 0.120163 -1.300112"/><geometry><cylinder radius="0.018931" length="0.208989"/></geometry></collision>
    <inertial><origin xyz="0.086086 0.030268 -0.050912"/><mass value="0.50000"/><inertia ixx="8.7353e-03" ixy="0" ixz="0" iyy="8.7353e-03" iyz="0" izz="8.7353e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.038470" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.071678 0.027509 0.076941"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038470" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.071678 0.027509 0.076941"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038470"/><mass value="0.30000"/><inertia ixx="1.7760e-04" ixy="0" ixz="0" iyy="1.7760e-04" iyz="0" izz="1.7760e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009746"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009746"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8997e-07" ixy="0" ixz="0" iyy="1.8997e-07" iyz="0" izz="1.8997e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.019965" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019492 0.019492 0.039930"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019965" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019492 0.019492 0.039930"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019965"/><mass value="0.01000"/><inertia ixx="1.5944e-06" ixy="0" ixz="0" iyy="1.5944e-06" iyz="0" izz="1.5944e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012484" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017933 0.017933 0.024969"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012484" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017933 0.017933 0.024969"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012484"/><mass value="0.01000"/><inertia ixx="6.2344e-07" ixy="0" ixz="0" iyy="6.2344e-07" iyz="0" izz="6.2344e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000495 -0.005918 0.000242" rpy="-1.516477 -0.723143 -3.094120"/><geometry><sphere radius="0.008187"/></geometry></visual>
    <collision><origin xyz="0.000495 -0.005918 0.000242" rpy="-1.516477 -0.723143 -3.094120"/><geometry><sphere radius="0.008187"/></geometry></collision>
    <inertial><origin xyz="0.000495 -0.005918 0.000242"/><mass value="0.01000"/><inertia ixx="2.6808e-07" ixy="0" ixz="0" iyy="2.6808e-07" iyz="0" izz="2.6808e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008860"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008860"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5700e-07" ixy="0" ixz="0" iyy="1.5700e-07" iyz="0" izz="1.5700e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.026874" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017720 0.017720 0.053747"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026874" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017720 0.017720 0.053747"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026874"/><mass value="0.01000"/><inertia ixx="2.8888e-06" ixy="0" ixz="0" iyy="2.8888e-06" iyz="0" izz="2.8888e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.026118" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016302 0.016302 0.052236"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026118" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016302 0.016302 0.052236"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026118"/><mass value="0.01000"/><inertia ixx="2.7286e-06" ixy="0" ixz="0" iyy="2.7286e-06" iyz="0" izz="2.7286e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008860"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008860"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5700e-07" ixy="0" ixz="0" iyy="1.5700e-07" iyz="0" izz="1.5700e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.036169" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008860" length="0.072339"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.036169" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008860" length="0.072339"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.036169"/><mass value="0.01000"/><inertia ixx="2.0932e-05" ixy="0" ixz="0" iyy="2.0932e-05" iyz="0" izz="2.0932e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.024539 -0.005269 -0.012290" rpy="-0.512963 0.120163 -1.300112"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.030129 -0.033274 0.020346" rpy="-1.570796 -0.000000 2.461285"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-1.11811" upper="1.11811" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67892" upper="0.17361" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.039930" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09197" upper="0.69197" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.024969" rpy="-1.529938 -0.083369 -2.421122"/>
    <axis xyz="0.748885 0.035578 -0.661744"/>
    <limit lower="-0.36707" upper="0.09320" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.60045" offset="0.09842"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.020681 -0.002900 0.087801" rpy="0.000000 -0.045184 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.34986" upper="0.34986" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.51867" upper="-0.03327" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.053747" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.49215" upper="-0.35438" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.69864" offset="-0.38114"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.020681 -0.002592 0.087801" rpy="0.000000 0.012468 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.44887" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.45090" upper="0.15377" effort="2" velocity="4"/>
  </joint>
</robot>
