<?xml version="1.0"?>
<robot name="proc_circle_9000067">
  <link name="post">
    <visual><origin xyz="-0.008608 -0.036934 -0.019308" rpy="-2.049069 0.168745 2.825764"/><geometry><cylinder radius="0.021397" length="0.085112"/></geometry></visual>
    <collision><origin xyz="-0.008608 -0.036934 -0.019308" rpy="-2.049069 0.168745 2.825764"/><geometry><cylinder radius="0.021397" length="0.085112"/></geometry></collision>
    <inertial><origin xyz="-0.008608 -0.036934 -0.019308"/><mass value="0.50000"/><inertia ixx="1.4488e-03" ixy="0" ixz="0" iyy="1.4488e-03" iyz="0" izz="1.4488e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.025298" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.113636 0.113636 0.050596"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025298" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.113636 0.113636 0.050596"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025298"/><mass value="0.30000"/><inertia ixx="3.8740e-04" ixy="0" ixz="0" iyy="3.8740e-04" iyz="0" izz="3.8740e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.000636 0.000184 -0.003945" rpy="-3.075676 -0.152892 2.451298"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.000636 0.000184 -0.003945" rpy="-3.075676 -0.152892 2.451298"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.000636 0.000184 -0.003945"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.015023" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017916 0.017916 0.030047"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.015023" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017916 0.017916 0.030047"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.015023"/><mass value="0.01000"/><inertia ixx="9.0282e-07" ixy="0" ixz="0" iyy="9.0282e-07" iyz="0" izz="9.0282e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.012223 0.006877 -0.004610" rpy="2.006141 -0.737040 1.780305"/><geometry><cylinder radius="0.008241" length="0.029525"/></geometry></visual>
    <collision><origin xyz="0.012223 0.006877 -0.004610" rpy="2.006141 -0.737040 1.780305"/><geometry><cylinder radius="0.008241" length="0.029525"/></geometry></collision>
    <inertial><origin xyz="0.012223 0.006877 -0.004610"/><mass value="0.01000"/><inertia ixx="3.4869e-06" ixy="0" ixz="0" iyy="3.4869e-06" iyz="0" izz="3.4869e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.011490" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015049 0.015049 0.022981"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011490" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015049 0.015049 0.022981"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011490"/><mass value="0.01000"/><inertia ixx="5.2812e-07" ixy="0" ixz="0" iyy="5.2812e-07" iyz="0" izz="5.2812e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.010738" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006808" length="0.021476"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010738" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006808" length="0.021476"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010738"/><mass value="0.01000"/><inertia ixx="1.8448e-06" ixy="0" ixz="0" iyy="1.8448e-06" iyz="0" izz="1.8448e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.023363" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017916 0.017916 0.046726"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023363" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017916 0.017916 0.046726"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023363"/><mass value="0.01000"/><inertia ixx="2.1833e-06" ixy="0" ixz="0" iyy="2.1833e-06" iyz="0" izz="2.1833e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.019450" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016482 0.016482 0.038901"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019450" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016482 0.016482 0.038901"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019450"/><mass value="0.01000"/><inertia ixx="1.5133e-06" ixy="0" ixz="0" iyy="1.5133e-06" iyz="0" izz="1.5133e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011600" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015049 0.015049 0.023201"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011600" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015049 0.015049 0.023201"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011600"/><mass value="0.01000"/><inertia ixx="5.3827e-07" ixy="0" ixz="0" iyy="5.3827e-07" iyz="0" izz="5.3827e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003807" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007614"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003807" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007614"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003807"/><mass value="0.00400"/><inertia ixx="9.2761e-08" ixy="0" ixz="0" iyy="9.2761e-08" iyz="0" izz="9.2761e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000405 0.001736 0.000907" rpy="0.354521 -1.065810 -2.199914"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.046589 -0.159797 2.259771"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.036966 0.019643 0.061553" rpy="-0.175196 -0.000000 1.082360"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91907" upper="0.48696" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.030047" rpy="2.161354 -0.975439 1.848976"/>
    <axis xyz="0.154000 -0.724270 -0.672099"/>
    <limit lower="-1.53748" upper="0.32550" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.25387" offset="-0.33508"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.024445 0.013753 -0.009220" rpy="2.006141 -0.737040 1.780305"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49655" upper="1.28931" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.19902" offset="0.13733"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 -0.000000 0.022981" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.51247" upper="0.88252" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.92102" offset="-0.01397"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.039140 -0.014844 0.061553" rpy="-0.240289 -0.000000 -1.933297"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.45636" upper="0.88024" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.046726" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.07182" upper="1.14271" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.038901" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.20469" upper="1.47295" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="0.96190" offset="0.32377"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="-0.000000 -0.000000 0.023201" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
