<?xml version="1.0"?>
<robot name="proc_circle_9000510">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.053198" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013797" length="0.106395"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.053198" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013797" length="0.106395"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.053198"/><mass value="0.50000"/><inertia ixx="2.2640e-03" ixy="0" ixz="0" iyy="2.2640e-03" iyz="0" izz="2.2640e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.018582 -0.008104 0.011497" rpy="-0.610514 -0.924692 1.130827"/><geometry><cylinder radius="0.053632" length="0.046611"/></geometry></visual>
    <collision><origin xyz="-0.018582 -0.008104 0.011497" rpy="-0.610514 -0.924692 1.130827"/><geometry><cylinder radius="0.053632" length="0.046611"/></geometry></collision>
    <inertial><origin xyz="-0.018582 -0.008104 0.011497"/><mass value="0.30000"/><inertia ixx="3.4516e-04" ixy="0" ixz="0" iyy="3.4516e-04" iyz="0" izz="3.4516e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.022287 1.119630 -1.566460"/><geometry><sphere radius="0.009944"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.022287 1.119630 -1.566460"/><geometry><sphere radius="0.009944"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9776e-07" ixy="0" ixz="0" iyy="1.9776e-07" iyz="0" izz="1.9776e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.020810" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009944" length="0.041620"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.020810" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009944" length="0.041620"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.020810"/><mass value="0.01000"/><inertia ixx="6.9289e-06" ixy="0" ixz="0" iyy="6.9289e-06" iyz="0" izz="6.9289e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.013038" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009148" length="0.026075"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013038" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009148" length="0.026075"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013038"/><mass value="0.01000"/><inertia ixx="2.7197e-06" ixy="0" ixz="0" iyy="2.7197e-06" iyz="0" izz="2.7197e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.011681" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.016706 0.016706 0.023362"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011681" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.016706 0.016706 0.023362"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011681"/><mass value="0.01000"/><inertia ixx="5.4581e-07" ixy="0" ixz="0" iyy="5.4581e-07" iyz="0" izz="5.4581e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.002927" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007557" length="0.005855"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002927" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007557" length="0.005855"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002927"/><mass value="0.01000"/><inertia ixx="2.2845e-07" ixy="0" ixz="0" iyy="2.2845e-07" iyz="0" izz="2.2845e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009944"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009944"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9776e-07" ixy="0" ixz="0" iyy="1.9776e-07" iyz="0" izz="1.9776e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.012732 0.007354 -0.008675" rpy="-2.601721 -0.936798 1.978268"/><geometry><box size="0.019888 0.019888 0.034144"/></geometry></visual>
    <collision><origin xyz="-0.012732 0.007354 -0.008675" rpy="-2.601721 -0.936798 1.978268"/><geometry><box size="0.019888 0.019888 0.034144"/></geometry></collision>
    <inertial><origin xyz="-0.012732 0.007354 -0.008675"/><mass value="0.01000"/><inertia ixx="1.1658e-06" ixy="0" ixz="0" iyy="1.1658e-06" iyz="0" izz="1.1658e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015503" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.015503"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015503" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.015503"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015503"/><mass value="0.01000"/><inertia ixx="9.6138e-07" ixy="0" ixz="0" iyy="9.6138e-07" iyz="0" izz="9.6138e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="2.527601 -0.922847 -0.438822"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.068414 -0.012945 -0.001002" rpy="-1.688750 -0.849293 -2.502513"/>
    <axis xyz="-0.898087 -0.396548 0.190237"/>
    <limit lower="0.00000" upper="0.45700" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.022287 1.119630 -1.566460"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15825" upper="0.62577" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.041620" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.76392" upper="-0.09595" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.026075" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.58792" upper="0.07785" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 -0.000000 0.023362" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.76493" upper="-0.04187" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.024556 -0.030089 0.057799" rpy="0.777360 0.422446 -1.417321"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.45700" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="2.438366 0.841747 1.930923"/>
    <axis xyz="-0.234750 0.543871 0.805665"/>
    <limit lower="-0.26667" upper="1.09364" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.025465 0.014709 -0.017349" rpy="-2.601721 -0.936798 1.978268"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.36959" upper="0.47585" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.28312" offset="0.08368"/>
  </joint>
</robot>
