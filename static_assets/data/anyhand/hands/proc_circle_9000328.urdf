<?xml version="1.0"?>
<robot name="proc_circle_9000328">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017684" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.123814 0.123814 0.035368"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017684" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.123814 0.123814 0.035368"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017684"/><mass value="0.30000"/><inertia ixx="4.5990e-04" ixy="0" ixz="0" iyy="4.5990e-04" iyz="0" izz="4.5990e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.002891 0.002386 -0.011352" rpy="-3.052823 0.306683 -0.403326"/><geometry><cylinder radius="0.008379" length="0.023910"/></geometry></visual>
    <collision><origin xyz="-0.002891 0.002386 -0.011352" rpy="-3.052823 0.306683 -0.403326"/><geometry><cylinder radius="0.008379" length="0.023910"/></geometry></collision>
    <inertial><origin xyz="-0.002891 0.002386 -0.011352"/><mass value="0.01000"/><inertia ixx="2.2867e-06" ixy="0" ixz="0" iyy="2.2867e-06" iyz="0" izz="2.2867e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008666" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015417 0.015417 0.017332"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008666" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015417 0.015417 0.017332"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008666"/><mass value="0.01000"/><inertia ixx="3.0040e-07" ixy="0" ixz="0" iyy="3.0040e-07" iyz="0" izz="3.0040e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007805" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007038" length="0.015611"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007805" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007038" length="0.015611"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007805"/><mass value="0.01000"/><inertia ixx="9.7478e-07" ixy="0" ixz="0" iyy="9.7478e-07" iyz="0" izz="9.7478e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 -0.000000 0.005627" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006368"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005627" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006368"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005627"/><mass value="0.01000"/><inertia ixx="1.6220e-07" ixy="0" ixz="0" iyy="1.6220e-07" iyz="0" izz="1.6220e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.013539" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008379" length="0.027078"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013539" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008379" length="0.027078"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013539"/><mass value="0.01000"/><inertia ixx="2.9329e-06" ixy="0" ixz="0" iyy="2.9329e-06" iyz="0" izz="2.9329e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.010071" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007708" length="0.020143"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010071" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007708" length="0.020143"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010071"/><mass value="0.01000"/><inertia ixx="1.6229e-06" ixy="0" ixz="0" iyy="1.6229e-06" iyz="0" izz="1.6229e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000932 -0.000580 0.008373" rpy="0.078376 0.104280 -1.938968"/><geometry><cylinder radius="0.007038" length="0.016890"/></geometry></visual>
    <collision><origin xyz="-0.000932 -0.000580 0.008373" rpy="0.078376 0.104280 -1.938968"/><geometry><cylinder radius="0.007038" length="0.016890"/></geometry></collision>
    <inertial><origin xyz="-0.000932 -0.000580 0.008373"/><mass value="0.01000"/><inertia ixx="1.1411e-06" ixy="0" ixz="0" iyy="1.1411e-06" iyz="0" izz="1.1411e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.005076 -0.002431 0.004218" rpy="-0.595057 0.760945 2.812181"/><geometry><box size="0.012736 0.012736 0.014068"/></geometry></visual>
    <collision><origin xyz="-0.005076 -0.002431 0.004218" rpy="-0.595057 0.760945 2.812181"/><geometry><box size="0.012736 0.012736 0.014068"/></geometry></collision>
    <inertial><origin xyz="-0.005076 -0.002431 0.004218"/><mass value="0.01000"/><inertia ixx="1.9790e-07" ixy="0" ixz="0" iyy="1.9790e-07" iyz="0" izz="1.9790e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.001246 0.002708 0.001948" rpy="-0.398411 0.935222 0.657761"/><geometry><sphere radius="0.007122"/></geometry></visual>
    <collision><origin xyz="0.001246 0.002708 0.001948" rpy="-0.398411 0.935222 0.657761"/><geometry><sphere radius="0.007122"/></geometry></collision>
    <inertial><origin xyz="0.001246 0.002708 0.001948"/><mass value="0.00400"/><inertia ixx="8.1155e-08" ixy="0" ixz="0" iyy="8.1155e-08" iyz="0" izz="8.1155e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.009019 0.001960 -0.009490" rpy="2.623589 -0.600413 -2.565867"/><geometry><cylinder radius="0.008379" length="0.026476"/></geometry></visual>
    <collision><origin xyz="-0.009019 0.001960 -0.009490" rpy="2.623589 -0.600413 -2.565867"/><geometry><cylinder radius="0.008379" length="0.026476"/></geometry></collision>
    <inertial><origin xyz="-0.009019 0.001960 -0.009490"/><mass value="0.01000"/><inertia ixx="2.8039e-06" ixy="0" ixz="0" iyy="2.8039e-06" iyz="0" izz="2.8039e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011932" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007708" length="0.023865"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011932" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007708" length="0.023865"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011932"/><mass value="0.01000"/><inertia ixx="2.2781e-06" ixy="0" ixz="0" iyy="2.2781e-06" iyz="0" izz="2.2781e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.007198" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007038" length="0.014397"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.007198" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007038" length="0.014397"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.007198"/><mass value="0.01000"/><inertia ixx="8.2907e-07" ixy="0" ixz="0" iyy="8.2907e-07" iyz="0" izz="8.2907e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.004369 -0.001471 0.001495" rpy="-1.233586 0.369554 -1.769727"/><geometry><cylinder radius="0.006368" length="0.009692"/></geometry></visual>
    <collision><origin xyz="0.004369 -0.001471 0.001495" rpy="-1.233586 0.369554 -1.769727"/><geometry><cylinder radius="0.006368" length="0.009692"/></geometry></collision>
    <inertial><origin xyz="0.004369 -0.001471 0.001495"/><mass value="0.01000"/><inertia ixx="3.7577e-07" ixy="0" ixz="0" iyy="3.7577e-07" iyz="0" izz="3.7577e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.069039 -0.051722 -0.060954" rpy="-2.929848 -0.799449 -1.944027"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.046187 -0.011212 0.045746" rpy="2.678069 0.116651 -2.297848"/>
    <axis xyz="0.876845 -0.374167 -0.301898"/>
    <limit lower="-0.19288" upper="0.48936" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.005781 0.004772 -0.022705" rpy="-3.052823 0.306683 -0.403326"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.67524" upper="0.12185" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.017332" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.09155" upper="0.69155" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.015611" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.66498" upper="0.13347" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.011254" rpy="-0.928738 0.807520 0.150062"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.003063 0.047430 0.045746" rpy="-0.061927 -0.000000 0.064487"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.15130" upper="0.47147" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.027078" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.54904" upper="0.05096" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.020143" rpy="-0.069115 0.110623 1.939232"/>
    <axis xyz="-0.357955 -0.927919 -0.104091"/>
    <limit lower="-0.01519" upper="0.69014" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.001865 -0.001159 0.016747" rpy="-0.603859 0.690115 1.001445"/>
    <axis xyz="0.685247 -0.234264 0.689606"/>
    <limit lower="-1.09722" upper="-0.29931" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.98947" offset="-0.36434"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="-0.010153 -0.004863 0.008437" rpy="-0.013140 -0.216520 2.304104"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.040391 -0.025051 0.045746" rpy="-3.059204 0.649968 -0.498737"/>
    <axis xyz="-0.692094 -0.449221 0.564983"/>
    <limit lower="-0.26801" upper="0.77825" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.018038 0.003921 -0.018979" rpy="2.623589 -0.600413 -2.565867"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.74365" upper="-0.04244" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 -0.000000 0.023865" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19806" upper="0.79310" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 -0.000000 0.014397" rpy="-0.777428 -1.123116 2.010543"/>
    <axis xyz="0.184279 0.914098 0.361200"/>
    <limit lower="-0.77682" upper="0.14598" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.008737 -0.002943 0.002990" rpy="-1.233586 0.369554 -1.769727"/>
  </joint>
</robot>
