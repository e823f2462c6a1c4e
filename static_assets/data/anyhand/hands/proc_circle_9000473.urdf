<?xml version="1.0"?>
<robot name="proc_circle_9000473">
  <link name="post">
    <visual><origin xyz="0.004351 0.077483 -0.027790" rpy="1.919904 0.170035 -3.136173"/><geometry><cylinder radius="0.017828" length="0.164862"/></geometry></visual>
    <collision><origin xyz="0.004351 0.077483 -0.027790" rpy="1.919904 0.170035 -3.136173"/><geometry><cylinder radius="0.017828" length="0.164862"/></geometry></collision>
    <inertial><origin xyz="0.004351 0.077483 -0.027790"/><mass value="0.50000"/><inertia ixx="5.4359e-03" ixy="0" ixz="0" iyy="5.4359e-03" iyz="0" izz="5.4359e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010328" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.052625" length="0.020655"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010328" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.052625" length="0.020655"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010328"/><mass value="0.30000"/><inertia ixx="3.3233e-04" ixy="0" ixz="0" iyy="3.3233e-04" iyz="0" izz="3.3233e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007235"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007235"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0470e-07" ixy="0" ixz="0" iyy="1.0470e-07" iyz="0" izz="1.0470e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017804" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007235" length="0.035607"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017804" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007235" length="0.035607"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017804"/><mass value="0.01000"/><inertia ixx="5.0714e-06" ixy="0" ixz="0" iyy="5.0714e-06" iyz="0" izz="5.0714e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.007120 -0.014112 0.005266" rpy="-1.219817 -0.404234 -2.817352"/><geometry><box size="0.013313 0.013313 0.033321"/></geometry></visual>
    <collision><origin xyz="0.007120 -0.014112 0.005266" rpy="-1.219817 -0.404234 -2.817352"/><geometry><box size="0.013313 0.013313 0.033321"/></geometry></collision>
    <inertial><origin xyz="0.007120 -0.014112 0.005266"/><mass value="0.01000"/><inertia ixx="1.1103e-06" ixy="0" ixz="0" iyy="1.1103e-06" iyz="0" izz="1.1103e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007235"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007235"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0470e-07" ixy="0" ixz="0" iyy="1.0470e-07" iyz="0" izz="1.0470e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.020074" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007235" length="0.040148"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020074" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007235" length="0.040148"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020074"/><mass value="0.01000"/><inertia ixx="6.4474e-06" ixy="0" ixz="0" iyy="6.4474e-06" iyz="0" izz="6.4474e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016916" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006656" length="0.033832"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016916" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006656" length="0.033832"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016916"/><mass value="0.01000"/><inertia ixx="4.5785e-06" ixy="0" ixz="0" iyy="4.5785e-06" iyz="0" izz="4.5785e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005787" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006078" length="0.011573"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005787" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006078" length="0.011573"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005787"/><mass value="0.01000"/><inertia ixx="5.3576e-07" ixy="0" ixz="0" iyy="5.3576e-07" iyz="0" izz="5.3576e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.004559" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010998 0.010998 0.009117"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004559" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010998 0.010998 0.009117"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004559"/><mass value="0.01000"/><inertia ixx="1.2095e-07" ixy="0" ixz="0" iyy="1.2095e-07" iyz="0" izz="1.2095e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000106 -0.001880 0.000674" rpy="0.465197 1.184012 -1.130235"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.032293 0.022554 0.029891" rpy="-0.009646 -0.000000 0.961140"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.48040" upper="0.48040" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.035607" rpy="-1.213607 -0.441558 -2.872273"/>
    <axis xyz="0.871496 0.292912 -0.393315"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.034329 -0.019316 0.029891" rpy="-0.146693 0.000000 -2.083313"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.48030" upper="0.48030" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.68821" upper="0.38168" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.040148" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.53585" upper="0.06629" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.033832" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.61869" upper="-0.01869" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.011573" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.61138" upper="-0.01613" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.82542" offset="-0.05070"/>
  </joint>
</robot>
