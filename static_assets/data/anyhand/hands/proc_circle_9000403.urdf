<?xml version="1.0"?>
<robot name="proc_circle_9000403">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017360" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.058840" length="0.034721"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017360" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.058840" length="0.034721"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017360"/><mass value="0.30000"/><inertia ixx="4.1546e-04" ixy="0" ixz="0" iyy="4.1546e-04" iyz="0" izz="4.1546e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.504337 0.167887 -1.470924"/><geometry><sphere radius="0.009183"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.504337 0.167887 -1.470924"/><geometry><sphere radius="0.009183"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6865e-07" ixy="0" ixz="0" iyy="1.6865e-07" iyz="0" izz="1.6865e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.027889" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009183" length="0.055778"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.027889" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009183" length="0.055778"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.027889"/><mass value="0.01000"/><inertia ixx="1.2445e-05" ixy="0" ixz="0" iyy="1.2445e-05" iyz="0" izz="1.2445e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.014591 -0.016518 0.006759" rpy="1.218981 0.553256 -0.914076"/><geometry><cylinder radius="0.008448" length="0.046106"/></geometry></visual>
    <collision><origin xyz="-0.014591 -0.016518 0.006759" rpy="1.218981 0.553256 -0.914076"/><geometry><cylinder radius="0.008448" length="0.046106"/></geometry></collision>
    <inertial><origin xyz="-0.014591 -0.016518 0.006759"/><mass value="0.01000"/><inertia ixx="8.5032e-06" ixy="0" ixz="0" iyy="8.5032e-06" iyz="0" izz="8.5032e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009183"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009183"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6865e-07" ixy="0" ixz="0" iyy="1.6865e-07" iyz="0" izz="1.6865e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.021560 0.008421 0.003800" rpy="1.372534 0.604850 -2.056912"/><geometry><cylinder radius="0.009183" length="0.046912"/></geometry></visual>
    <collision><origin xyz="-0.021560 0.008421 0.003800" rpy="1.372534 0.604850 -2.056912"/><geometry><cylinder radius="0.009183" length="0.046912"/></geometry></collision>
    <inertial><origin xyz="-0.021560 0.008421 0.003800"/><mass value="0.01000"/><inertia ixx="8.8031e-06" ixy="0" ixz="0" iyy="8.8031e-06" iyz="0" izz="8.8031e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.017282 -0.001259 0.003153" rpy="-1.382707 0.293393 -1.588513"/><geometry><cylinder radius="0.008448" length="0.035225"/></geometry></visual>
    <collision><origin xyz="0.017282 -0.001259 0.003153" rpy="-1.382707 0.293393 -1.588513"/><geometry><cylinder radius="0.008448" length="0.035225"/></geometry></collision>
    <inertial><origin xyz="0.017282 -0.001259 0.003153"/><mass value="0.01000"/><inertia ixx="4.9633e-06" ixy="0" ixz="0" iyy="4.9633e-06" iyz="0" izz="4.9633e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.029641 -0.032053 0.045904" rpy="-0.255559 0.720564 -2.448321"/>
    <axis xyz="0.466232 0.193746 -0.863186"/>
    <limit lower="-0.25696" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.504337 0.167887 -1.470924"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.42560" upper="1.00545" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.055778" rpy="-1.182400 0.685341 0.835321"/>
    <axis xyz="-0.519444 0.673847 0.525461"/>
    <limit lower="-1.45614" upper="0.28105" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.14405" offset="-0.25586"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.029182 -0.033037 0.013518" rpy="1.218981 0.553256 -0.914076"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.028410 0.033149 0.045904" rpy="-0.127066 0.000000 -0.708561"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.25696" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.146867 1.165945 -2.920666"/>
    <axis xyz="-0.384309 -0.727294 -0.568639"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.043120 0.016842 0.007601" rpy="2.210601 -0.329382 2.871673"/>
    <axis xyz="-0.016959 -0.957118 -0.289202"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.034565 -0.002518 0.006305" rpy="2.658833 0.915699 0.743389"/>
  </joint>
</robot>
