<?xml version="1.0"?>
<robot name="proc_circle_9000089">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.021093 0.001737 0.009796" rpy="1.136625 0.054470 -1.678197"/><geometry><cylinder radius="0.054165" length="0.046643"/></geometry></visual>
    <collision><origin xyz="-0.021093 0.001737 0.009796" rpy="1.136625 0.054470 -1.678197"/><geometry><cylinder radius="0.054165" length="0.046643"/></geometry></collision>
    <inertial><origin xyz="-0.021093 0.001737 0.009796"/><mass value="0.30000"/><inertia ixx="3.5206e-04" ixy="0" ixz="0" iyy="3.5206e-04" iyz="0" izz="3.5206e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017099" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017629 0.017629 0.034197"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017099" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017629 0.017629 0.034197"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017099"/><mass value="0.01000"/><inertia ixx="1.1695e-06" ixy="0" ixz="0" iyy="1.1695e-06" iyz="0" izz="1.1695e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.012127 0.002501 0.004876" rpy="1.189504 -0.175596 1.844120"/><geometry><box size="0.016219 0.016219 0.026615"/></geometry></visual>
    <collision><origin xyz="0.012127 0.002501 0.004876" rpy="1.189504 -0.175596 1.844120"/><geometry><box size="0.016219 0.016219 0.026615"/></geometry></collision>
    <inertial><origin xyz="0.012127 0.002501 0.004876"/><mass value="0.01000"/><inertia ixx="7.0838e-07" ixy="0" ixz="0" iyy="7.0838e-07" iyz="0" izz="7.0838e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.012925" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007404" length="0.025850"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012925" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007404" length="0.025850"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012925"/><mass value="0.01000"/><inertia ixx="2.6728e-06" ixy="0" ixz="0" iyy="2.6728e-06" iyz="0" izz="2.6728e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000273 -0.000353 0.005634" rpy="-0.067571 -0.040995 -3.027342"/><geometry><sphere radius="0.006699"/></geometry></visual>
    <collision><origin xyz="0.000273 -0.000353 0.005634" rpy="-0.067571 -0.040995 -3.027342"/><geometry><sphere radius="0.006699"/></geometry></collision>
    <inertial><origin xyz="0.000273 -0.000353 0.005634"/><mass value="0.01000"/><inertia ixx="1.7951e-07" ixy="0" ixz="0" iyy="1.7951e-07" iyz="0" izz="1.7951e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019432" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017629 0.017629 0.038864"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019432" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017629 0.017629 0.038864"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019432"/><mass value="0.01000"/><inertia ixx="1.5104e-06" ixy="0" ixz="0" iyy="1.5104e-06" iyz="0" izz="1.5104e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.009953" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016219 0.016219 0.019907"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009953" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016219 0.016219 0.019907"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009953"/><mass value="0.01000"/><inertia ixx="3.9628e-07" ixy="0" ixz="0" iyy="3.9628e-07" iyz="0" izz="3.9628e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.005813" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007404" length="0.011625"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.005813" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007404" length="0.011625"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.005813"/><mass value="0.01000"/><inertia ixx="5.4059e-07" ixy="0" ixz="0" iyy="5.4059e-07" iyz="0" izz="5.4059e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.012341 -0.013424 0.075538" rpy="0.791374 -0.002647 -2.845571"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.012695 1.133438 2.917311"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.063620 0.027854 -0.005139" rpy="-1.093731 -0.546613 1.203154"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.15256" upper="0.81712" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.034197" rpy="0.473976 -1.146375 -2.272378"/>
    <axis xyz="0.265783 -0.948072 -0.174695"/>
    <limit lower="-0.74001" upper="0.06958" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.024254 0.005002 0.009752" rpy="1.189504 -0.175596 1.844120"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85281" upper="0.08238" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 -0.000000 0.025850" rpy="-0.062532 -0.048340 3.030240"/>
    <axis xyz="-0.992646 -0.113907 0.040984"/>
    <limit lower="-0.19619" upper="0.81112" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-0.97018" offset="-0.06626"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.038430 -0.013623 0.056456" rpy="0.955810 0.396141 -1.847773"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29312" upper="1.01181" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.038864" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87427" upper="0.04159" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.019907" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80245" upper="0.06488" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.011625" rpy="0.042079 0.310362 -3.103902"/>
  </joint>
</robot>
