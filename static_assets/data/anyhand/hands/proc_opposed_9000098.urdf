<?xml version="1.0"?>
<robot name="proc_opposed_9000098">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.013297" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.082390 0.079644 0.026595"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013297" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.082390 0.079644 0.026595"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013297"/><mass value="0.30000"/><inertia ixx="2.0364e-04" ixy="0" ixz="0" iyy="2.0364e-04" iyz="0" izz="2.0364e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.012616" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008551" length="0.025231"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012616" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008551" length="0.025231"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012616"/><mass value="0.01000"/><inertia ixx="2.5464e-06" ixy="0" ixz="0" iyy="2.5464e-06" iyz="0" izz="2.5464e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.010476" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007867" length="0.020953"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.010476" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007867" length="0.020953"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.010476"/><mass value="0.01000"/><inertia ixx="1.7561e-06" ixy="0" ixz="0" iyy="1.7561e-06" iyz="0" izz="1.7561e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.006348 0.003905 -0.002715" rpy="2.348376 -1.061130 1.412450"/><geometry><box size="0.014365 0.014365 0.015864"/></geometry></visual>
    <collision><origin xyz="0.006348 0.003905 -0.002715" rpy="2.348376 -1.061130 1.412450"/><geometry><box size="0.014365 0.014365 0.015864"/></geometry></collision>
    <inertial><origin xyz="0.006348 0.003905 -0.002715"/><mass value="0.01000"/><inertia ixx="2.5167e-07" ixy="0" ixz="0" iyy="2.5167e-07" iyz="0" izz="2.5167e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.002634" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006498"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002634" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006498"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002634"/><mass value="0.01000"/><inertia ixx="1.6892e-07" ixy="0" ixz="0" iyy="1.6892e-07" iyz="0" izz="1.6892e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.002446 0.001823 -0.001974" rpy="2.145262 0.018099 -2.199428"/><geometry><sphere radius="0.007268"/></geometry></visual>
    <collision><origin xyz="-0.002446 0.001823 -0.001974" rpy="2.145262 0.018099 -2.199428"/><geometry><sphere radius="0.007268"/></geometry></collision>
    <inertial><origin xyz="-0.002446 0.001823 -0.001974"/><mass value="0.00400"/><inertia ixx="8.4519e-08" ixy="0" ixz="0" iyy="8.4519e-08" iyz="0" izz="8.4519e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.037234" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017101 0.017101 0.074468"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.037234" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017101 0.017101 0.074468"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.037234"/><mass value="0.01000"/><inertia ixx="5.5455e-06" ixy="0" ixz="0" iyy="5.5455e-06" iyz="0" izz="5.5455e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012171" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007867" length="0.024343"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012171" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007867" length="0.024343"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012171"/><mass value="0.01000"/><inertia ixx="2.3702e-06" ixy="0" ixz="0" iyy="2.3702e-06" iyz="0" izz="2.3702e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.009346 0.010047 0.009926" rpy="-0.061150 0.943187 0.746020"/><geometry><cylinder radius="0.008551" length="0.033871"/></geometry></visual>
    <collision><origin xyz="0.009346 0.010047 0.009926" rpy="-0.061150 0.943187 0.746020"/><geometry><cylinder radius="0.008551" length="0.033871"/></geometry></collision>
    <inertial><origin xyz="0.009346 0.010047 0.009926"/><mass value="0.01000"/><inertia ixx="4.5889e-06" ixy="0" ixz="0" iyy="4.5889e-06" iyz="0" izz="4.5889e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.006477 0.000078 -0.005115" rpy="-2.249454 -0.159795 1.686347"/><geometry><cylinder radius="0.007867" length="0.016506"/></geometry></visual>
    <collision><origin xyz="-0.006477 0.000078 -0.005115" rpy="-2.249454 -0.159795 1.686347"/><geometry><cylinder radius="0.007867" length="0.016506"/></geometry></collision>
    <inertial><origin xyz="-0.006477 0.000078 -0.005115"/><mass value="0.01000"/><inertia ixx="1.0899e-06" ixy="0" ixz="0" iyy="1.0899e-06" iyz="0" izz="1.0899e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 -0.000000 0.007068" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007183"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007068" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007183"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007068"/><mass value="0.01000"/><inertia ixx="2.0635e-07" ixy="0" ixz="0" iyy="2.0635e-07" iyz="0" izz="2.0635e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.028644 0.027271 0.037146" rpy="-0.239550 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.58538" upper="0.18064" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.025231" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66856" upper="-0.06856" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.020953" rpy="2.178278 -0.927735 1.442146"/>
    <axis xyz="0.076932 0.481783 0.872907"/>
    <limit lower="-0.13782" upper="0.84849" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.012696 0.007811 -0.005430" rpy="2.348376 -1.061130 1.412450"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01602" upper="0.62344" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.005268" rpy="2.396077 0.738553 -2.489992"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.028644 0.027271 0.037146" rpy="-0.175216 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.074468" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.024343" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.027271 0.037146" rpy="0.633827 -0.767621 2.213441"/>
    <axis xyz="0.431246 0.398553 -0.809434"/>
    <limit lower="-0.44484" upper="1.28223" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.018692 0.020093 0.019852" rpy="-2.099398 0.400282 -3.049452"/>
    <axis xyz="0.113825 -0.980676 -0.159115"/>
    <limit lower="-0.95958" upper="0.19090" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.012953 0.000156 -0.010230" rpy="-2.249454 -0.159795 1.686347"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79582" upper="0.03083" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="0.63161" offset="-0.13974"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.014135" rpy="-2.893937 0.614270 -0.931324"/>
  </joint>
</robot>
