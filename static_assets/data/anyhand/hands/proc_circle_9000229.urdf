<?xml version="1.0"?>
<robot name="proc_circle_9000229">
  <link name="post">
    <visual><origin xyz="0.018654 -0.042368 -0.066133" rpy="2.934764 -0.578884 -0.789816"/><geometry><cylinder radius="0.023760" length="0.161452"/></geometry></visual>
    <collision><origin xyz="0.018654 -0.042368 -0.066133" rpy="2.934764 -0.578884 -0.789816"/><geometry><cylinder radius="0.023760" length="0.161452"/></geometry></collision>
    <inertial><origin xyz="0.018654 -0.042368 -0.066133"/><mass value="0.50000"/><inertia ixx="5.2134e-03" ixy="0" ixz="0" iyy="5.2134e-03" iyz="0" izz="5.2134e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.021608" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.100830 0.100830 0.043216"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021608" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.100830 0.100830 0.043216"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021608"/><mass value="0.30000"/><inertia ixx="3.0500e-04" ixy="0" ixz="0" iyy="3.0500e-04" iyz="0" izz="3.0500e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.050491" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008175" length="0.100982"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.050491" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008175" length="0.100982"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.050491"/><mass value="0.01000"/><inertia ixx="4.0790e-05" ixy="0" ixz="0" iyy="4.0790e-05" iyz="0" izz="4.0790e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.045114" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016350 0.016350 0.090229"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.045114" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016350 0.016350 0.090229"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.045114"/><mass value="0.01000"/><inertia ixx="8.1412e-06" ixy="0" ixz="0" iyy="8.1412e-06" iyz="0" izz="8.1412e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.053246" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008175" length="0.106493"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.053246" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008175" length="0.106493"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.053246"/><mass value="0.01000"/><inertia ixx="4.5363e-05" ixy="0" ixz="0" iyy="4.5363e-05" iyz="0" izz="4.5363e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.648862 -1.061565 1.513970"/>
    <axis xyz="0.204632 0.905577 -0.371559"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.984715 0.598430 -0.728066"/>
    <axis xyz="-0.605204 -0.251709 -0.755228"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.001559 -0.000762 -0.000995" rpy="-2.432822 0.856003 -2.747449"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.000368 -0.036238 0.053391" rpy="-0.290941 -0.000000 3.131437"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.10888" upper="0.47882" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.100982" rpy="1.463107 -0.849915 2.328068"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.034837 0.009988 0.053391" rpy="-0.171262 -0.000000 -1.291575"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40295" upper="1.29967" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.090229" rpy="-2.523455 -0.196081 -1.821058"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.029192 0.021475 0.053391" rpy="-0.287465 -0.000000 0.936550"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27097" upper="0.32543" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.106493" rpy="2.092509 -0.940661 2.604523"/>
  </joint>
</robot>
