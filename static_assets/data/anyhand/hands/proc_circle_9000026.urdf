<?xml version="1.0"?>
<robot name="proc_circle_9000026">
  <link name="post">
    <visual><origin xyz="-0.001957 0.040595 -0.002544" rpy="-1.643412 -0.533182 0.085124"/><geometry><cylinder radius="0.021333" length="0.081443"/></geometry></visual>
    <collision><origin xyz="-0.001957 0.040595 -0.002544" rpy="-1.643412 -0.533182 0.085124"/><geometry><cylinder radius="0.021333" length="0.081443"/></geometry></collision>
    <inertial><origin xyz="-0.001957 0.040595 -0.002544"/><mass value="0.50000"/><inertia ixx="1.3266e-03" ixy="0" ixz="0" iyy="1.3266e-03" iyz="0" izz="1.3266e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.019626" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.096579 0.096579 0.039252"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019626" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.096579 0.096579 0.039252"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019626"/><mass value="0.30000"/><inertia ixx="2.7983e-04" ixy="0" ixz="0" iyy="2.7983e-04" iyz="0" izz="2.7983e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.026861" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017822 0.017822 0.053722"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026861" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017822 0.017822 0.053722"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026861"/><mass value="0.01000"/><inertia ixx="2.8860e-06" ixy="0" ixz="0" iyy="2.8860e-06" iyz="0" izz="2.8860e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.017714" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008198" length="0.035427"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.017714" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008198" length="0.035427"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.017714"/><mass value="0.01000"/><inertia ixx="5.0204e-06" ixy="0" ixz="0" iyy="5.0204e-06" iyz="0" izz="5.0204e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003787" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007575"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003787" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007575"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003787"/><mass value="0.00400"/><inertia ixx="9.1797e-08" ixy="0" ixz="0" iyy="9.1797e-08" iyz="0" izz="9.1797e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.020381 0.015873 0.001807" rpy="1.375454 1.203127 2.049897"/><geometry><box size="0.017822 0.017822 0.051792"/></geometry></visual>
    <collision><origin xyz="0.020381 0.015873 0.001807" rpy="1.375454 1.203127 2.049897"/><geometry><box size="0.017822 0.017822 0.051792"/></geometry></collision>
    <inertial><origin xyz="0.020381 0.015873 0.001807"/><mass value="0.01000"/><inertia ixx="2.6824e-06" ixy="0" ixz="0" iyy="2.6824e-06" iyz="0" izz="2.6824e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017760" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008198" length="0.035520"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017760" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008198" length="0.035520"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017760"/><mass value="0.01000"/><inertia ixx="5.0467e-06" ixy="0" ixz="0" iyy="5.0467e-06" iyz="0" izz="5.0467e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000096 -0.001994 0.000125" rpy="-1.448483 -1.033165 3.084564"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.024465 -0.022706 -0.050164" rpy="3.029545 -0.000000 0.822683"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.96759" upper="0.45862" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.053722" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.46119" upper="-0.05373" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.035427" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.024967 0.022153 -0.050164" rpy="-1.577630 1.083377 -0.364142"/>
    <axis xyz="0.165696 -0.318972 0.933168"/>
    <limit lower="-1.54259" upper="0.35544" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.040762 0.031746 0.003613" rpy="1.375454 1.203127 2.049897"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.45919" upper="-0.06143" effort="2" velocity="4"/>
  </joint>
</robot>
