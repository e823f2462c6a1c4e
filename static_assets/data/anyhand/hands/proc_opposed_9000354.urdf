<?xml version="1.0"?>
<robot name="proc_opposed_9000354">
  <link name="palm">
    <visual><origin xyz="0.004738 0.010774 -0.005155" rpy="-2.166115 -0.773644 0.027726"/><geometry><box size="0.050823 0.071062 0.025698"/></geometry></visual>
    <collision><origin xyz="0.004738 0.010774 -0.005155" rpy="-2.166115 -0.773644 0.027726"/><geometry><box size="0.050823 0.071062 0.025698"/></geometry></collision>
    <inertial><origin xyz="0.004738 0.010774 -0.005155"/><mass value="0.30000"/><inertia ixx="1.5149e-04" ixy="0" ixz="0" iyy="1.5149e-04" iyz="0" izz="1.5149e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010410"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010410"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1672e-07" ixy="0" ixz="0" iyy="2.1672e-07" iyz="0" izz="2.1672e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.027337" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020819 0.020819 0.054673"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027337" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020819 0.020819 0.054673"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027337"/><mass value="0.01000"/><inertia ixx="2.9892e-06" ixy="0" ixz="0" iyy="2.9892e-06" iyz="0" izz="2.9892e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008909" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009577" length="0.017818"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008909" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009577" length="0.017818"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008909"/><mass value="0.01000"/><inertia ixx="1.2700e-06" ixy="0" ixz="0" iyy="1.2700e-06" iyz="0" izz="1.2700e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.324426 -0.010700 1.987245"/><geometry><sphere radius="0.010410"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.324426 -0.010700 1.987245"/><geometry><sphere radius="0.010410"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1672e-07" ixy="0" ixz="0" iyy="2.1672e-07" iyz="0" izz="2.1672e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.013466 -0.004370 -0.007133" rpy="-2.475996 0.961749 1.077333"/><geometry><cylinder radius="0.010410" length="0.031706"/></geometry></visual>
    <collision><origin xyz="-0.013466 -0.004370 -0.007133" rpy="-2.475996 0.961749 1.077333"/><geometry><cylinder radius="0.010410" length="0.031706"/></geometry></collision>
    <inertial><origin xyz="-0.013466 -0.004370 -0.007133"/><mass value="0.01000"/><inertia ixx="4.0211e-06" ixy="0" ixz="0" iyy="4.0211e-06" iyz="0" izz="4.0211e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012343" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009577" length="0.024686"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012343" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009577" length="0.024686"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012343"/><mass value="0.01000"/><inertia ixx="2.4375e-06" ixy="0" ixz="0" iyy="2.4375e-06" iyz="0" izz="2.4375e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.007804 -0.001934 0.000009" rpy="-1.569235 -0.815460 1.812559"/><geometry><box size="0.017488 0.017488 0.016080"/></geometry></visual>
    <collision><origin xyz="-0.007804 -0.001934 0.000009" rpy="-1.569235 -0.815460 1.812559"/><geometry><box size="0.017488 0.017488 0.016080"/></geometry></collision>
    <inertial><origin xyz="-0.007804 -0.001934 0.000009"/><mass value="0.01000"/><inertia ixx="3.0584e-07" ixy="0" ixz="0" iyy="3.0584e-07" iyz="0" izz="3.0584e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.004429" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007911"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004429" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007911"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004429"/><mass value="0.01000"/><inertia ixx="2.5036e-07" ixy="0" ixz="0" iyy="2.5036e-07" iyz="0" izz="2.5036e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.026595 0.020453 -0.027798" rpy="-2.169881 -0.773644 0.027726"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.26724" upper="0.26724" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.054673" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.001508 0.043455 -0.002777" rpy="-0.686809 -0.550962 1.534996"/>
    <axis xyz="-0.663924 -0.301673 0.684251"/>
    <limit lower="-0.26724" upper="0.26724" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.468116 -1.153755 2.857161"/>
    <axis xyz="0.270985 0.503835 -0.820194"/>
    <limit lower="-0.19900" upper="0.68842" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.026932 -0.008740 -0.014267" rpy="-2.475996 0.961749 1.077333"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03498" upper="0.88186" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.92047" offset="0.19819"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.024686" rpy="-1.566346 1.327895 -2.321813"/>
    <axis xyz="-0.164127 0.665596 0.728041"/>
    <limit lower="-0.17328" upper="0.94839" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.15128" offset="0.10583"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.015608 -0.003867 0.000017" rpy="-1.569235 -0.815460 1.812559"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63600" upper="0.31333" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.95708" offset="0.07287"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.008859" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
