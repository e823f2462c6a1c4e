<?xml version="1.0"?>
<robot name="proc_circle_9000213">
  <link name="palm">
    <visual><origin xyz="-0.025918 0.005474 0.002328" rpy="-1.218673 -1.314117 1.021184"/><geometry><box size="0.084329 0.084329 0.053184"/></geometry></visual>
    <collision><origin xyz="-0.025918 0.005474 0.002328" rpy="-1.218673 -1.314117 1.021184"/><geometry><box size="0.084329 0.084329 0.053184"/></geometry></collision>
    <inertial><origin xyz="-0.025918 0.005474 0.002328"/><mass value="0.30000"/><inertia ixx="2.1334e-04" ixy="0" ixz="0" iyy="2.1334e-04" iyz="0" izz="2.1334e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.016814 0.017398 -0.024239" rpy="2.623381 -0.618553 3.116115"/><geometry><box size="0.015153 0.015153 0.068496"/></geometry></visual>
    <collision><origin xyz="-0.016814 0.017398 -0.024239" rpy="2.623381 -0.618553 3.116115"/><geometry><box size="0.015153 0.015153 0.068496"/></geometry></collision>
    <inertial><origin xyz="-0.016814 0.017398 -0.024239"/><mass value="0.01000"/><inertia ixx="4.6917e-06" ixy="0" ixz="0" iyy="4.6917e-06" iyz="0" izz="4.6917e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.018162" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007576" length="0.036324"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018162" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007576" length="0.036324"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018162"/><mass value="0.01000"/><inertia ixx="5.2778e-06" ixy="0" ixz="0" iyy="5.2778e-06" iyz="0" izz="5.2778e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014159" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.013941 0.013941 0.028319"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014159" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.013941 0.013941 0.028319"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014159"/><mass value="0.01000"/><inertia ixx="8.0195e-07" ixy="0" ixz="0" iyy="8.0195e-07" iyz="0" izz="8.0195e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.013956" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.012728 0.012728 0.027912"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013956" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.012728 0.012728 0.027912"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013956"/><mass value="0.01000"/><inertia ixx="7.7905e-07" ixy="0" ixz="0" iyy="7.7905e-07" iyz="0" izz="7.7905e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.004866 0.001170 0.004387" rpy="0.232150 -0.826696 3.066531"/><geometry><box size="0.011516 0.011516 0.013310"/></geometry></visual>
    <collision><origin xyz="0.004866 0.001170 0.004387" rpy="0.232150 -0.826696 3.066531"/><geometry><box size="0.011516 0.011516 0.013310"/></geometry></collision>
    <inertial><origin xyz="0.004866 0.001170 0.004387"/><mass value="0.01000"/><inertia ixx="1.7716e-07" ixy="0" ixz="0" iyy="1.7716e-07" iyz="0" izz="1.7716e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.067378 -0.009283 -0.011412" rpy="-2.579235 -0.441650 -1.151264"/>
    <axis xyz="-0.814454 0.020755 0.579857"/>
    <limit lower="-0.48787" upper="1.09093" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.033628 0.034796 -0.048478" rpy="2.623381 -0.618553 3.116115"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.054947 0.035290 0.022171" rpy="1.222799 -0.939921 -1.658311"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40956" upper="0.59251" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.036324" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06103" upper="0.58265" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.028319" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12972" upper="0.62534" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.027912" rpy="0.260547 -0.820078 3.000683"/>
    <axis xyz="0.675403 -0.050792 -0.735698"/>
    <limit lower="-0.63950" upper="-0.01771" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.009732 0.002339 0.008773" rpy="-3.107221 1.318143 0.991416"/>
  </joint>
</robot>
