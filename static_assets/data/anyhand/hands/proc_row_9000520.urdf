<?xml version="1.0"?>
<robot name="proc_row_9000520">
  <link name="palm">
    <visual><origin xyz="0.009965 0.028561 -0.010294" rpy="-1.944069 0.487673 -0.517192"/><geometry><cylinder radius="0.047809" length="0.063906"/></geometry></visual>
    <collision><origin xyz="0.009965 0.028561 -0.010294" rpy="-1.944069 0.487673 -0.517192"/><geometry><cylinder radius="0.047809" length="0.063906"/></geometry></collision>
    <inertial><origin xyz="0.009965 0.028561 -0.010294"/><mass value="0.30000"/><inertia ixx="4.9008e-04" ixy="0" ixz="0" iyy="4.9008e-04" iyz="0" izz="4.9008e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000345 -0.006265 -0.003104" rpy="2.030372 0.024859 0.067382"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000345 -0.006265 -0.003104" rpy="2.030372 0.024859 0.067382"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000345 -0.006265 -0.003104"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.033450" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014502 0.014502 0.066901"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033450" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014502 0.014502 0.066901"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033450"/><mass value="0.01000"/><inertia ixx="4.4757e-06" ixy="0" ixz="0" iyy="4.4757e-06" iyz="0" izz="4.4757e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.010293 -0.004659 -0.001091" rpy="-1.675929 -0.414015 -1.953424"/><geometry><box size="0.013342 0.013342 0.022702"/></geometry></visual>
    <collision><origin xyz="0.010293 -0.004659 -0.001091" rpy="-1.675929 -0.414015 -1.953424"/><geometry><box size="0.013342 0.013342 0.022702"/></geometry></collision>
    <inertial><origin xyz="0.010293 -0.004659 -0.001091"/><mass value="0.01000"/><inertia ixx="5.1536e-07" ixy="0" ixz="0" iyy="5.1536e-07" iyz="0" izz="5.1536e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.104987 0.321249 -0.182644"/><geometry><sphere radius="0.006592"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.104987 0.321249 -0.182644"/><geometry><sphere radius="0.006592"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.6902e-08" ixy="0" ixz="0" iyy="8.6902e-08" iyz="0" izz="8.6902e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.006695 0.019584 -0.022972" rpy="2.410351 -0.061590 2.743703"/><geometry><cylinder radius="0.006592" length="0.061841"/></geometry></visual>
    <collision><origin xyz="0.006695 0.019584 -0.022972" rpy="2.410351 -0.061590 2.743703"/><geometry><cylinder radius="0.006592" length="0.061841"/></geometry></collision>
    <inertial><origin xyz="0.006695 0.019584 -0.022972"/><mass value="0.01000"/><inertia ixx="1.5297e-05" ixy="0" ixz="0" iyy="1.5297e-05" iyz="0" izz="1.5297e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.002923 0.010726 0.012388" rpy="0.557343 0.501264 2.750875"/><geometry><box size="0.012129 0.012129 0.033290"/></geometry></visual>
    <collision><origin xyz="-0.002923 0.010726 0.012388" rpy="0.557343 0.501264 2.750875"/><geometry><box size="0.012129 0.012129 0.033290"/></geometry></collision>
    <inertial><origin xyz="-0.002923 0.010726 0.012388"/><mass value="0.01000"/><inertia ixx="1.1082e-06" ixy="0" ixz="0" iyy="1.1082e-06" iyz="0" izz="1.1082e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006592"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006592"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.6902e-08" ixy="0" ixz="0" iyy="8.6902e-08" iyz="0" izz="8.6902e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.051854" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006592" length="0.103708"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051854" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006592" length="0.103708"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051854"/><mass value="0.01000"/><inertia ixx="4.3021e-05" ixy="0" ixz="0" iyy="4.3021e-05" iyz="0" izz="4.3021e-05"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.020772 0.012296 -0.045504" rpy="2.768320 0.487673 -0.517192"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.020772 0.012296 -0.045504" rpy="0.702095 0.513434 -0.593610"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.045350 0.097223 0.055630" rpy="1.140045 0.167312 -2.676354"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.066901" rpy="-1.800718 -1.135638 -2.516391"/>
    <axis xyz="0.341815 0.849309 -0.402288"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.020586 -0.009318 -0.002181" rpy="-1.675929 -0.414015 -1.953424"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.031162 0.065282 -0.025570" rpy="-2.599574 0.474084 0.123282"/>
    <axis xyz="-0.148091 -0.983962 0.099434"/>
    <limit lower="-0.32726" upper="0.32726" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.662281 -0.480696 2.556604"/>
    <axis xyz="-0.920133 0.386739 0.061551"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.013390 0.039169 -0.045944" rpy="-1.860580 0.295798 -0.988651"/>
    <axis xyz="0.810883 -0.333998 0.480534"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.005847 0.021452 0.024776" rpy="0.557343 0.501264 2.750875"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.020451 0.075262 -0.023657" rpy="-2.682110 0.015502 0.062750"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.22883" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.29639" upper="0.06470" effort="2" velocity="4"/>
  </joint>
</robot>
