<?xml version="1.0"?>
<robot name="proc_circle_9000039">
  <link name="palm">
    <visual><origin xyz="-0.008815 0.008215 -0.014197" rpy="2.721455 0.582602 -1.432154"/><geometry><cylinder radius="0.046399" length="0.037243"/></geometry></visual>
    <collision><origin xyz="-0.008815 0.008215 -0.014197" rpy="2.721455 0.582602 -1.432154"/><geometry><cylinder radius="0.046399" length="0.037243"/></geometry></collision>
    <inertial><origin xyz="-0.008815 0.008215 -0.014197"/><mass value="0.30000"/><inertia ixx="2.5835e-04" ixy="0" ixz="0" iyy="2.5835e-04" iyz="0" izz="2.5835e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.000776 -0.001105 0.003765" rpy="0.254166 -0.234694 0.117937"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.000776 -0.001105 0.003765" rpy="0.254166 -0.234694 0.117937"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.000776 -0.001105 0.003765"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.053828" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021868 0.021868 0.107656"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.053828" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021868 0.021868 0.107656"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.053828"/><mass value="0.01000"/><inertia ixx="1.1590e-05" ixy="0" ixz="0" iyy="1.1590e-05" iyz="0" izz="1.1590e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.012761" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021868 0.021868 0.025522"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012761" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021868 0.021868 0.025522"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012761"/><mass value="0.01000"/><inertia ixx="6.5139e-07" ixy="0" ixz="0" iyy="6.5139e-07" iyz="0" izz="6.5139e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012030" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010059" length="0.024061"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012030" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010059" length="0.024061"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012030"/><mass value="0.01000"/><inertia ixx="2.3157e-06" ixy="0" ixz="0" iyy="2.3157e-06" iyz="0" izz="2.3157e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.003844 0.003716 -0.001433" rpy="-2.107194 1.039670 -1.275948"/><geometry><cylinder radius="0.009184" length="0.011070"/></geometry></visual>
    <collision><origin xyz="0.003844 0.003716 -0.001433" rpy="-2.107194 1.039670 -1.275948"/><geometry><cylinder radius="0.009184" length="0.011070"/></geometry></collision>
    <inertial><origin xyz="0.003844 0.003716 -0.001433"/><mass value="0.01000"/><inertia ixx="4.9022e-07" ixy="0" ixz="0" iyy="4.9022e-07" iyz="0" izz="4.9022e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.004647" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009294"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004647" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009294"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004647"/><mass value="0.00400"/><inertia ixx="1.3820e-07" ixy="0" ixz="0" iyy="1.3820e-07" iyz="0" izz="1.3820e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.342355 0.608232 0.348033"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000737 0.020282 -0.054534" rpy="-2.532517 -0.343604 1.255800"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.68928" upper="0.28100" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.107656" rpy="0.739385 1.037023 -1.147874"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.049558 0.017924 -0.024670" rpy="2.466560 0.471287 -1.676956"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.47830" upper="0.81098" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.025522" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.07236" upper="-0.07507" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.024061" rpy="1.938764 -0.767606 -1.364794"/>
    <axis xyz="0.147188 -0.484648 -0.862237"/>
    <limit lower="-0.18688" upper="1.05423" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.007688 0.007433 -0.002866" rpy="-2.107194 1.039670 -1.275948"/>
  </joint>
</robot>
