<?xml version="1.0"?>
<robot name="proc_row_9000064">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.036407" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.061421 0.033663 0.072814"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036407" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.061421 0.033663 0.072814"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036407"/><mass value="0.30000"/><inertia ixx="1.5906e-04" ixy="0" ixz="0" iyy="1.5906e-04" iyz="0" izz="1.5906e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022687" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020294 0.020294 0.045375"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022687" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020294 0.020294 0.045375"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022687"/><mass value="0.01000"/><inertia ixx="2.0588e-06" ixy="0" ixz="0" iyy="2.0588e-06" iyz="0" izz="2.0588e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014644" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018671 0.018671 0.029287"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014644" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018671 0.018671 0.029287"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014644"/><mass value="0.01000"/><inertia ixx="8.5774e-07" ixy="0" ixz="0" iyy="8.5774e-07" iyz="0" izz="8.5774e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.025785" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018449 0.018449 0.051571"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025785" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018449 0.018449 0.051571"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025785"/><mass value="0.01000"/><inertia ixx="2.6596e-06" ixy="0" ixz="0" iyy="2.6596e-06" iyz="0" izz="2.6596e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.021446" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008487" length="0.042893"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021446" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008487" length="0.042893"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021446"/><mass value="0.01000"/><inertia ixx="7.3591e-06" ixy="0" ixz="0" iyy="7.3591e-06" iyz="0" izz="7.3591e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.017021 0.000460 -0.004386" rpy="2.873363 1.309120 2.891370"/><geometry><cylinder radius="0.009225" length="0.035166"/></geometry></visual>
    <collision><origin xyz="0.017021 0.000460 -0.004386" rpy="2.873363 1.309120 2.891370"/><geometry><cylinder radius="0.009225" length="0.035166"/></geometry></collision>
    <inertial><origin xyz="0.017021 0.000460 -0.004386"/><mass value="0.01000"/><inertia ixx="4.9466e-06" ixy="0" ixz="0" iyy="4.9466e-06" iyz="0" izz="4.9466e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.002240 0.005977 -0.009314" rpy="3.068790 0.596875 -2.058443"/><geometry><box size="0.016973 0.016973 0.022583"/></geometry></visual>
    <collision><origin xyz="0.002240 0.005977 -0.009314" rpy="3.068790 0.596875 -2.058443"/><geometry><box size="0.016973 0.016973 0.022583"/></geometry></collision>
    <inertial><origin xyz="0.002240 0.005977 -0.009314"/><mass value="0.01000"/><inertia ixx="5.0997e-07" ixy="0" ixz="0" iyy="5.0997e-07" iyz="0" izz="5.0997e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.005747 -0.004279 -0.006245" rpy="-2.331133 0.306638 -2.490402"/><geometry><box size="0.015498 0.015498 0.019009"/></geometry></visual>
    <collision><origin xyz="0.005747 -0.004279 -0.006245" rpy="-2.331133 0.306638 -2.490402"/><geometry><box size="0.015498 0.015498 0.019009"/></geometry></collision>
    <inertial><origin xyz="0.005747 -0.004279 -0.006245"/><mass value="0.01000"/><inertia ixx="3.6135e-07" ixy="0" ixz="0" iyy="3.6135e-07" iyz="0" izz="3.6135e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.005427" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014022 0.014022 0.010854"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005427" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014022 0.014022 0.010854"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005427"/><mass value="0.01000"/><inertia ixx="1.9660e-07" ixy="0" ixz="0" iyy="1.9660e-07" iyz="0" izz="1.9660e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.012146" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018449 0.018449 0.024292"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012146" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018449 0.018449 0.024292"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012146"/><mass value="0.01000"/><inertia ixx="5.9011e-07" ixy="0" ixz="0" iyy="5.9011e-07" iyz="0" izz="5.9011e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.011208" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008487" length="0.022416"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011208" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008487" length="0.022416"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011208"/><mass value="0.01000"/><inertia ixx="2.0098e-06" ixy="0" ixz="0" iyy="2.0098e-06" iyz="0" izz="2.0098e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008451" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015498 0.015498 0.016902"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008451" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015498 0.015498 0.016902"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008451"/><mass value="0.01000"/><inertia ixx="2.8568e-07" ixy="0" ixz="0" iyy="2.8568e-07" iyz="0" izz="2.8568e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.013165 -0.037327 0.037482" rpy="0.772571 -0.283196 0.618281"/><geometry><box size="0.018449 0.018449 0.109023"/></geometry></visual>
    <collision><origin xyz="0.013165 -0.037327 0.037482" rpy="0.772571 -0.283196 0.618281"/><geometry><box size="0.018449 0.018449 0.109023"/></geometry></collision>
    <inertial><origin xyz="0.013165 -0.037327 0.037482"/><mass value="0.01000"/><inertia ixx="1.1886e-05" ixy="0" ixz="0" iyy="1.1886e-05" iyz="0" izz="1.1886e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.042723 0.027588 0.039984" rpy="-1.322668 -0.155915 0.948154"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.027032 -0.034523 0.018096" rpy="-1.570796 -0.000000 2.158504"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09792" upper="1.10064" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.045375" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06015" upper="1.08258" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.029287" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.015737 -0.007263 0.084039" rpy="0.000000 -0.049693 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08507" upper="1.03221" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.051571" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00300" upper="0.90536" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.71814" offset="0.11410"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.005246 -0.009215 0.084039" rpy="3.023683 -1.384934 -3.091439"/>
    <axis xyz="-0.250643 0.064059 -0.965958"/>
    <limit lower="-0.07236" upper="0.56004" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.034042 0.000919 -0.008772" rpy="0.675616 -0.266264 -1.257292"/>
    <axis xyz="-0.387534 -0.730688 -0.562061"/>
    <limit lower="-0.19278" upper="0.70831" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.004480 0.011953 -0.018628" rpy="0.833019 0.087378 0.881899"/>
    <axis xyz="-0.758262 -0.577860 -0.301855"/>
    <limit lower="-0.10950" upper="0.53602" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.011494 -0.008558 -0.012489" rpy="-2.331133 0.306638 -2.490402"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.44929" upper="0.20018" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.85121" offset="0.05698"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.005246 0.001375 0.084039" rpy="0.000000 -0.083960 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06710" upper="0.75223" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.024292" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12853" upper="1.05727" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.022416" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02684" upper="1.01089" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.016902" rpy="-2.195663 -0.775194 -1.304693"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.015737 -0.003563 0.084039" rpy="-0.747962 -0.289982 -0.642283"/>
    <axis xyz="0.782417 0.556547 0.279426"/>
    <limit lower="0.04798" upper="1.12353" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.026331 -0.074654 0.074964" rpy="2.069948 0.339271 2.300135"/>
  </joint>
</robot>
