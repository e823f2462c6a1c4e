<?xml version="1.0"?>
<robot name="proc_circle_9000456">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.009136 -0.009714 0.019840" rpy="0.073172 -0.587785 2.194112"/><geometry><cylinder radius="0.060851" length="0.047811"/></geometry></visual>
    <collision><origin xyz="0.009136 -0.009714 0.019840" rpy="0.073172 -0.587785 2.194112"/><geometry><cylinder radius="0.060851" length="0.047811"/></geometry></collision>
    <inertial><origin xyz="0.009136 -0.009714 0.019840"/><mass value="0.30000"/><inertia ixx="4.4434e-04" ixy="0" ixz="0" iyy="4.4434e-04" iyz="0" izz="4.4434e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024416" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.021171 0.021171 0.048832"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024416" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.021171 0.021171 0.048832"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024416"/><mass value="0.01000"/><inertia ixx="2.3845e-06" ixy="0" ixz="0" iyy="2.3845e-06" iyz="0" izz="2.3845e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.010838" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.019477 0.019477 0.021677"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010838" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.019477 0.019477 0.021677"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010838"/><mass value="0.01000"/><inertia ixx="4.6988e-07" ixy="0" ixz="0" iyy="4.6988e-07" iyz="0" izz="4.6988e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.007501 0.002862 0.005202" rpy="0.565602 -0.870959 2.813423"/><geometry><box size="0.017784 0.017784 0.019132"/></geometry></visual>
    <collision><origin xyz="0.007501 0.002862 0.005202" rpy="0.565602 -0.870959 2.813423"/><geometry><box size="0.017784 0.017784 0.019132"/></geometry></collision>
    <inertial><origin xyz="0.007501 0.002862 0.005202"/><mass value="0.01000"/><inertia ixx="3.6605e-07" ixy="0" ixz="0" iyy="3.6605e-07" iyz="0" izz="3.6605e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.009406" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008045" length="0.018812"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009406" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008045" length="0.018812"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009406"/><mass value="0.01000"/><inertia ixx="1.4155e-06" ixy="0" ixz="0" iyy="1.4155e-06" iyz="0" izz="1.4155e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.032014" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010585" length="0.064029"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.032014" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010585" length="0.064029"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.032014"/><mass value="0.01000"/><inertia ixx="1.6399e-05" ixy="0" ixz="0" iyy="1.6399e-05" iyz="0" izz="1.6399e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.001461 0.005077 -0.008323" rpy="2.835736 0.483546 -2.447515"/><geometry><cylinder radius="0.009739" length="0.019715"/></geometry></visual>
    <collision><origin xyz="0.001461 0.005077 -0.008323" rpy="2.835736 0.483546 -2.447515"/><geometry><cylinder radius="0.009739" length="0.019715"/></geometry></collision>
    <inertial><origin xyz="0.001461 0.005077 -0.008323"/><mass value="0.01000"/><inertia ixx="1.5548e-06" ixy="0" ixz="0" iyy="1.5548e-06" iyz="0" izz="1.5548e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.006718 0.010513 -0.002057" rpy="1.821765 -0.856632 2.381607"/><geometry><cylinder radius="0.010585" length="0.025289"/></geometry></visual>
    <collision><origin xyz="0.006718 0.010513 -0.002057" rpy="1.821765 -0.856632 2.381607"/><geometry><cylinder radius="0.010585" length="0.025289"/></geometry></collision>
    <inertial><origin xyz="0.006718 0.010513 -0.002057"/><mass value="0.01000"/><inertia ixx="2.5582e-06" ixy="0" ixz="0" iyy="2.5582e-06" iyz="0" izz="2.5582e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.005235 0.007634 0.004549" rpy="0.800643 -0.884729 -3.098873"/><geometry><box size="0.019477 0.019477 0.020627"/></geometry></visual>
    <collision><origin xyz="0.005235 0.007634 0.004549" rpy="0.800643 -0.884729 -3.098873"/><geometry><box size="0.019477 0.019477 0.020627"/></geometry></collision>
    <inertial><origin xyz="0.005235 0.007634 0.004549"/><mass value="0.01000"/><inertia ixx="4.2546e-07" ixy="0" ixz="0" iyy="4.2546e-07" iyz="0" izz="4.2546e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.008166 0.003879 -0.000435" rpy="-1.619185 0.114788 -1.132926"/><geometry><sphere radius="0.009051"/></geometry></visual>
    <collision><origin xyz="0.008166 0.003879 -0.000435" rpy="-1.619185 0.114788 -1.132926"/><geometry><sphere radius="0.009051"/></geometry></collision>
    <inertial><origin xyz="0.008166 0.003879 -0.000435"/><mass value="0.01000"/><inertia ixx="3.2769e-07" ixy="0" ixz="0" iyy="3.2769e-07" iyz="0" izz="3.2769e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023338" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010585" length="0.046675"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023338" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010585" length="0.046675"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023338"/><mass value="0.01000"/><inertia ixx="8.7144e-06" ixy="0" ixz="0" iyy="8.7144e-06" iyz="0" izz="8.7144e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000515 0.012994 0.003043" rpy="1.337363 -0.173232 -3.140284"/><geometry><sphere radius="0.013355"/></geometry></visual>
    <collision><origin xyz="0.000515 0.012994 0.003043" rpy="1.337363 -0.173232 -3.140284"/><geometry><sphere radius="0.013355"/></geometry></collision>
    <inertial><origin xyz="0.000515 0.012994 0.003043"/><mass value="0.01000"/><inertia ixx="7.1343e-07" ixy="0" ixz="0" iyy="7.1343e-07" iyz="0" izz="7.1343e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.018958" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021171 0.021171 0.037917"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018958" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021171 0.021171 0.037917"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018958"/><mass value="0.01000"/><inertia ixx="1.4377e-06" ixy="0" ixz="0" iyy="1.4377e-06" iyz="0" izz="1.4377e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.017534" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019477 0.019477 0.035068"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017534" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019477 0.019477 0.035068"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017534"/><mass value="0.01000"/><inertia ixx="1.2297e-06" ixy="0" ixz="0" iyy="1.2297e-06" iyz="0" izz="1.2297e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.014781" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017784 0.017784 0.029562"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014781" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017784 0.017784 0.029562"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014781"/><mass value="0.01000"/><inertia ixx="8.7392e-07" ixy="0" ixz="0" iyy="8.7392e-07" iyz="0" izz="8.7392e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.022191 -0.148357 0.001522" rpy="-1.140463 -0.184595 -2.716065"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.004081 0.000241 0.074769" rpy="0.310874 -0.035393 0.807448"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.39667" upper="0.48011" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.048832" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.59399" upper="0.51952" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.15594" offset="-0.08546"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.021677" rpy="0.502966 -0.901226 2.953652"/>
    <axis xyz="-0.609720 0.207598 0.764947"/>
    <limit lower="-0.37570" upper="0.70300" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.11624" offset="0.11708"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.015001 0.005724 0.010404" rpy="0.565602 -0.870959 2.813423"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.66765" upper="0.42633" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.13367" offset="-0.07336"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.018812" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.008860 -0.055186 0.049831" rpy="-0.092897 -0.591741 2.339894"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.48646" upper="0.37047" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.064029" rpy="2.593815 -0.148708 -2.329684"/>
    <axis xyz="-0.680520 -0.566339 -0.464922"/>
    <limit lower="-0.33283" upper="1.08778" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.71118" offset="-0.01936"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.002921 0.010154 -0.016645" rpy="-1.067415 0.017653 -2.985244"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.035657 -0.060086 0.026932" rpy="2.025026 0.255366 -0.644837"/>
    <axis xyz="0.474764 -0.451227 -0.755641"/>
    <limit lower="-1.12916" upper="0.24054" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.013436 0.021026 -0.004114" rpy="-0.615837 0.191058 -0.054166"/>
    <axis xyz="-0.632921 -0.027055 0.773743"/>
    <limit lower="-0.01890" upper="1.16316" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.79000" offset="0.22113"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.010469 0.015267 0.009098" rpy="-2.444949 -0.750350 1.381851"/>
    <axis xyz="-0.421222 0.899697 0.114537"/>
    <limit lower="-1.23256" upper="0.19154" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.96671" offset="-0.09099"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.016333 0.007757 -0.000870" rpy="-1.619185 0.114788 -1.132926"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.063581 -0.022767 0.032346" rpy="-0.600191 0.397498 -1.712184"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.046675" rpy="1.340745 -0.038608 2.972671"/>
    <axis xyz="0.985032 0.001290 -0.172367"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.001031 0.025987 0.006086" rpy="3.100741 -0.736603 0.503699"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.031762 0.015886 0.065924" rpy="0.314806 0.443099 -0.029161"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.39667" upper="0.48011" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.000000 0.000000 0.037917" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04064" upper="1.21012" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.035068" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09100" upper="1.15340" effort="2" velocity="4"/>
  </joint>
</robot>
