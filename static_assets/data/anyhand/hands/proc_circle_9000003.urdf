<?xml version="1.0"?>
<robot name="proc_circle_9000003">
  <link name="post">
    <visual><origin xyz="0.004044 0.060199 0.014041" rpy="-1.058643 -1.089947 -0.529480"/><geometry><cylinder radius="0.020305" length="0.123894"/></geometry></visual>
    <collision><origin xyz="0.004044 0.060199 0.014041" rpy="-1.058643 -1.089947 -0.529480"/><geometry><cylinder radius="0.020305" length="0.123894"/></geometry></collision>
    <inertial><origin xyz="0.004044 0.060199 0.014041"/><mass value="0.50000"/><inertia ixx="3.0699e-03" ixy="0" ixz="0" iyy="3.0699e-03" iyz="0" izz="3.0699e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012029" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.121159 0.121159 0.024059"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012029" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.121159 0.121159 0.024059"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012029"/><mass value="0.30000"/><inertia ixx="4.4039e-04" ixy="0" ixz="0" iyy="4.4039e-04" iyz="0" izz="4.4039e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.042256" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.016051 0.016051 0.084512"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.042256" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.016051 0.016051 0.084512"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.042256"/><mass value="0.01000"/><inertia ixx="7.1423e-06" ixy="0" ixz="0" iyy="7.1423e-06" iyz="0" izz="7.1423e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.037928" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008026" length="0.075856"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.037928" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008026" length="0.075856"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.037928"/><mass value="0.01000"/><inertia ixx="2.3017e-05" ixy="0" ixz="0" iyy="2.3017e-05" iyz="0" izz="2.3017e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003411" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006822"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003411" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006822"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003411"/><mass value="0.00400"/><inertia ixx="7.4459e-08" ixy="0" ixz="0" iyy="7.4459e-08" iyz="0" izz="7.4459e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.031545" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016051 0.016051 0.063090"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.031545" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016051 0.016051 0.063090"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.031545"/><mass value="0.01000"/><inertia ixx="3.9803e-06" ixy="0" ixz="0" iyy="3.9803e-06" iyz="0" izz="3.9803e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.010528 0.003537 -0.016916" rpy="-2.636131 -0.299777 -0.756515"/><geometry><box size="0.014767 0.014767 0.040473"/></geometry></visual>
    <collision><origin xyz="0.010528 0.003537 -0.016916" rpy="-2.636131 -0.299777 -0.756515"/><geometry><box size="0.014767 0.014767 0.040473"/></geometry></collision>
    <inertial><origin xyz="0.010528 0.003537 -0.016916"/><mass value="0.01000"/><inertia ixx="1.6381e-06" ixy="0" ixz="0" iyy="1.6381e-06" iyz="0" izz="1.6381e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.001123 -0.002830 -0.001538" rpy="2.894085 1.087135 1.670408"/><geometry><sphere radius="0.006822"/></geometry></visual>
    <collision><origin xyz="0.001123 -0.002830 -0.001538" rpy="2.894085 1.087135 1.670408"/><geometry><sphere radius="0.006822"/></geometry></collision>
    <inertial><origin xyz="0.001123 -0.002830 -0.001538"/><mass value="0.00400"/><inertia ixx="7.4459e-08" ixy="0" ixz="0" iyy="7.4459e-08" iyz="0" izz="7.4459e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.026083" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008026" length="0.052166"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.026083" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008026" length="0.052166"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.026083"/><mass value="0.01000"/><inertia ixx="1.0885e-05" ixy="0" ixz="0" iyy="1.0885e-05" iyz="0" izz="1.0885e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.019838" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014767 0.014767 0.039675"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019838" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014767 0.014767 0.039675"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019838"/><mass value="0.01000"/><inertia ixx="1.5741e-06" ixy="0" ixz="0" iyy="1.5741e-06" iyz="0" izz="1.5741e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.004874 -0.002527 0.000894" rpy="-1.392578 -0.434904 1.973358"/><geometry><sphere radius="0.006742"/></geometry></visual>
    <collision><origin xyz="-0.004874 -0.002527 0.000894" rpy="-1.392578 -0.434904 1.973358"/><geometry><sphere radius="0.006742"/></geometry></collision>
    <inertial><origin xyz="-0.004874 -0.002527 0.000894"/><mass value="0.01000"/><inertia ixx="1.8179e-07" ixy="0" ixz="0" iyy="1.8179e-07" iyz="0" izz="1.8179e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.711453 0.964863 2.190289"/>
    <axis xyz="-0.969096 -0.246652 -0.003913"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.160687 -0.199852 2.677375"/>
    <axis xyz="0.303668 -0.270845 0.913471"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.001200 -0.001381 -0.000808" rpy="3.025209 -1.151734 -0.728328"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.045728 -0.008730 0.034084" rpy="-0.200075 0.000000 -1.759442"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.26943" upper="0.34570" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.084512" rpy="-3.075894 -0.816380 -0.197958"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.003552 0.046418 0.034084" rpy="-0.282090 0.000000 0.076369"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24980" upper="1.63230" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.075856" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.046441 -0.003239 0.034084" rpy="-0.278288 -0.000000 1.640436"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.063090" rpy="2.935471 -0.547156 -0.620521"/>
    <axis xyz="0.694800 -0.655780 0.295307"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.021056 0.007074 -0.033833" rpy="1.479559 0.811188 -2.069287"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.007222 -0.045990 0.034084" rpy="-0.015365 -0.000000 2.985825"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85476" upper="0.26163" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.052166" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.09581" upper="0.75704" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 -0.000000 0.039675" rpy="-1.230651 1.067973 -2.399863"/>
    <axis xyz="0.355306 -0.834413 -0.421323"/>
    <limit lower="-0.94920" upper="0.13872" effort="2" velocity="4"/>
  </joint>
</robot>
