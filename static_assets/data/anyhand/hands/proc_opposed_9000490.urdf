<?xml version="1.0"?>
<robot name="proc_opposed_9000490">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.116092" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017310" length="0.232184"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.116092" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017310" length="0.232184"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.116092"/><mass value="0.50000"/><inertia ixx="1.0782e-02" ixy="0" ixz="0" iyy="1.0782e-02" iyz="0" izz="1.0782e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.016017" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.078273 0.079493 0.032034"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016017" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.078273 0.079493 0.032034"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016017"/><mass value="0.30000"/><inertia ixx="1.8957e-04" ixy="0" ixz="0" iyy="1.8957e-04" iyz="0" izz="1.8957e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.015304 -0.015311 0.020983" rpy="-0.693201 -0.439850 -2.830064"/><geometry><box size="0.017028 0.017028 0.060297"/></geometry></visual>
    <collision><origin xyz="0.015304 -0.015311 0.020983" rpy="-0.693201 -0.439850 -2.830064"/><geometry><box size="0.017028 0.017028 0.060297"/></geometry></collision>
    <inertial><origin xyz="0.015304 -0.015311 0.020983"/><mass value="0.01000"/><inertia ixx="3.6357e-06" ixy="0" ixz="0" iyy="3.6357e-06" iyz="0" izz="3.6357e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.035951 0.020433 0.021996" rpy="0.765239 -0.861695 2.756357"/><geometry><cylinder radius="0.008514" length="0.093677"/></geometry></visual>
    <collision><origin xyz="0.035951 0.020433 0.021996" rpy="0.765239 -0.861695 2.756357"/><geometry><cylinder radius="0.008514" length="0.093677"/></geometry></collision>
    <inertial><origin xyz="0.035951 0.020433 0.021996"/><mass value="0.01000"/><inertia ixx="3.5102e-05" ixy="0" ixz="0" iyy="3.5102e-05" iyz="0" izz="3.5102e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003618" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007237"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003618" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007237"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003618"/><mass value="0.00400"/><inertia ixx="8.3798e-08" ixy="0" ixz="0" iyy="8.3798e-08" iyz="0" izz="8.3798e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.001329 0.021887 0.003101" rpy="1.050032 -1.285502 -2.577782"/><geometry><cylinder radius="0.008514" length="0.044291"/></geometry></visual>
    <collision><origin xyz="-0.001329 0.021887 0.003101" rpy="1.050032 -1.285502 -2.577782"/><geometry><cylinder radius="0.008514" length="0.044291"/></geometry></collision>
    <inertial><origin xyz="-0.001329 0.021887 0.003101"/><mass value="0.01000"/><inertia ixx="7.8468e-06" ixy="0" ixz="0" iyy="7.8468e-06" iyz="0" izz="7.8468e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.011779 0.005804 0.008024" rpy="0.752039 -0.775605 2.671167"/><geometry><box size="0.015666 0.015666 0.030778"/></geometry></visual>
    <collision><origin xyz="0.011779 0.005804 0.008024" rpy="0.752039 -0.775605 2.671167"/><geometry><box size="0.015666 0.015666 0.030778"/></geometry></collision>
    <inertial><origin xyz="0.011779 0.005804 0.008024"/><mass value="0.01000"/><inertia ixx="9.4731e-07" ixy="0" ixz="0" iyy="9.4731e-07" iyz="0" izz="9.4731e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.021120" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017028 0.017028 0.042240"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021120" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017028 0.017028 0.042240"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021120"/><mass value="0.01000"/><inertia ixx="1.7842e-06" ixy="0" ixz="0" iyy="1.7842e-06" iyz="0" izz="1.7842e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.015149" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007833" length="0.030297"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015149" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007833" length="0.030297"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015149"/><mass value="0.01000"/><inertia ixx="3.6717e-06" ixy="0" ixz="0" iyy="3.6717e-06" iyz="0" izz="3.6717e-06"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.025745 0.001793 0.021679" rpy="0.326122 -0.824394 -0.501220"/><geometry><box size="0.017028 0.017028 0.067410"/></geometry></visual>
    <collision><origin xyz="-0.025745 0.001793 0.021679" rpy="0.326122 -0.824394 -0.501220"/><geometry><box size="0.017028 0.017028 0.067410"/></geometry></collision>
    <inertial><origin xyz="-0.025745 0.001793 0.021679"/><mass value="0.01000"/><inertia ixx="4.5441e-06" ixy="0" ixz="0" iyy="4.5441e-06" iyz="0" izz="4.5441e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.002229 -0.007717 -0.001623" rpy="2.000220 1.075007 0.664094"/><geometry><box size="0.015666 0.015666 0.016390"/></geometry></visual>
    <collision><origin xyz="0.002229 -0.007717 -0.001623" rpy="2.000220 1.075007 0.664094"/><geometry><box size="0.015666 0.015666 0.016390"/></geometry></collision>
    <inertial><origin xyz="0.002229 -0.007717 -0.001623"/><mass value="0.01000"/><inertia ixx="2.6863e-07" ixy="0" ixz="0" iyy="2.6863e-07" iyz="0" izz="2.6863e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.006158" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007152" length="0.012316"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006158" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007152" length="0.012316"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006158"/><mass value="0.01000"/><inertia ixx="6.0675e-07" ixy="0" ixz="0" iyy="6.0675e-07" iyz="0" izz="6.0675e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.905661 -0.120896 -0.817312"/>
    <axis xyz="-0.679190 0.689818 -0.250703"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="3.064654 -0.253407 -0.793161"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.026622 0.027232 0.042548" rpy="-0.421355 -0.527718 3.062582"/>
    <axis xyz="0.861263 0.277338 -0.425804"/>
    <limit lower="-1.07685" upper="0.35099" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.027232 0.042548" rpy="0.749279 -0.874855 2.797045"/>
    <axis xyz="-0.603429 0.244689 0.758947"/>
    <limit lower="-0.49878" upper="1.08741" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="0.071902 0.040867 0.043993" rpy="0.765239 -0.861695 2.756357"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.026622 0.027232 0.042548" rpy="1.491375 0.300825 1.822511"/>
    <axis xyz="-0.237880 -0.150405 0.959579"/>
    <limit lower="-0.46475" upper="1.38989" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.002659 0.043774 0.006202" rpy="0.173610 0.500955 1.343268"/>
    <axis xyz="-0.636440 0.323631 0.700148"/>
    <limit lower="-0.67335" upper="1.63318" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.18973" offset="-0.07042"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.023558 0.011608 0.016049" rpy="-1.438087 -0.720907 2.660336"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.026622 -0.027232 0.042548" rpy="-0.146296 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.35214" upper="1.15767" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.042240" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04199" upper="1.18105" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.68821" offset="0.33433"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.026622 -0.027232 0.042548" rpy="-0.205850 0.922027 -2.971460"/>
    <axis xyz="0.595483 -0.326258 0.734136"/>
    <limit lower="-0.24952" upper="1.03994" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.051490 0.003586 0.043359" rpy="-2.660403 -0.698141 1.257703"/>
    <axis xyz="-0.374622 -0.293212 0.879594"/>
    <limit lower="-0.99876" upper="0.18108" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.004458 -0.015434 -0.003246" rpy="2.000220 1.075007 0.664094"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90479" upper="0.04137" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.012316" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
