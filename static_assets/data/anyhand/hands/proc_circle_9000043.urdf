<?xml version="1.0"?>
<robot name="proc_circle_9000043">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.027274" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.044044" length="0.054548"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027274" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.044044" length="0.054548"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027274"/><mass value="0.30000"/><inertia ixx="3.5706e-04" ixy="0" ixz="0" iyy="3.5706e-04" iyz="0" izz="3.5706e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.108028 0.236233 1.256989"/><geometry><sphere radius="0.008351"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.108028 0.236233 1.256989"/><geometry><sphere radius="0.008351"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3948e-07" ixy="0" ixz="0" iyy="1.3948e-07" iyz="0" izz="1.3948e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.010030" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008351" length="0.020061"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010030" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008351" length="0.020061"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010030"/><mass value="0.01000"/><inertia ixx="1.6097e-06" ixy="0" ixz="0" iyy="1.6097e-06" iyz="0" izz="1.6097e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.009989" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007683" length="0.019978"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.009989" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007683" length="0.019978"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.009989"/><mass value="0.01000"/><inertia ixx="1.5964e-06" ixy="0" ixz="0" iyy="1.5964e-06" iyz="0" izz="1.5964e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009099" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007015" length="0.018198"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009099" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007015" length="0.018198"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009099"/><mass value="0.01000"/><inertia ixx="1.3247e-06" ixy="0" ixz="0" iyy="1.3247e-06" iyz="0" izz="1.3247e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.002765 0.005220 -0.001113" rpy="1.946395 -1.041910 2.326344"/><geometry><box size="0.012694 0.012694 0.012021"/></geometry></visual>
    <collision><origin xyz="0.002765 0.005220 -0.001113" rpy="1.946395 -1.041910 2.326344"/><geometry><box size="0.012694 0.012694 0.012021"/></geometry></collision>
    <inertial><origin xyz="0.002765 0.005220 -0.001113"/><mass value="0.01000"/><inertia ixx="1.6113e-07" ixy="0" ixz="0" iyy="1.6113e-07" iyz="0" izz="1.6113e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008351"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008351"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3948e-07" ixy="0" ixz="0" iyy="1.3948e-07" iyz="0" izz="1.3948e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.020783" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008351" length="0.041566"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020783" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008351" length="0.041566"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020783"/><mass value="0.01000"/><inertia ixx="6.9108e-06" ixy="0" ixz="0" iyy="6.9108e-06" iyz="0" izz="6.9108e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012554" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012554"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012554" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012554"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012554"/><mass value="0.01000"/><inertia ixx="6.3037e-07" ixy="0" ixz="0" iyy="6.3037e-07" iyz="0" izz="6.3037e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008351"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008351"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3948e-07" ixy="0" ixz="0" iyy="1.3948e-07" iyz="0" izz="1.3948e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000199 -0.013074 0.019335" rpy="0.429927 -0.424347 0.746855"/><geometry><cylinder radius="0.008351" length="0.046682"/></geometry></visual>
    <collision><origin xyz="0.000199 -0.013074 0.019335" rpy="0.429927 -0.424347 0.746855"/><geometry><cylinder radius="0.008351" length="0.046682"/></geometry></collision>
    <inertial><origin xyz="0.000199 -0.013074 0.019335"/><mass value="0.01000"/><inertia ixx="8.7170e-06" ixy="0" ixz="0" iyy="8.7170e-06" iyz="0" izz="8.7170e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.014204" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.014204"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014204" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.014204"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014204"/><mass value="0.01000"/><inertia ixx="8.0697e-07" ixy="0" ixz="0" iyy="8.0697e-07" iyz="0" izz="8.0697e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.016793 -0.024489 0.064899" rpy="0.207177 -0.128633 2.479307"/>
    <axis xyz="-0.030729 0.254596 0.966559"/>
    <limit lower="-0.32941" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.108028 0.236233 1.256989"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17738" upper="0.86688" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.020061" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.71299" upper="0.10525" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.019978" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05564" upper="0.62267" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.018198" rpy="1.780791 -0.477984 1.971047"/>
    <axis xyz="-0.345979 0.367276 0.863369"/>
    <limit lower="0.08343" upper="0.65215" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.69100" offset="0.17188"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.006893 0.028882 0.064899" rpy="-0.281928 -0.000000 -0.234286"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.32941" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17738" upper="0.86688" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.041566" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07638" upper="1.18585" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.025107" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.029622 -0.002050 0.064899" rpy="-0.155352 -0.000000 1.639896"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.32941" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.594541 -0.008509 -0.838245"/>
    <axis xyz="0.668744 0.619083 0.411725"/>
    <limit lower="-0.17738" upper="0.86688" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000397 -0.026147 0.038671" rpy="0.429927 -0.424347 0.746855"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04200" upper="1.59067" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.028407" rpy="-2.278944 -0.452334 -1.161904"/>
  </joint>
</robot>
