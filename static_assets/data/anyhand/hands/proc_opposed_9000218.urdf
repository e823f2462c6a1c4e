<?xml version="1.0"?>
<robot name="proc_opposed_9000218">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.013357" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.084288 0.094706 0.026714"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013357" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.084288 0.094706 0.026714"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013357"/><mass value="0.30000"/><inertia ixx="2.6908e-04" ixy="0" ixz="0" iyy="2.6908e-04" iyz="0" izz="2.6908e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.001598 -0.001286 0.003434" rpy="0.166360 -0.514483 0.348986"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.001598 -0.001286 0.003434" rpy="0.166360 -0.514483 0.348986"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.001598 -0.001286 0.003434"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010639"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010639"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2636e-07" ixy="0" ixz="0" iyy="2.2636e-07" iyz="0" izz="2.2636e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.026110" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021277 0.021277 0.052220"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.026110" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021277 0.021277 0.052220"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.026110"/><mass value="0.01000"/><inertia ixx="2.7270e-06" ixy="0" ixz="0" iyy="2.7270e-06" iyz="0" izz="2.7270e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.002119 -0.012881 -0.006356" rpy="2.105871 -0.538455 -0.458135"/><geometry><box size="0.019575 0.019575 0.029038"/></geometry></visual>
    <collision><origin xyz="-0.002119 -0.012881 -0.006356" rpy="2.105871 -0.538455 -0.458135"/><geometry><box size="0.019575 0.019575 0.029038"/></geometry></collision>
    <inertial><origin xyz="-0.002119 -0.012881 -0.006356"/><mass value="0.01000"/><inertia ixx="8.4319e-07" ixy="0" ixz="0" iyy="8.4319e-07" iyz="0" izz="8.4319e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010639"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010639"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2636e-07" ixy="0" ixz="0" iyy="2.2636e-07" iyz="0" izz="2.2636e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.020976 -0.002680 0.035025" rpy="0.524840 0.146963 1.196018"/><geometry><box size="0.021277 0.021277 0.081827"/></geometry></visual>
    <collision><origin xyz="0.020976 -0.002680 0.035025" rpy="0.524840 0.146963 1.196018"/><geometry><box size="0.021277 0.021277 0.081827"/></geometry></collision>
    <inertial><origin xyz="0.020976 -0.002680 0.035025"/><mass value="0.01000"/><inertia ixx="6.6956e-06" ixy="0" ixz="0" iyy="6.6956e-06" iyz="0" izz="6.6956e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010639"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010639"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2636e-07" ixy="0" ixz="0" iyy="2.2636e-07" iyz="0" izz="2.2636e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.020131" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021277 0.021277 0.040263"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.020131" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021277 0.021277 0.040263"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.020131"/><mass value="0.01000"/><inertia ixx="1.6211e-06" ixy="0" ixz="0" iyy="1.6211e-06" iyz="0" izz="1.6211e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.019333" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.019333"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019333" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.019333"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019333"/><mass value="0.01000"/><inertia ixx="1.4951e-06" ixy="0" ixz="0" iyy="1.4951e-06" iyz="0" izz="1.4951e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.004521" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009043"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004521" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009043"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004521"/><mass value="0.00400"/><inertia ixx="1.3084e-07" ixy="0" ixz="0" iyy="1.3084e-07" iyz="0" izz="1.3084e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010639"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010639"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2636e-07" ixy="0" ixz="0" iyy="2.2636e-07" iyz="0" izz="2.2636e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.013050 -0.008724 0.008220" rpy="0.077706 -1.086802 0.501540"/><geometry><box size="0.021277 0.021277 0.035439"/></geometry></visual>
    <collision><origin xyz="-0.013050 -0.008724 0.008220" rpy="0.077706 -1.086802 0.501540"/><geometry><box size="0.021277 0.021277 0.035439"/></geometry></collision>
    <inertial><origin xyz="-0.013050 -0.008724 0.008220"/><mass value="0.01000"/><inertia ixx="1.2559e-06" ixy="0" ixz="0" iyy="1.2559e-06" iyz="0" izz="1.2559e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.010217" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009788" length="0.020435"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010217" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009788" length="0.020435"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010217"/><mass value="0.01000"/><inertia ixx="1.6703e-06" ixy="0" ixz="0" iyy="1.6703e-06" iyz="0" izz="1.6703e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.009915" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017873 0.017873 0.019829"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009915" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017873 0.017873 0.019829"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009915"/><mass value="0.01000"/><inertia ixx="3.9320e-07" ixy="0" ixz="0" iyy="3.9320e-07" iyz="0" izz="3.9320e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.007438 -0.004196 -0.004804" rpy="-2.084574 0.068331 -2.122874"/><geometry><box size="0.016171 0.016171 0.019597"/></geometry></visual>
    <collision><origin xyz="0.007438 -0.004196 -0.004804" rpy="-2.084574 0.068331 -2.122874"/><geometry><box size="0.016171 0.016171 0.019597"/></geometry></collision>
    <inertial><origin xyz="0.007438 -0.004196 -0.004804"/><mass value="0.01000"/><inertia ixx="3.8405e-07" ixy="0" ixz="0" iyy="3.8405e-07" iyz="0" izz="3.8405e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.783223 -0.410877 -1.102501"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.027505 0.032714 0.039353" rpy="-0.066769 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.38482" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.41172" upper="1.07831" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.052220" rpy="-2.029172 0.146462 -0.678834"/>
    <axis xyz="0.769973 -0.379695 0.512810"/>
    <limit lower="-0.03702" upper="1.31238" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.027505 0.032714 0.039353" rpy="-0.023364 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.39254" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.076361 -0.538308 -1.135402"/>
    <axis xyz="0.362120 0.920557 -0.146434"/>
    <limit lower="-0.30072" upper="1.50113" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.041951 -0.005359 0.070050" rpy="-1.504515 1.201222 -1.969463"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.027505 -0.032714 0.039353" rpy="-0.245292 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.25326" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23191" upper="0.30252" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.040263" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11595" upper="1.14000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.038666" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.027505 -0.032714 0.039353" rpy="-0.128296 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.29083" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.815115 0.827835 -0.923357"/>
    <axis xyz="0.408011 0.223714 0.885143"/>
    <limit lower="-0.38360" upper="0.68275" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.026100 -0.017448 0.016441" rpy="0.077706 -1.086802 0.501540"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76038" upper="-0.02739" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.020435" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08479" upper="0.60410" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.019829" rpy="-2.423754 -0.861945 -2.504426"/>
    <axis xyz="0.523233 0.849450 0.068278"/>
    <limit lower="-0.82773" upper="0.13102" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="-1.24657" offset="-0.02467"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.014876 -0.008391 -0.009609" rpy="-2.084574 0.068331 -2.122874"/>
  </joint>
</robot>
