<?xml version="1.0"?>
<robot name="proc_opposed_9000263">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.012033 0.014394 -0.002069" rpy="-1.684328 -0.255447 -0.667489"/><geometry><box size="0.051070 0.090320 0.037749"/></geometry></visual>
    <collision><origin xyz="0.012033 0.014394 -0.002069" rpy="-1.684328 -0.255447 -0.667489"/><geometry><box size="0.051070 0.090320 0.037749"/></geometry></collision>
    <inertial><origin xyz="0.012033 0.014394 -0.002069"/><mass value="0.30000"/><inertia ixx="2.4473e-04" ixy="0" ixz="0" iyy="2.4473e-04" iyz="0" izz="2.4473e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.014122 -0.003253 0.019525" rpy="0.496253 0.419911 0.699024"/><geometry><cylinder radius="0.009252" length="0.048631"/></geometry></visual>
    <collision><origin xyz="0.014122 -0.003253 0.019525" rpy="0.496253 0.419911 0.699024"/><geometry><cylinder radius="0.009252" length="0.048631"/></geometry></collision>
    <inertial><origin xyz="0.014122 -0.003253 0.019525"/><mass value="0.01000"/><inertia ixx="9.4599e-06" ixy="0" ixz="0" iyy="9.4599e-06" iyz="0" izz="9.4599e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.007088" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008512" length="0.014177"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007088" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008512" length="0.014177"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007088"/><mass value="0.01000"/><inertia ixx="8.0393e-07" ixy="0" ixz="0" iyy="8.0393e-07" iyz="0" izz="8.0393e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.006964" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007772" length="0.013928"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006964" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007772" length="0.013928"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006964"/><mass value="0.01000"/><inertia ixx="7.7594e-07" ixy="0" ixz="0" iyy="7.7594e-07" iyz="0" izz="7.7594e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019080" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018504 0.018504 0.038160"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019080" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018504 0.018504 0.038160"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019080"/><mass value="0.01000"/><inertia ixx="1.4562e-06" ixy="0" ixz="0" iyy="1.4562e-06" iyz="0" izz="1.4562e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.004775 0.007301 -0.004856" rpy="-2.103974 0.294383 0.409563"/><geometry><box size="0.017024 0.017024 0.019969"/></geometry></visual>
    <collision><origin xyz="-0.004775 0.007301 -0.004856" rpy="-2.103974 0.294383 0.409563"/><geometry><box size="0.017024 0.017024 0.019969"/></geometry></collision>
    <inertial><origin xyz="-0.004775 0.007301 -0.004856"/><mass value="0.01000"/><inertia ixx="3.9875e-07" ixy="0" ixz="0" iyy="3.9875e-07" iyz="0" izz="3.9875e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.008763" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015543 0.015543 0.017526"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008763" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015543 0.015543 0.017526"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008763"/><mass value="0.01000"/><inertia ixx="3.0716e-07" ixy="0" ixz="0" iyy="3.0716e-07" iyz="0" izz="3.0716e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.006521" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014063 0.014063 0.013042"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006521" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014063 0.014063 0.013042"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006521"/><mass value="0.01000"/><inertia ixx="1.9777e-07" ixy="0" ixz="0" iyy="1.9777e-07" iyz="0" izz="1.9777e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.016207" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018504 0.018504 0.032414"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016207" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018504 0.018504 0.032414"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016207"/><mass value="0.01000"/><inertia ixx="1.0507e-06" ixy="0" ixz="0" iyy="1.0507e-06" iyz="0" izz="1.0507e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.014551" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017024 0.017024 0.029103"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014551" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017024 0.017024 0.029103"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014551"/><mass value="0.01000"/><inertia ixx="8.4697e-07" ixy="0" ixz="0" iyy="8.4697e-07" iyz="0" izz="8.4697e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.009655" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007772" length="0.019311"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009655" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007772" length="0.019311"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009655"/><mass value="0.01000"/><inertia ixx="1.4916e-06" ixy="0" ixz="0" iyy="1.4916e-06" iyz="0" izz="1.4916e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.080255 -0.045017 -0.087061" rpy="2.650869 -0.678802 2.536192"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.161494 -1.291760 2.050206"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.025958 0.036927 -0.039149" rpy="-2.514159 -0.391120 0.164058"/>
    <axis xyz="-0.698970 -0.587569 0.407680"/>
    <limit lower="-0.89277" upper="0.15099" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.028245 -0.006506 0.039050" rpy="0.496253 0.419911 0.699024"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09570" upper="0.77485" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.014177" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.59846" upper="0.00154" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.013928" rpy="-1.948026 -0.152029 2.169226"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.044626 0.022214 -0.032941" rpy="-1.715841 -0.255447 -0.667489"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.51854" upper="0.37473" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.038160" rpy="2.157767 0.498620 -0.030533"/>
    <axis xyz="0.877834 0.381078 -0.290150"/>
    <limit lower="0.07448" upper="0.67448" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.009549 0.014602 -0.009713" rpy="-2.103974 0.294383 0.409563"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.70637" upper="0.17999" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.017526" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50864" upper="0.12868" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.013042" rpy="-0.617681 1.171746 -2.507472"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.027185 0.045166 0.025303" rpy="1.551732 0.255447 2.474104"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49689" upper="0.68980" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.032414" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80976" upper="0.16383" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.029103" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02793" upper="0.72477" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.019311" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
