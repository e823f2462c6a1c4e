<?xml version="1.0"?>
<robot name="proc_circle_9000446">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.005585 -0.010867 0.000690" rpy="1.396455 1.239949 -0.639830"/><geometry><box size="0.085755 0.085755 0.024475"/></geometry></visual>
    <collision><origin xyz="-0.005585 -0.010867 0.000690" rpy="1.396455 1.239949 -0.639830"/><geometry><box size="0.085755 0.085755 0.024475"/></geometry></collision>
    <inertial><origin xyz="-0.005585 -0.010867 0.000690"/><mass value="0.30000"/><inertia ixx="2.2062e-04" ixy="0" ixz="0" iyy="2.2062e-04" iyz="0" izz="2.2062e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.028539" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009576" length="0.057079"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.028539" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009576" length="0.057079"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.028539"/><mass value="0.01000"/><inertia ixx="1.3032e-05" ixy="0" ixz="0" iyy="1.3032e-05" iyz="0" izz="1.3032e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009150" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017620 0.017620 0.018301"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009150" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017620 0.017620 0.018301"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009150"/><mass value="0.01000"/><inertia ixx="3.3493e-07" ixy="0" ixz="0" iyy="3.3493e-07" iyz="0" izz="3.3493e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004070" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008139"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004070" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008139"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004070"/><mass value="0.00400"/><inertia ixx="1.0600e-07" ixy="0" ixz="0" iyy="1.0600e-07" iyz="0" izz="1.0600e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.033662" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009576" length="0.067323"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.033662" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009576" length="0.067323"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.033662"/><mass value="0.01000"/><inertia ixx="1.8130e-05" ixy="0" ixz="0" iyy="1.8130e-05" iyz="0" izz="1.8130e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014237" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.014237"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014237" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.014237"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014237"/><mass value="0.01000"/><inertia ixx="8.1082e-07" ixy="0" ixz="0" iyy="8.1082e-07" iyz="0" izz="8.1082e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.021552" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019152 0.019152 0.043104"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.021552" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.019152 0.019152 0.043104"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.021552"/><mass value="0.01000"/><inertia ixx="1.8580e-06" ixy="0" ixz="0" iyy="1.8580e-06" iyz="0" izz="1.8580e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.010558" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017620 0.017620 0.021115"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010558" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017620 0.017620 0.021115"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010558"/><mass value="0.01000"/><inertia ixx="4.4585e-07" ixy="0" ixz="0" iyy="4.4585e-07" iyz="0" izz="4.4585e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.003029 -0.009466 0.000376" rpy="1.532787 -0.108508 -0.305577"/><geometry><box size="0.016087 0.016087 0.019893"/></geometry></visual>
    <collision><origin xyz="-0.003029 -0.009466 0.000376" rpy="1.532787 -0.108508 -0.305577"/><geometry><box size="0.016087 0.016087 0.019893"/></geometry></collision>
    <inertial><origin xyz="-0.003029 -0.009466 0.000376"/><mass value="0.01000"/><inertia ixx="3.9572e-07" ixy="0" ixz="0" iyy="3.9572e-07" iyz="0" izz="3.9572e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 -0.000000 0.009650" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009650"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009650" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009650"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009650"/><mass value="0.01000"/><inertia ixx="3.7245e-07" ixy="0" ixz="0" iyy="3.7245e-07" iyz="0" izz="3.7245e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.046572 -0.034792 0.100293" rpy="0.296423 -1.262667 -2.681458"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.007062 -0.043617 0.009628" rpy="1.139578 1.282922 -0.666542"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.42825" upper="1.05434" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.057079" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.20552" upper="1.76965" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.26479" offset="0.38613"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.018301" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.035259 -0.021291 0.018668" rpy="1.300404 -0.912229 -0.401769"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.47849" upper="1.48721" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.067323" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.33919" upper="0.10464" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.028475" rpy="-0.014457 1.038982 2.953301"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.023121 -0.030262 -0.024386" rpy="-1.744547 -0.248670 2.652494"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.17053" upper="0.52410" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.043104" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.39492" upper="0.21009" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.72703" offset="0.03611"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 -0.000000 0.021115" rpy="-1.531125 0.309466 -0.096499"/>
    <axis xyz="-0.948065 0.299074 -0.108296"/>
    <limit lower="-0.70625" upper="0.02623" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.91053" offset="-0.17904"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.006058 -0.018933 0.000751" rpy="1.532787 -0.108508 -0.305577"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.02750" upper="0.64031" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.73825" offset="0.20339"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.019299" rpy="-0.169770 0.828061 -1.976977"/>
  </joint>
</robot>
