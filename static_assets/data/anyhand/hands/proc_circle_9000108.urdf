<?xml version="1.0"?>
<robot name="proc_circle_9000108">
  <link name="post">
    <visual><origin xyz="0.054370 0.000320 0.002841" rpy="0.573280 -1.508641 2.573314"/><geometry><cylinder radius="0.016604" length="0.108891"/></geometry></visual>
    <collision><origin xyz="0.054370 0.000320 0.002841" rpy="0.573280 -1.508641 2.573314"/><geometry><cylinder radius="0.016604" length="0.108891"/></geometry></collision>
    <inertial><origin xyz="0.054370 0.000320 0.002841"/><mass value="0.50000"/><inertia ixx="2.3715e-03" ixy="0" ixz="0" iyy="2.3715e-03" iyz="0" izz="2.3715e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.001821 0.010368 -0.004296" rpy="-2.119462 -0.760570 0.224930"/><geometry><cylinder radius="0.061606" length="0.022740"/></geometry></visual>
    <collision><origin xyz="0.001821 0.010368 -0.004296" rpy="-2.119462 -0.760570 0.224930"/><geometry><cylinder radius="0.061606" length="0.022740"/></geometry></collision>
    <inertial><origin xyz="0.001821 0.010368 -0.004296"/><mass value="0.30000"/><inertia ixx="4.5544e-04" ixy="0" ixz="0" iyy="4.5544e-04" iyz="0" izz="4.5544e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.710372 -0.199648 1.163328"/><geometry><sphere radius="0.009279"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.710372 -0.199648 1.163328"/><geometry><sphere radius="0.009279"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7221e-07" ixy="0" ixz="0" iyy="1.7221e-07" iyz="0" izz="1.7221e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.001964 -0.000013 0.020112" rpy="-0.066660 0.070975 -0.761803"/><geometry><cylinder radius="0.009279" length="0.040415"/></geometry></visual>
    <collision><origin xyz="0.001964 -0.000013 0.020112" rpy="-0.066660 0.070975 -0.761803"/><geometry><cylinder radius="0.009279" length="0.040415"/></geometry></collision>
    <inertial><origin xyz="0.001964 -0.000013 0.020112"/><mass value="0.01000"/><inertia ixx="6.5335e-06" ixy="0" ixz="0" iyy="6.5335e-06" iyz="0" izz="6.5335e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011170" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008537" length="0.022341"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011170" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008537" length="0.022341"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011170"/><mass value="0.01000"/><inertia ixx="1.9964e-06" ixy="0" ixz="0" iyy="1.9964e-06" iyz="0" izz="1.9964e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009279"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009279"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7221e-07" ixy="0" ixz="0" iyy="1.7221e-07" iyz="0" izz="1.7221e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000294 0.016113 -0.006862" rpy="2.073384 0.621050 -2.813801"/><geometry><box size="0.018559 0.018559 0.035032"/></geometry></visual>
    <collision><origin xyz="-0.000294 0.016113 -0.006862" rpy="2.073384 0.621050 -2.813801"/><geometry><box size="0.018559 0.018559 0.035032"/></geometry></collision>
    <inertial><origin xyz="-0.000294 0.016113 -0.006862"/><mass value="0.01000"/><inertia ixx="1.2272e-06" ixy="0" ixz="0" iyy="1.2272e-06" iyz="0" izz="1.2272e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011060" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017074 0.017074 0.022120"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011060" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017074 0.017074 0.022120"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011060"/><mass value="0.01000"/><inertia ixx="4.8931e-07" ixy="0" ixz="0" iyy="4.8931e-07" iyz="0" izz="4.8931e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.003260 0.004369 -0.006115" rpy="3.130604 -0.727996 0.946319"/><geometry><cylinder radius="0.007795" length="0.016385"/></geometry></visual>
    <collision><origin xyz="0.003260 0.004369 -0.006115" rpy="3.130604 -0.727996 0.946319"/><geometry><cylinder radius="0.007795" length="0.016385"/></geometry></collision>
    <inertial><origin xyz="0.003260 0.004369 -0.006115"/><mass value="0.01000"/><inertia ixx="1.0739e-06" ixy="0" ixz="0" iyy="1.0739e-06" iyz="0" izz="1.0739e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.008077" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007052" length="0.016154"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008077" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007052" length="0.016154"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008077"/><mass value="0.01000"/><inertia ixx="1.0438e-06" ixy="0" ixz="0" iyy="1.0438e-06" iyz="0" izz="1.0438e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003944" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007887"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003944" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007887"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003944"/><mass value="0.00400"/><inertia ixx="9.9537e-08" ixy="0" ixz="0" iyy="9.9537e-08" iyz="0" izz="9.9537e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009279"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009279"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7221e-07" ixy="0" ixz="0" iyy="1.7221e-07" iyz="0" izz="1.7221e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.006702 -0.007933 0.020468" rpy="0.004912 -0.469507 2.261451"/><geometry><cylinder radius="0.009279" length="0.045904"/></geometry></visual>
    <collision><origin xyz="0.006702 -0.007933 0.020468" rpy="0.004912 -0.469507 2.261451"/><geometry><cylinder radius="0.009279" length="0.045904"/></geometry></collision>
    <inertial><origin xyz="0.006702 -0.007933 0.020468"/><mass value="0.01000"/><inertia ixx="8.4288e-06" ixy="0" ixz="0" iyy="8.4288e-06" iyz="0" izz="8.4288e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.014120 -0.001081 -0.000733" rpy="1.643431 0.778123 -1.443384"/><geometry><box size="0.017074 0.017074 0.028360"/></geometry></visual>
    <collision><origin xyz="-0.014120 -0.001081 -0.000733" rpy="1.643431 0.778123 -1.443384"/><geometry><box size="0.017074 0.017074 0.028360"/></geometry></collision>
    <inertial><origin xyz="-0.014120 -0.001081 -0.000733"/><mass value="0.01000"/><inertia ixx="8.0430e-07" ixy="0" ixz="0" iyy="8.0430e-07" iyz="0" izz="8.0430e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.003511 0.008390 0.004451" rpy="-1.067004 -0.426133 -0.620359"/><geometry><sphere radius="0.010126"/></geometry></visual>
    <collision><origin xyz="0.003511 0.008390 0.004451" rpy="-1.067004 -0.426133 -0.620359"/><geometry><sphere radius="0.010126"/></geometry></collision>
    <inertial><origin xyz="0.003511 0.008390 0.004451"/><mass value="0.01000"/><inertia ixx="4.1015e-07" ixy="0" ixz="0" iyy="4.1015e-07" iyz="0" izz="4.1015e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.069402 -0.830817 1.867655"/>
    <axis xyz="0.768937 -0.004060 0.639312"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.334752 -0.693603 -0.005280"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.177999 0.160857 -2.344353"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.069404 -0.666337 2.641074"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.036404 -0.028652 -0.034019" rpy="-1.771977 -1.171842 0.889481"/>
    <axis xyz="0.898264 -0.417765 0.136359"/>
    <limit lower="-0.29890" upper="0.29890" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.671937 0.564790 1.164387"/>
    <axis xyz="0.721771 -0.688489 -0.070916"/>
    <limit lower="-0.21700" upper="1.45344" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.003927 -0.000026 0.040224" rpy="-0.066660 0.070975 -0.761803"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03090" upper="1.77489" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.02116" offset="0.24070"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.022341" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.041537 -0.020516 -0.034019" rpy="2.850324 0.000000 -1.112027"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.44488" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="1.973386 0.016772 -2.449754"/>
    <axis xyz="-0.769966 -0.261834 -0.581889"/>
    <limit lower="-0.27495" upper="0.46956" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000588 0.032226 -0.013723" rpy="2.073384 0.621050 -2.813801"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.20717" upper="0.62444" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.98268" offset="0.11302"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.022120" rpy="2.521209 -0.409246 1.074978"/>
    <axis xyz="0.436464 0.605620 0.665375"/>
    <limit lower="-0.04530" upper="0.51758" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.62173" offset="0.17565"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.006520 0.008739 -0.012231" rpy="3.130604 -0.727996 0.946319"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.38239" upper="0.39214" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.90601" offset="0.09303"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.016154" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.000170 0.046327 -0.034019" rpy="2.928897 -0.000000 3.137928"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.43579" upper="0.43579" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.369743 -0.296328 -2.206816"/>
    <axis xyz="-0.568109 0.687419 0.452446"/>
    <limit lower="-0.45475" upper="0.97359" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.013405 -0.015866 0.040937" rpy="-2.316148 1.010261 2.302595"/>
    <axis xyz="0.090502 -0.706459 -0.701944"/>
    <limit lower="-0.10597" upper="0.85074" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.028240 -0.002161 -0.001466" rpy="2.661156 0.129776 -1.844941"/>
    <axis xyz="-0.740904 0.529340 -0.413353"/>
    <limit lower="-0.89965" upper="-0.08294" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.007022 0.016781 0.008902" rpy="0.039792 -0.519766 -0.541261"/>
  </joint>
</robot>
