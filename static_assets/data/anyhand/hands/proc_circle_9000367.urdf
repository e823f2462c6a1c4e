<?xml version="1.0"?>
<robot name="proc_circle_9000367">
  <link name="palm">
    <visual><origin xyz="-0.002083 -0.010525 0.005343" rpy="0.988356 -0.625958 0.172919"/><geometry><box size="0.096289 0.096289 0.023972"/></geometry></visual>
    <collision><origin xyz="-0.002083 -0.010525 0.005343" rpy="0.988356 -0.625958 0.172919"/><geometry><box size="0.096289 0.096289 0.023972"/></geometry></collision>
    <inertial><origin xyz="-0.002083 -0.010525 0.005343"/><mass value="0.30000"/><inertia ixx="2.7815e-04" ixy="0" ixz="0" iyy="2.7815e-04" iyz="0" izz="2.7815e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.030979" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007366" length="0.061959"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.030979" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007366" length="0.061959"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.030979"/><mass value="0.01000"/><inertia ixx="1.5356e-05" ixy="0" ixz="0" iyy="1.5356e-05" iyz="0" izz="1.5356e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.016897 0.009417 0.008855" rpy="-0.730348 0.977940 1.809385"/><geometry><cylinder radius="0.006776" length="0.042548"/></geometry></visual>
    <collision><origin xyz="-0.016897 0.009417 0.008855" rpy="-0.730348 0.977940 1.809385"/><geometry><cylinder radius="0.006776" length="0.042548"/></geometry></collision>
    <inertial><origin xyz="-0.016897 0.009417 0.008855"/><mass value="0.01000"/><inertia ixx="7.2413e-06" ixy="0" ixz="0" iyy="7.2413e-06" iyz="0" izz="7.2413e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014239" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007366" length="0.028478"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014239" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007366" length="0.028478"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014239"/><mass value="0.01000"/><inertia ixx="3.2439e-06" ixy="0" ixz="0" iyy="3.2439e-06" iyz="0" izz="3.2439e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.010503 0.008145 0.003930" rpy="0.951677 -1.060367 -1.674162"/><geometry><cylinder radius="0.006776" length="0.027721"/></geometry></visual>
    <collision><origin xyz="-0.010503 0.008145 0.003930" rpy="0.951677 -1.060367 -1.674162"/><geometry><cylinder radius="0.006776" length="0.027721"/></geometry></collision>
    <inertial><origin xyz="-0.010503 0.008145 0.003930"/><mass value="0.01000"/><inertia ixx="3.0737e-06" ixy="0" ixz="0" iyy="3.0737e-06" iyz="0" izz="3.0737e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009507" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.012374 0.012374 0.019013"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009507" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.012374 0.012374 0.019013"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009507"/><mass value="0.01000"/><inertia ixx="3.6151e-07" ixy="0" ixz="0" iyy="3.6151e-07" iyz="0" izz="3.6151e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.006609" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.011196 0.011196 0.013218"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006609" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.011196 0.011196 0.013218"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006609"/><mass value="0.01000"/><inertia ixx="1.7472e-07" ixy="0" ixz="0" iyy="1.7472e-07" iyz="0" izz="1.7472e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.025720" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014731 0.014731 0.051439"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025720" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014731 0.014731 0.051439"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025720"/><mass value="0.01000"/><inertia ixx="2.6460e-06" ixy="0" ixz="0" iyy="2.6460e-06" iyz="0" izz="2.6460e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.002461 0.007873 0.001024" rpy="-1.440895 0.313851 0.343248"/><geometry><sphere radius="0.008312"/></geometry></visual>
    <collision><origin xyz="-0.002461 0.007873 0.001024" rpy="-1.440895 0.313851 0.343248"/><geometry><sphere radius="0.008312"/></geometry></collision>
    <inertial><origin xyz="-0.002461 0.007873 0.001024"/><mass value="0.01000"/><inertia ixx="2.7637e-07" ixy="0" ixz="0" iyy="2.7637e-07" iyz="0" izz="2.7637e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.029585" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014731 0.014731 0.059170"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.029585" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014731 0.014731 0.059170"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.029585"/><mass value="0.01000"/><inertia ixx="3.5011e-06" ixy="0" ixz="0" iyy="3.5011e-06" iyz="0" izz="3.5011e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.022316" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.013553 0.013553 0.044631"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022316" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.013553 0.013553 0.044631"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022316"/><mass value="0.01000"/><inertia ixx="1.9919e-06" ixy="0" ixz="0" iyy="1.9919e-06" iyz="0" izz="1.9919e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000054 -0.008773 0.009531" rpy="0.282135 0.698195 -1.140993"/><geometry><cylinder radius="0.007366" length="0.025908"/></geometry></visual>
    <collision><origin xyz="0.000054 -0.008773 0.009531" rpy="0.282135 0.698195 -1.140993"/><geometry><cylinder radius="0.007366" length="0.025908"/></geometry></collision>
    <inertial><origin xyz="0.000054 -0.008773 0.009531"/><mass value="0.01000"/><inertia ixx="2.6849e-06" ixy="0" ixz="0" iyy="2.6849e-06" iyz="0" izz="2.6849e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 -0.000000 0.008954" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.013553 0.013553 0.017908"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008954" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.013553 0.013553 0.017908"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008954"/><mass value="0.01000"/><inertia ixx="3.2071e-07" ixy="0" ixz="0" iyy="3.2071e-07" iyz="0" izz="3.2071e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.007040" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.012374 0.012374 0.014081"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007040" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.012374 0.012374 0.014081"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007040"/><mass value="0.01000"/><inertia ixx="1.9827e-07" ixy="0" ixz="0" iyy="1.9827e-07" iyz="0" izz="1.9827e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="0.000000 -0.000000 0.006163" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.005598" length="0.012327"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006163" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.005598" length="0.012327"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006163"/><mass value="0.01000"/><inertia ixx="6.0782e-07" ixy="0" ixz="0" iyy="6.0782e-07" iyz="0" izz="6.0782e-07"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.000000 0.000000 0.003130" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006261"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003130" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006261"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003130"/><mass value="0.00400"/><inertia ixx="6.2716e-08" ixy="0" ixz="0" iyy="6.2716e-08" iyz="0" izz="6.2716e-08"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.020765 -0.041078 -0.014227" rpy="-1.265358 -0.324725 2.777787"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.46924" upper="1.17502" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.061959" rpy="0.816160 0.917756 -1.789867"/>
    <axis xyz="0.132046 -0.542905 0.829348"/>
    <limit lower="-1.51580" upper="0.35667" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.07798" offset="-0.19915"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.033793 0.018834 0.017709" rpy="-0.730348 0.977940 1.809385"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.023444 -0.042075 0.001043" rpy="-0.812333 0.930875 -2.604151"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.21574" upper="0.70524" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.028478" rpy="1.121299 0.859931 1.648131"/>
    <axis xyz="-0.050410 -0.485944 0.872535"/>
    <limit lower="-0.19181" upper="0.79433" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.021007 0.016291 0.007859" rpy="0.951677 -1.060367 -1.674162"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06733" upper="0.66733" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 -0.000000 0.019013" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.75457" upper="0.06040" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.013218" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.023783 -0.025989 0.032863" rpy="0.848054 0.818802 -0.756825"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.49089" upper="1.27174" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.051439" rpy="1.441445 0.300559 -0.354835"/>
    <axis xyz="-0.895668 -0.320108 0.308724"/>
    <limit lower="-1.02825" upper="-0.07739" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.020864 -0.012766 0.041505" rpy="0.841653 -0.481383 0.067795"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.32317" upper="0.41188" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.059170" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.83473" upper="0.25086" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.14440" offset="-0.27049"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.000000 -0.000000 0.044631" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.040011 -0.023204 0.013480" rpy="-1.852775 -0.200303 2.717549"/>
    <axis xyz="-0.319188 0.696334 0.642836"/>
    <limit lower="-0.84344" upper="0.15347" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000109 -0.017547 0.019061" rpy="0.282135 0.698195 -1.140993"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69056" upper="0.13491" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 -0.000000 0.017908" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11234" upper="0.84543" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="0.000000 0.000000 0.014081" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89468" upper="-0.14067" effort="2" velocity="4"/>
    <mimic joint="f4_j3" multiplier="-0.68284" offset="-0.26738"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_pad"/>
    <origin xyz="0.000000 -0.000000 0.012327" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
</robot>
