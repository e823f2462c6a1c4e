<?xml version="1.0"?>
<robot name="proc_circle_9000438">
  <link name="post">
    <visual><origin xyz="-0.081447 -0.070527 0.048853" rpy="0.909124 -0.833745 -0.334046"/><geometry><cylinder radius="0.014498" length="0.236595"/></geometry></visual>
    <collision><origin xyz="-0.081447 -0.070527 0.048853" rpy="0.909124 -0.833745 -0.334046"/><geometry><cylinder radius="0.014498" length="0.236595"/></geometry></collision>
    <inertial><origin xyz="-0.081447 -0.070527 0.048853"/><mass value="0.50000"/><inertia ixx="1.1195e-02" ixy="0" ixz="0" iyy="1.1195e-02" iyz="0" izz="1.1195e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.024189" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.108596 0.108596 0.048377"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024189" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.108596 0.108596 0.048377"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024189"/><mass value="0.30000"/><inertia ixx="3.5379e-04" ixy="0" ixz="0" iyy="3.5379e-04" iyz="0" izz="3.5379e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008899"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008899"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5838e-07" ixy="0" ixz="0" iyy="1.5838e-07" iyz="0" izz="1.5838e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.039165" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.017798 0.017798 0.078330"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.039165" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.017798 0.017798 0.078330"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.039165"/><mass value="0.01000"/><inertia ixx="6.1355e-06" ixy="0" ixz="0" iyy="6.1355e-06" iyz="0" izz="6.1355e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.006817" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008187"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006817" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008187"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006817"/><mass value="0.01000"/><inertia ixx="2.6810e-07" ixy="0" ixz="0" iyy="2.6810e-07" iyz="0" izz="2.6810e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008899"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008899"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.5838e-07" ixy="0" ixz="0" iyy="1.5838e-07" iyz="0" izz="1.5838e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.034955" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017798 0.017798 0.069910"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034955" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017798 0.017798 0.069910"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034955"/><mass value="0.01000"/><inertia ixx="4.8873e-06" ixy="0" ixz="0" iyy="4.8873e-06" iyz="0" izz="4.8873e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018308" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008187" length="0.036615"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018308" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008187" length="0.036615"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018308"/><mass value="0.01000"/><inertia ixx="5.3628e-06" ixy="0" ixz="0" iyy="5.3628e-06" iyz="0" izz="5.3628e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008899"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008899"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5838e-07" ixy="0" ixz="0" iyy="1.5838e-07" iyz="0" izz="1.5838e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.005538 0.005442 -0.017195" rpy="2.820294 0.281834 3.043575"/><geometry><box size="0.017798 0.017798 0.037735"/></geometry></visual>
    <collision><origin xyz="0.005538 0.005442 -0.017195" rpy="2.820294 0.281834 3.043575"/><geometry><box size="0.017798 0.017798 0.037735"/></geometry></collision>
    <inertial><origin xyz="0.005538 0.005442 -0.017195"/><mass value="0.01000"/><inertia ixx="1.4239e-06" ixy="0" ixz="0" iyy="1.4239e-06" iyz="0" izz="1.4239e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012605" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.012605"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012605" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.012605"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012605"/><mass value="0.01000"/><inertia ixx="6.3555e-07" ixy="0" ixz="0" iyy="6.3555e-07" iyz="0" izz="6.3555e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.995297 0.816908 -2.293093"/><geometry><sphere radius="0.008899"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.995297 0.816908 -2.293093"/><geometry><sphere radius="0.008899"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5838e-07" ixy="0" ixz="0" iyy="1.5838e-07" iyz="0" izz="1.5838e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.025669" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008899" length="0.051337"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.025669" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008899" length="0.051337"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.025669"/><mass value="0.01000"/><inertia ixx="1.0542e-05" ixy="0" ixz="0" iyy="1.0542e-05" iyz="0" izz="1.0542e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.017318" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008187" length="0.034636"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.017318" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008187" length="0.034636"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.017318"/><mass value="0.01000"/><inertia ixx="4.7985e-06" ixy="0" ixz="0" iyy="4.7985e-06" iyz="0" izz="4.7985e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.349445 -0.867324 -1.703804"/><geometry><sphere radius="0.008899"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.349445 -0.867324 -1.703804"/><geometry><sphere radius="0.008899"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5838e-07" ixy="0" ixz="0" iyy="1.5838e-07" iyz="0" izz="1.5838e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.031747" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008899" length="0.063495"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031747" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008899" length="0.063495"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031747"/><mass value="0.01000"/><inertia ixx="1.6126e-05" ixy="0" ixz="0" iyy="1.6126e-05" iyz="0" izz="1.6126e-05"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.909124 -0.833745 -0.334046"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.013800 -0.036903 -0.059276" rpy="2.966744 -0.000000 0.357864"/>
    <axis xyz="0.000000 -0.000000 1.000000"/>
    <limit lower="-0.29378" upper="0.29378" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.078330" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.037098 -0.013267 -0.059276" rpy="2.996672 0.000000 -1.227351"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.29378" upper="0.29378" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.069910" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01985" upper="0.00862" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.028530 0.027172 -0.059276" rpy="2.963304 -0.000000 -2.331832"/>
    <axis xyz="0.000000 -0.000000 1.000000"/>
    <limit lower="-0.29378" upper="0.29378" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.835064 -0.297910 3.135896"/>
    <axis xyz="-0.955936 0.094000 -0.278118"/>
    <limit lower="-0.47177" upper="1.12104" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.011076 0.010885 -0.034391" rpy="2.820294 0.281834 3.043575"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.60573" upper="1.53020" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.27820" offset="0.04729"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.019492 0.034240 -0.059276" rpy="1.303911 0.988770 0.086297"/>
    <axis xyz="-0.882204 0.377148 0.281913"/>
    <limit lower="-0.29378" upper="0.29378" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.995297 0.816908 -2.293093"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 -0.000000 0.051337" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.000000 -0.000000 0.034636" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f4_spread"/>
    <origin xyz="0.039398 -0.000300 -0.059276" rpy="-2.231159 -0.422661 -0.101818"/>
    <axis xyz="0.244331 -0.755587 -0.607775"/>
    <limit lower="-0.29378" upper="0.29378" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.349445 -0.867324 -1.703804"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.063495" rpy="-0.487847 -0.126600 2.660405"/>
  </joint>
</robot>
