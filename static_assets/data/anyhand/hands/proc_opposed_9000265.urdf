<?xml version="1.0"?>
<robot name="proc_opposed_9000265">
  <link name="palm">
    <visual><origin xyz="-0.008959 -0.002253 0.008535" rpy="0.031368 -0.824467 0.203635"/><geometry><box size="0.061199 0.101011 0.025155"/></geometry></visual>
    <collision><origin xyz="-0.008959 -0.002253 0.008535" rpy="0.031368 -0.824467 0.203635"/><geometry><box size="0.061199 0.101011 0.025155"/></geometry></collision>
    <inertial><origin xyz="-0.008959 -0.002253 0.008535"/><mass value="0.30000"/><inertia ixx="3.0610e-04" ixy="0" ixz="0" iyy="3.0610e-04" iyz="0" izz="3.0610e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.003217 -0.003849 -0.004882" rpy="-2.345675 -0.078373 -2.368991"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.003217 -0.003849 -0.004882" rpy="-2.345675 -0.078373 -2.368991"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.003217 -0.003849 -0.004882"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3339e-07" ixy="0" ixz="0" iyy="2.3339e-07" iyz="0" izz="2.3339e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017008" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021605 0.021605 0.034017"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017008" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021605 0.021605 0.034017"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017008"/><mass value="0.01000"/><inertia ixx="1.1571e-06" ixy="0" ixz="0" iyy="1.1571e-06" iyz="0" izz="1.1571e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.006593 0.004300 -0.012280" rpy="-2.816879 0.477127 0.054649"/><geometry><box size="0.019877 0.019877 0.029173"/></geometry></visual>
    <collision><origin xyz="-0.006593 0.004300 -0.012280" rpy="-2.816879 0.477127 0.054649"/><geometry><box size="0.019877 0.019877 0.029173"/></geometry></collision>
    <inertial><origin xyz="-0.006593 0.004300 -0.012280"/><mass value="0.01000"/><inertia ixx="8.5104e-07" ixy="0" ixz="0" iyy="8.5104e-07" iyz="0" izz="8.5104e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.008866" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009074" length="0.017732"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008866" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009074" length="0.017732"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008866"/><mass value="0.01000"/><inertia ixx="1.2577e-06" ixy="0" ixz="0" iyy="1.2577e-06" iyz="0" izz="1.2577e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.001513 -0.003624 -0.001068" rpy="2.383381 -1.200981 -0.382013"/><geometry><cylinder radius="0.008210" length="0.008140"/></geometry></visual>
    <collision><origin xyz="0.001513 -0.003624 -0.001068" rpy="2.383381 -1.200981 -0.382013"/><geometry><cylinder radius="0.008210" length="0.008140"/></geometry></collision>
    <inertial><origin xyz="0.001513 -0.003624 -0.001068"/><mass value="0.01000"/><inertia ixx="2.6961e-07" ixy="0" ixz="0" iyy="2.6961e-07" iyz="0" izz="2.6961e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-2.005390 0.850174 -1.803110"/><geometry><sphere radius="0.010802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-2.005390 0.850174 -1.803110"/><geometry><sphere radius="0.010802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.3339e-07" ixy="0" ixz="0" iyy="2.3339e-07" iyz="0" izz="2.3339e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.010644 0.007179 -0.032363" rpy="-2.933584 0.317543 0.001071"/><geometry><cylinder radius="0.010802" length="0.069633"/></geometry></visual>
    <collision><origin xyz="-0.010644 0.007179 -0.032363" rpy="-2.933584 0.317543 0.001071"/><geometry><cylinder radius="0.010802" length="0.069633"/></geometry></collision>
    <inertial><origin xyz="-0.010644 0.007179 -0.032363"/><mass value="0.01000"/><inertia ixx="1.9395e-05" ixy="0" ixz="0" iyy="1.9395e-05" iyz="0" izz="1.9395e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.008917" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009938"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008917" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009938"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008917"/><mass value="0.01000"/><inertia ixx="3.9508e-07" ixy="0" ixz="0" iyy="3.9508e-07" iyz="0" izz="3.9508e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3339e-07" ixy="0" ixz="0" iyy="2.3339e-07" iyz="0" izz="2.3339e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.020232 -0.019408 -0.010261" rpy="2.763068 -1.191907 -1.972514"/><geometry><box size="0.021605 0.021605 0.059708"/></geometry></visual>
    <collision><origin xyz="-0.020232 -0.019408 -0.010261" rpy="2.763068 -1.191907 -1.972514"/><geometry><box size="0.021605 0.021605 0.059708"/></geometry></collision>
    <inertial><origin xyz="-0.020232 -0.019408 -0.010261"/><mass value="0.01000"/><inertia ixx="3.5650e-06" ixy="0" ixz="0" iyy="3.5650e-06" iyz="0" izz="3.5650e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.002268 -0.001183 0.005502" rpy="-0.426214 -0.090743 -2.248439"/><geometry><cylinder radius="0.009938" length="0.012135"/></geometry></visual>
    <collision><origin xyz="0.002268 -0.001183 0.005502" rpy="-0.426214 -0.090743 -2.248439"/><geometry><cylinder radius="0.009938" length="0.012135"/></geometry></collision>
    <inertial><origin xyz="0.002268 -0.001183 0.005502"/><mass value="0.01000"/><inertia ixx="5.8899e-07" ixy="0" ixz="0" iyy="5.8899e-07" iyz="0" izz="5.8899e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3339e-07" ixy="0" ixz="0" iyy="2.3339e-07" iyz="0" izz="2.3339e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.043600" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021605 0.021605 0.087199"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.043600" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021605 0.021605 0.087199"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.043600"/><mass value="0.01000"/><inertia ixx="7.6037e-06" ixy="0" ixz="0" iyy="7.6037e-06" iyz="0" izz="7.6037e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.003616 0.002548 0.001229" rpy="-1.247201 0.570273 1.136176"/><geometry><sphere radius="0.009182"/></geometry></visual>
    <collision><origin xyz="-0.003616 0.002548 0.001229" rpy="-1.247201 0.570273 1.136176"/><geometry><sphere radius="0.009182"/></geometry></collision>
    <inertial><origin xyz="-0.003616 0.002548 0.001229"/><mass value="0.00400"/><inertia ixx="1.3490e-07" ixy="0" ixz="0" iyy="1.3490e-07" iyz="0" izz="1.3490e-07"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010802"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010802"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3339e-07" ixy="0" ixz="0" iyy="2.3339e-07" iyz="0" izz="2.3339e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.023930" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010802" length="0.047860"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023930" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010802" length="0.047860"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023930"/><mass value="0.01000"/><inertia ixx="9.1623e-06" ixy="0" ixz="0" iyy="9.1623e-06" iyz="0" izz="9.1623e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000188 0.013155 -0.005924" rpy="-2.006341 -0.232098 0.120926"/><geometry><cylinder radius="0.009938" length="0.028857"/></geometry></visual>
    <collision><origin xyz="-0.000188 0.013155 -0.005924" rpy="-2.006341 -0.232098 0.120926"/><geometry><cylinder radius="0.009938" length="0.028857"/></geometry></collision>
    <inertial><origin xyz="-0.000188 0.013155 -0.005924"/><mass value="0.01000"/><inertia ixx="3.3309e-06" ixy="0" ixz="0" iyy="3.3309e-06" iyz="0" izz="3.3309e-06"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.002661 -0.002347 0.002914" rpy="-0.786151 -0.454814 -2.706890"/><geometry><sphere radius="0.009182"/></geometry></visual>
    <collision><origin xyz="0.002661 -0.002347 0.002914" rpy="-0.786151 -0.454814 -2.706890"/><geometry><sphere radius="0.009182"/></geometry></collision>
    <inertial><origin xyz="0.002661 -0.002347 0.002914"/><mass value="0.00400"/><inertia ixx="1.3490e-07" ixy="0" ixz="0" iyy="1.3490e-07" iyz="0" izz="1.3490e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.316880 0.021296 -1.344128"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.049043 -0.091450 1.023442"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.000300 0.053014 0.012427" rpy="-0.189049 -0.792788 -0.718407"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.49242" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.22138" upper="0.65683" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.034017" rpy="2.804786 0.469014 -0.106167"/>
    <axis xyz="0.886992 0.048522 -0.459229"/>
    <limit lower="-0.10057" upper="0.65717" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.013186 0.008600 -0.024560" rpy="-2.816879 0.477127 0.054649"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15233" upper="0.53714" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.017732" rpy="-1.857407 -0.380993 -1.201139"/>
    <axis xyz="0.335389 -0.134742 0.932394"/>
    <limit lower="-0.03467" upper="0.89972" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.008047 0.045717 0.023679" rpy="-2.400201 -0.624831 2.374949"/>
    <axis xyz="0.955512 0.099042 -0.277825"/>
    <limit lower="-0.49426" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.712870 0.632206 -2.118970"/>
    <axis xyz="-0.950005 -0.001017 0.312234"/>
    <limit lower="-1.58705" upper="0.17604" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.021288 0.014357 -0.064726" rpy="-2.933584 0.317543 0.001071"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.47079" upper="0.08200" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.82401" offset="-0.11305"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.016394 0.038419 0.034932" rpy="-0.112424 -0.792788 -0.718407"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.37860" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.057144 0.744608 -1.768763"/>
    <axis xyz="0.144626 0.340442 -0.929076"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.040463 -0.038815 -0.020522" rpy="-1.938843 0.662162 2.556616"/>
    <axis xyz="-0.624379 -0.775848 0.090618"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="-0.051277 0.003325 0.018018" rpy="0.104957 0.792788 2.423185"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.48495" upper="0.48495" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.26037" upper="1.30036" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.087199" rpy="1.121376 0.907021 -0.957837"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f4_spread"/>
    <origin xyz="-0.034583 -0.011269 0.040522" rpy="0.042157 0.792788 2.423185"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.36938" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.48961" upper="1.02388" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.047860" rpy="1.993937 0.013032 0.260888"/>
    <axis xyz="-0.966079 -0.117397 -0.230020"/>
    <limit lower="-1.59788" upper="0.28310" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.17674" offset="-0.34304"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_pad"/>
    <origin xyz="-0.000376 0.026310 -0.011848" rpy="1.107718 0.454655 2.646836"/>
  </joint>
</robot>
