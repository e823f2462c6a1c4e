<?xml version="1.0"?>
<robot name="proc_opposed_9000393">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.070492" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024508" length="0.140983"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.070492" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024508" length="0.140983"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.070492"/><mass value="0.50000"/><inertia ixx="3.9752e-03" ixy="0" ixz="0" iyy="3.9752e-03" iyz="0" izz="3.9752e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.003244 0.002050 -0.013916" rpy="-2.965430 0.204499 0.156094"/><geometry><box size="0.068411 0.075437 0.028871"/></geometry></visual>
    <collision><origin xyz="-0.003244 0.002050 -0.013916" rpy="-2.965430 0.204499 0.156094"/><geometry><box size="0.068411 0.075437 0.028871"/></geometry></collision>
    <inertial><origin xyz="-0.003244 0.002050 -0.013916"/><mass value="0.30000"/><inertia ixx="1.7072e-04" ixy="0" ixz="0" iyy="1.7072e-04" iyz="0" izz="1.7072e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.003062 -0.001426 0.002143" rpy="-0.913025 0.502454 2.362860"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.003062 -0.001426 0.002143" rpy="-0.913025 0.502454 2.362860"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.003062 -0.001426 0.002143"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.015464" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009360" length="0.030927"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015464" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009360" length="0.030927"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015464"/><mass value="0.01000"/><inertia ixx="3.8260e-06" ixy="0" ixz="0" iyy="3.8260e-06" iyz="0" izz="3.8260e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015107" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017223 0.017223 0.030215"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015107" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017223 0.017223 0.030215"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015107"/><mass value="0.01000"/><inertia ixx="9.1294e-07" ixy="0" ixz="0" iyy="9.1294e-07" iyz="0" izz="9.1294e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.006932" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015725 0.015725 0.013863"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006932" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015725 0.015725 0.013863"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006932"/><mass value="0.01000"/><inertia ixx="2.4727e-07" ixy="0" ixz="0" iyy="2.4727e-07" iyz="0" izz="2.4727e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.024751" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009360" length="0.049502"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024751" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009360" length="0.049502"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024751"/><mass value="0.01000"/><inertia ixx="9.8017e-06" ixy="0" ixz="0" iyy="9.8017e-06" iyz="0" izz="9.8017e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.008991" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017223 0.017223 0.017982"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008991" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017223 0.017223 0.017982"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008991"/><mass value="0.01000"/><inertia ixx="3.2334e-07" ixy="0" ixz="0" iyy="3.2334e-07" iyz="0" izz="3.2334e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.008265" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015725 0.015725 0.016530"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008265" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015725 0.015725 0.016530"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008265"/><mass value="0.01000"/><inertia ixx="2.7325e-07" ixy="0" ixz="0" iyy="2.7325e-07" iyz="0" izz="2.7325e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.942271 -0.350175 2.083596"/>
    <axis xyz="0.460845 0.648474 0.605891"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.000686 0.001520 -0.001105" rpy="-1.079870 -0.847194 -3.067235"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.914889 1.069609 -1.457157"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.006170 -0.018110 -0.042963" rpy="-3.032560 0.204499 0.156094"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17007" upper="0.87081" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.030927" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82651" upper="0.06866" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.030215" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06111" upper="1.04826" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.011914 0.029539 -0.034603" rpy="2.771377 -0.204499 -2.985499"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29878" upper="0.69345" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.049502" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06438" upper="0.17207" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.017982" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06889" upper="0.97322" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.016530" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
