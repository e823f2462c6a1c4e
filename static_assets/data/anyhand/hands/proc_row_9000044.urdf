<?xml version="1.0"?>
<robot name="proc_row_9000044">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.091281" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013111" length="0.182561"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.091281" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013111" length="0.182561"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.091281"/><mass value="0.50000"/><inertia ixx="6.6657e-03" ixy="0" ixz="0" iyy="6.6657e-03" iyz="0" izz="6.6657e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.011794 0.016139 0.025965" rpy="-0.105694 -0.648757 -2.028084"/><geometry><cylinder radius="0.047949" length="0.065537"/></geometry></visual>
    <collision><origin xyz="0.011794 0.016139 0.025965" rpy="-0.105694 -0.648757 -2.028084"/><geometry><cylinder radius="0.047949" length="0.065537"/></geometry></collision>
    <inertial><origin xyz="0.011794 0.016139 0.025965"/><mass value="0.30000"/><inertia ixx="5.1541e-04" ixy="0" ixz="0" iyy="5.1541e-04" iyz="0" izz="5.1541e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.023373" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016761 0.016761 0.046746"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023373" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016761 0.016761 0.046746"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023373"/><mass value="0.01000"/><inertia ixx="2.1852e-06" ixy="0" ixz="0" iyy="2.1852e-06" iyz="0" izz="2.1852e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000598 0.002335 -0.020700" rpy="-3.123210 0.114450 -1.160347"/><geometry><cylinder radius="0.007710" length="0.041680"/></geometry></visual>
    <collision><origin xyz="-0.000598 0.002335 -0.020700" rpy="-3.123210 0.114450 -1.160347"/><geometry><cylinder radius="0.007710" length="0.041680"/></geometry></collision>
    <inertial><origin xyz="-0.000598 0.002335 -0.020700"/><mass value="0.01000"/><inertia ixx="6.9488e-06" ixy="0" ixz="0" iyy="6.9488e-06" iyz="0" izz="6.9488e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007619"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007619"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1609e-07" ixy="0" ixz="0" iyy="1.1609e-07" iyz="0" izz="1.1609e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.043498" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007619" length="0.086997"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.043498" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007619" length="0.086997"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.043498"/><mass value="0.01000"/><inertia ixx="3.0274e-05" ixy="0" ixz="0" iyy="3.0274e-05" iyz="0" izz="3.0274e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.836084 -0.127579 2.219238"/><geometry><sphere radius="0.007619"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.836084 -0.127579 2.219238"/><geometry><sphere radius="0.007619"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1609e-07" ixy="0" ixz="0" iyy="1.1609e-07" iyz="0" izz="1.1609e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019397" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015237 0.015237 0.038794"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019397" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015237 0.015237 0.038794"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019397"/><mass value="0.01000"/><inertia ixx="1.5050e-06" ixy="0" ixz="0" iyy="1.5050e-06" iyz="0" izz="1.5050e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013552" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014018 0.014018 0.027103"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013552" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014018 0.014018 0.027103"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013552"/><mass value="0.01000"/><inertia ixx="7.3460e-07" ixy="0" ixz="0" iyy="7.3460e-07" iyz="0" izz="7.3460e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.006033 -0.004081 -0.002747" rpy="1.946261 -0.275785 0.869125"/><geometry><sphere radius="0.007785"/></geometry></visual>
    <collision><origin xyz="0.006033 -0.004081 -0.002747" rpy="1.946261 -0.275785 0.869125"/><geometry><sphere radius="0.007785"/></geometry></collision>
    <inertial><origin xyz="0.006033 -0.004081 -0.002747"/><mass value="0.01000"/><inertia ixx="2.4241e-07" ixy="0" ixz="0" iyy="2.4241e-07" iyz="0" izz="2.4241e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003238" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006476"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003238" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006476"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003238"/><mass value="0.00400"/><inertia ixx="6.7098e-08" ixy="0" ixz="0" iyy="6.7098e-08" iyz="0" izz="6.7098e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007619"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007619"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1609e-07" ixy="0" ixz="0" iyy="1.1609e-07" iyz="0" izz="1.1609e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.022996 0.009568 0.031005" rpy="-0.393723 -0.565741 0.265020"/><geometry><box size="0.015237 0.015237 0.079540"/></geometry></visual>
    <collision><origin xyz="-0.022996 0.009568 0.031005" rpy="-0.393723 -0.565741 0.265020"/><geometry><box size="0.015237 0.015237 0.079540"/></geometry></collision>
    <inertial><origin xyz="-0.022996 0.009568 0.031005"/><mass value="0.01000"/><inertia ixx="6.3266e-06" ixy="0" ixz="0" iyy="6.3266e-06" iyz="0" izz="6.3266e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005428 0.002947 -0.012283" rpy="-2.874453 0.386396 0.130652"/><geometry><cylinder radius="0.007009" length="0.027497"/></geometry></visual>
    <collision><origin xyz="-0.005428 0.002947 -0.012283" rpy="-2.874453 0.386396 0.130652"/><geometry><cylinder radius="0.007009" length="0.027497"/></geometry></collision>
    <inertial><origin xyz="-0.005428 0.002947 -0.012283"/><mass value="0.01000"/><inertia ixx="3.0243e-06" ixy="0" ixz="0" iyy="3.0243e-06" iyz="0" izz="3.0243e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.219908 -1.202700 0.941536"/>
    <axis xyz="0.211783 0.926142 -0.312106"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.040883 0.019138 0.029047" rpy="-3.004710 0.423574 -0.812364"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.048510 -0.014111 0.011548" rpy="-1.676490 -0.648757 -2.028084"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.042868 -0.001550 -0.113498" rpy="3.141593 -0.764150 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08491" upper="1.41972" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.046746" rpy="3.029278 0.028710 -1.163014"/>
    <axis xyz="-0.396411 0.910943 0.114201"/>
    <limit lower="-1.10131" upper="0.15064" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.001196 0.004669 -0.041400" rpy="-3.123210 0.114450 -1.160347"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.025431 -0.055494 -0.056515" rpy="1.570796 -0.000000 -0.096813"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.33132" upper="0.33132" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.45040" upper="0.17077" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.086997" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.055494 -0.052357" rpy="-0.578017 0.497564 -2.339739"/>
    <axis xyz="-0.477287 -0.480116 0.735993"/>
    <limit lower="-0.20794" upper="0.20794" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.836084 -0.127579 2.219238"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06753" upper="0.66824" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.038794" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79164" upper="0.04406" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.027103" rpy="-2.163195 -0.886737 0.185493"/>
    <axis xyz="-0.621103 -0.734903 -0.272302"/>
    <limit lower="-0.82406" upper="0.12401" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.012067 -0.008162 -0.005494" rpy="1.946261 -0.275785 0.869125"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.025431 -0.055494 -0.052506" rpy="1.570796 -0.000000 0.051534"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.20775" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.299316 0.616555 -0.053251"/>
    <axis xyz="-0.814719 -0.221118 -0.536041"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.045992 0.019135 0.062009" rpy="2.554018 -0.176684 0.136175"/>
    <axis xyz="-0.918379 -0.120675 0.376852"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.010855 0.005895 -0.024566" rpy="0.874078 0.816742 -0.157577"/>
  </joint>
</robot>
