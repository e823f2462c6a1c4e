<?xml version="1.0"?>
<robot name="proc_circle_9000511">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.074190" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020170" length="0.148381"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.074190" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020170" length="0.148381"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.074190"/><mass value="0.50000"/><inertia ixx="4.4034e-03" ixy="0" ixz="0" iyy="4.4034e-03" iyz="0" izz="4.4034e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.007858 -0.005768 0.005629" rpy="1.045004 -0.084986 -0.888409"/><geometry><cylinder radius="0.056181" length="0.022513"/></geometry></visual>
    <collision><origin xyz="-0.007858 -0.005768 0.005629" rpy="1.045004 -0.084986 -0.888409"/><geometry><cylinder radius="0.056181" length="0.022513"/></geometry></collision>
    <inertial><origin xyz="-0.007858 -0.005768 0.005629"/><mass value="0.30000"/><inertia ixx="3.7875e-04" ixy="0" ixz="0" iyy="3.7875e-04" iyz="0" izz="3.7875e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.049065" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010715" length="0.098130"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.049065" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010715" length="0.098130"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.049065"/><mass value="0.01000"/><inertia ixx="3.8518e-05" ixy="0" ixz="0" iyy="3.8518e-05" iyz="0" izz="3.8518e-05"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.039068" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.021430 0.021430 0.078135"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.039068" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.021430 0.021430 0.078135"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.039068"/><mass value="0.01000"/><inertia ixx="6.1051e-06" ixy="0" ixz="0" iyy="6.1051e-06" iyz="0" izz="6.1051e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.050727" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021430 0.021430 0.101455"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.050727" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021430 0.021430 0.101455"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.050727"/><mass value="0.01000"/><inertia ixx="1.0293e-05" ixy="0" ixz="0" iyy="1.0293e-05" iyz="0" izz="1.0293e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="2.344033 -0.772755 -2.070706"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.003286 -0.033008 0.041209" rpy="0.590125 0.677100 -1.420386"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.48684" upper="1.23460" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.042924 0.015718 0.026627" rpy="0.319539 -0.988753 0.133022"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23460" upper="0.48684" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.035341 -0.036044 -0.015823" rpy="-1.068801 0.179706 2.309070"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.23460" upper="0.48684" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.101455" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
