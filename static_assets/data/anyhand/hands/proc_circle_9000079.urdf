<?xml version="1.0"?>
<robot name="proc_circle_9000079">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018319" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.121189 0.121189 0.036637"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018319" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.121189 0.121189 0.036637"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018319"/><mass value="0.30000"/><inertia ixx="4.4061e-04" ixy="0" ixz="0" iyy="4.4061e-04" iyz="0" izz="4.4061e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007825"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007825"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2247e-07" ixy="0" ixz="0" iyy="1.2247e-07" iyz="0" izz="1.2247e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.025460 -0.006033 0.002277" rpy="0.272235 -1.480677 2.635623"/><geometry><box size="0.015651 0.015651 0.052528"/></geometry></visual>
    <collision><origin xyz="0.025460 -0.006033 0.002277" rpy="0.272235 -1.480677 2.635623"/><geometry><box size="0.015651 0.015651 0.052528"/></geometry></collision>
    <inertial><origin xyz="0.025460 -0.006033 0.002277"/><mass value="0.01000"/><inertia ixx="2.7591e-06" ixy="0" ixz="0" iyy="2.7591e-06" iyz="0" izz="2.7591e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012195" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007199" length="0.024391"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012195" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007199" length="0.024391"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012195"/><mass value="0.01000"/><inertia ixx="2.3796e-06" ixy="0" ixz="0" iyy="2.3796e-06" iyz="0" izz="2.3796e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="2.673981 1.321800 0.464169"/><geometry><sphere radius="0.007825"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="2.673981 1.321800 0.464169"/><geometry><sphere radius="0.007825"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.2247e-07" ixy="0" ixz="0" iyy="1.2247e-07" iyz="0" izz="1.2247e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.015971 -0.004502 0.013055" rpy="0.672923 0.658846 -1.951045"/><geometry><cylinder radius="0.007825" length="0.042225"/></geometry></visual>
    <collision><origin xyz="-0.015971 -0.004502 0.013055" rpy="0.672923 0.658846 -1.951045"/><geometry><cylinder radius="0.007825" length="0.042225"/></geometry></collision>
    <inertial><origin xyz="-0.015971 -0.004502 0.013055"/><mass value="0.01000"/><inertia ixx="7.1319e-06" ixy="0" ixz="0" iyy="7.1319e-06" iyz="0" izz="7.1319e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013436" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014398 0.014398 0.026872"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013436" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014398 0.014398 0.026872"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013436"/><mass value="0.01000"/><inertia ixx="7.2213e-07" ixy="0" ixz="0" iyy="7.2213e-07" iyz="0" izz="7.2213e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.002832 -0.001177 -0.004799" rpy="-2.920228 0.528230 -3.115386"/><geometry><cylinder radius="0.006573" length="0.011391"/></geometry></visual>
    <collision><origin xyz="0.002832 -0.001177 -0.004799" rpy="-2.920228 0.528230 -3.115386"/><geometry><cylinder radius="0.006573" length="0.011391"/></geometry></collision>
    <inertial><origin xyz="0.002832 -0.001177 -0.004799"/><mass value="0.01000"/><inertia ixx="5.1899e-07" ixy="0" ixz="0" iyy="5.1899e-07" iyz="0" izz="5.1899e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.126559 -0.204707 0.045208"/><geometry><sphere radius="0.007825"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.126559 -0.204707 0.045208"/><geometry><sphere radius="0.007825"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2247e-07" ixy="0" ixz="0" iyy="1.2247e-07" iyz="0" izz="1.2247e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.038776" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007825" length="0.077552"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038776" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007825" length="0.077552"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038776"/><mass value="0.01000"/><inertia ixx="2.4057e-05" ixy="0" ixz="0" iyy="2.4057e-05" iyz="0" izz="2.4057e-05"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.070306 -0.053058 0.031442" rpy="0.741336 0.815608 -2.763200"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.037687 -0.027696 0.046462" rpy="-0.274781 -0.000000 -2.204550"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.28295" upper="0.28295" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.209971 -1.322731 -1.897180"/>
    <axis xyz="-0.078721 0.043618 0.995942"/>
    <limit lower="-0.41548" upper="1.41339" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.050920 -0.012067 0.004553" rpy="0.272235 -1.480677 2.635623"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03006" upper="1.25303" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.61402" offset="0.33517"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.024391" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.002892 0.046680 0.046462" rpy="-1.925036 0.812652 1.182675"/>
    <axis xyz="0.571789 0.790359 0.219976"/>
    <limit lower="0.00000" upper="0.38416" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.930202 -0.541880 0.251534"/>
    <axis xyz="0.293469 0.734221 0.612205"/>
    <limit lower="-0.97798" upper="0.44325" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.031941 -0.009003 0.026109" rpy="0.672923 0.658846 -1.951045"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.25730" upper="0.12201" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.90014" offset="-0.32698"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.026872" rpy="-2.901148 -0.520474 3.043395"/>
    <axis xyz="-0.863404 -0.022632 -0.504006"/>
    <limit lower="-0.50251" upper="1.28329" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.18615" offset="0.07325"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.044431 -0.014604 0.046462" rpy="-0.163922 0.195144 1.811447"/>
    <axis xyz="0.195744 0.135206 -0.971290"/>
    <limit lower="-0.32810" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.126559 -0.204707 0.045208"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.27399" upper="1.35806" effort="2" velocity="4"/>
  </joint>
</robot>
