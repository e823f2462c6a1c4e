<?xml version="1.0"?>
<robot name="proc_opposed_9000169">
  <link name="palm">
    <visual><origin xyz="0.003804 0.008128 -0.022114" rpy="2.867437 -0.274502 1.936859"/><geometry><box size="0.045965 0.078377 0.047730"/></geometry></visual>
    <collision><origin xyz="0.003804 0.008128 -0.022114" rpy="2.867437 -0.274502 1.936859"/><geometry><box size="0.045965 0.078377 0.047730"/></geometry></collision>
    <inertial><origin xyz="0.003804 0.008128 -0.022114"/><mass value="0.30000"/><inertia ixx="1.8429e-04" ixy="0" ixz="0" iyy="1.8429e-04" iyz="0" izz="1.8429e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.002359 -0.016042 0.008793" rpy="1.068815 0.135949 -0.220278"/><geometry><box size="0.019964 0.019964 0.036891"/></geometry></visual>
    <collision><origin xyz="-0.002359 -0.016042 0.008793" rpy="1.068815 0.135949 -0.220278"/><geometry><box size="0.019964 0.019964 0.036891"/></geometry></collision>
    <inertial><origin xyz="-0.002359 -0.016042 0.008793"/><mass value="0.01000"/><inertia ixx="1.3609e-06" ixy="0" ixz="0" iyy="1.3609e-06" iyz="0" izz="1.3609e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005316 -0.009496 0.008510" rpy="0.544461 -0.766800 1.363659"/><geometry><box size="0.018367 0.018367 0.027630"/></geometry></visual>
    <collision><origin xyz="0.005316 -0.009496 0.008510" rpy="0.544461 -0.766800 1.363659"/><geometry><box size="0.018367 0.018367 0.027630"/></geometry></collision>
    <inertial><origin xyz="0.005316 -0.009496 0.008510"/><mass value="0.01000"/><inertia ixx="7.6344e-07" ixy="0" ixz="0" iyy="7.6344e-07" iyz="0" izz="7.6344e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.021708" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009982" length="0.043416"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.021708" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009982" length="0.043416"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.021708"/><mass value="0.01000"/><inertia ixx="7.5399e-06" ixy="0" ixz="0" iyy="7.5399e-06" iyz="0" izz="7.5399e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.006526 -0.005276 -0.018071" rpy="-2.897817 -0.363649 -3.071951"/><geometry><cylinder radius="0.009183" length="0.039849"/></geometry></visual>
    <collision><origin xyz="-0.006526 -0.005276 -0.018071" rpy="-2.897817 -0.363649 -3.071951"/><geometry><cylinder radius="0.009183" length="0.039849"/></geometry></collision>
    <inertial><origin xyz="-0.006526 -0.005276 -0.018071"/><mass value="0.01000"/><inertia ixx="6.3517e-06" ixy="0" ixz="0" iyy="6.3517e-06" iyz="0" izz="6.3517e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.032838 0.027294 -0.048761" rpy="1.735663 -0.473971 1.760135"/>
    <axis xyz="-0.966833 0.216485 0.135531"/>
    <limit lower="-1.35035" upper="0.31838" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.004719 -0.032084 0.017587" rpy="-0.832894 0.678834 -1.709279"/>
    <axis xyz="0.148102 0.704741 0.693834"/>
    <limit lower="-0.17094" upper="1.38590" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.010633 -0.018992 0.017021" rpy="0.544461 -0.766800 1.363659"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.013802 0.013377 -0.061899" rpy="-2.883933 0.274502 -1.204734"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.35842" upper="1.12901" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.043416" rpy="-2.857525 0.333697 -2.978760"/>
    <axis xyz="-0.932340 -0.065035 0.355687"/>
    <limit lower="-0.26809" upper="1.44137" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.08205" offset="0.16974"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.013052 -0.010552 -0.036142" rpy="-2.897817 -0.363649 -3.071951"/>
  </joint>
</robot>
