<?xml version="1.0"?>
<robot name="proc_opposed_9000459">
  <link name="post">
    <visual><origin xyz="-0.019660 0.031732 -0.022249" rpy="-2.314059 0.712699 0.013535"/><geometry><cylinder radius="0.023993" length="0.086913"/></geometry></visual>
    <collision><origin xyz="-0.019660 0.031732 -0.022249" rpy="-2.314059 0.712699 0.013535"/><geometry><cylinder radius="0.023993" length="0.086913"/></geometry></collision>
    <inertial><origin xyz="-0.019660 0.031732 -0.022249"/><mass value="0.50000"/><inertia ixx="1.5108e-03" ixy="0" ixz="0" iyy="1.5108e-03" iyz="0" izz="1.5108e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.016741" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.041013 0.084763 0.033482"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016741" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.041013 0.084763 0.033482"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016741"/><mass value="0.30000"/><inertia ixx="2.1554e-04" ixy="0" ixz="0" iyy="2.1554e-04" iyz="0" izz="2.1554e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.001174 -0.036039 -0.001410" rpy="-1.717230 1.299666 2.967872"/><geometry><cylinder radius="0.010757" length="0.072170"/></geometry></visual>
    <collision><origin xyz="-0.001174 -0.036039 -0.001410" rpy="-1.717230 1.299666 2.967872"/><geometry><cylinder radius="0.010757" length="0.072170"/></geometry></collision>
    <inertial><origin xyz="-0.001174 -0.036039 -0.001410"/><mass value="0.01000"/><inertia ixx="2.0834e-05" ixy="0" ixz="0" iyy="2.0834e-05" iyz="0" izz="2.0834e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004572" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009143"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004572" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009143"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004572"/><mass value="0.00400"/><inertia ixx="1.3376e-07" ixy="0" ixz="0" iyy="1.3376e-07" iyz="0" izz="1.3376e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.040974" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021513 0.021513 0.081947"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.040974" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021513 0.021513 0.081947"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.040974"/><mass value="0.01000"/><inertia ixx="6.7154e-06" ixy="0" ixz="0" iyy="6.7154e-06" iyz="0" izz="6.7154e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.025739 0.012163 0.030739" rpy="-0.151861 0.734403 2.475637"/><geometry><cylinder radius="0.010757" length="0.083794"/></geometry></visual>
    <collision><origin xyz="-0.025739 0.012163 0.030739" rpy="-0.151861 0.734403 2.475637"/><geometry><cylinder radius="0.010757" length="0.083794"/></geometry></collision>
    <inertial><origin xyz="-0.025739 0.012163 0.030739"/><mass value="0.01000"/><inertia ixx="2.8086e-05" ixy="0" ixz="0" iyy="2.8086e-05" iyz="0" izz="2.8086e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.021350" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010757" length="0.042701"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021350" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010757" length="0.042701"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021350"/><mass value="0.01000"/><inertia ixx="7.2934e-06" ixy="0" ixz="0" iyy="7.2934e-06" iyz="0" izz="7.2934e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.010112 0.010283 -0.002386" rpy="1.748132 -0.389158 2.296700"/><geometry><box size="0.019792 0.019792 0.029235"/></geometry></visual>
    <collision><origin xyz="0.010112 0.010283 -0.002386" rpy="1.748132 -0.389158 2.296700"/><geometry><box size="0.019792 0.019792 0.029235"/></geometry></collision>
    <inertial><origin xyz="0.010112 0.010283 -0.002386"/><mass value="0.01000"/><inertia ixx="8.5468e-07" ixy="0" ixz="0" iyy="8.5468e-07" iyz="0" izz="8.5468e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 -0.000000 0.012863" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009036" length="0.025725"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012863" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009036" length="0.025725"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012863"/><mass value="0.01000"/><inertia ixx="2.6471e-06" ixy="0" ixz="0" iyy="2.6471e-06" iyz="0" izz="2.6471e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.003389 0.002790 0.003546" rpy="0.076036 -0.888965 -0.786457"/><geometry><box size="0.016350 0.016350 0.011286"/></geometry></visual>
    <collision><origin xyz="-0.003389 0.002790 0.003546" rpy="0.076036 -0.888965 -0.786457"/><geometry><box size="0.016350 0.016350 0.011286"/></geometry></collision>
    <inertial><origin xyz="-0.003389 0.002790 0.003546"/><mass value="0.01000"/><inertia ixx="2.6733e-07" ixy="0" ixz="0" iyy="2.6733e-07" iyz="0" izz="2.6733e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.027731 -0.000977 -0.018335" rpy="-2.192905 0.330115 -1.834404"/><geometry><cylinder radius="0.010757" length="0.066517"/></geometry></visual>
    <collision><origin xyz="0.027731 -0.000977 -0.018335" rpy="-2.192905 0.330115 -1.834404"/><geometry><cylinder radius="0.010757" length="0.066517"/></geometry></collision>
    <inertial><origin xyz="0.027731 -0.000977 -0.018335"/><mass value="0.01000"/><inertia ixx="1.7698e-05" ixy="0" ixz="0" iyy="1.7698e-05" iyz="0" izz="1.7698e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.015314 -0.004425 -0.006828" rpy="-2.000271 0.331396 -2.000009"/><geometry><cylinder radius="0.009896" length="0.034681"/></geometry></visual>
    <collision><origin xyz="0.015314 -0.004425 -0.006828" rpy="-2.000271 0.331396 -2.000009"/><geometry><cylinder radius="0.009896" length="0.034681"/></geometry></collision>
    <inertial><origin xyz="0.015314 -0.004425 -0.006828"/><mass value="0.01000"/><inertia ixx="4.8112e-06" ixy="0" ixz="0" iyy="4.8112e-06" iyz="0" izz="4.8112e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000905 -0.001460 0.001024" rpy="0.906508 -0.590839 0.965969"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.005750 0.027625 0.046239" rpy="-1.563071 0.200949 1.843365"/>
    <axis xyz="-0.263789 0.046292 -0.963469"/>
    <limit lower="-0.37367" upper="1.18545" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="-0.002348 -0.072077 -0.002820" rpy="-1.717230 1.299666 2.967872"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.027625 0.046239" rpy="-0.156910 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.58175" upper="0.29985" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.081947" rpy="0.280998 0.396399 -2.810418"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.005750 0.027625 0.046239" rpy="0.545854 0.520689 -2.308780"/>
    <axis xyz="0.583636 -0.458558 0.670144"/>
    <limit lower="-1.64844" upper="0.29770" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.051479 0.024326 0.061479" rpy="-0.151861 0.734403 2.475637"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.005750 -0.027625 0.046239" rpy="-0.049648 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18160" upper="0.69808" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.042701" rpy="1.798783 -0.763897 2.587713"/>
    <axis xyz="-0.614178 0.691978 0.379410"/>
    <limit lower="-0.16048" upper="0.53638" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.020223 0.020566 -0.004772" rpy="1.748132 -0.389158 2.296700"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19071" upper="0.59961" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.025725" rpy="0.666568 0.644272 0.980305"/>
    <axis xyz="0.445158 -0.446102 0.776420"/>
    <limit lower="-0.02441" upper="0.97165" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="1.13379" offset="0.24182"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.006779 0.005579 0.007092" rpy="0.076036 -0.888965 -0.786457"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.005750 -0.027625 0.046239" rpy="-2.999434 -1.069931 1.031728"/>
    <axis xyz="-0.246496 -0.913326 -0.324152"/>
    <limit lower="-0.18208" upper="1.25968" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.055462 -0.001954 -0.036670" rpy="0.080542 0.163573 0.234943"/>
    <axis xyz="0.393511 0.859818 0.325364"/>
    <limit lower="-1.32290" upper="0.14574" effort="2" velocity="4"/>
  </joint>
</robot>
