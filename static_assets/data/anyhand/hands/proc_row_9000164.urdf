<?xml version="1.0"?>
<robot name="proc_row_9000164">
  <link name="palm">
    <visual><origin xyz="-0.032802 0.007165 0.006884" rpy="-0.153237 -1.366122 -0.058599"/><geometry><box size="0.073450 0.028114 0.068548"/></geometry></visual>
    <collision><origin xyz="-0.032802 0.007165 0.006884" rpy="-0.153237 -1.366122 -0.058599"/><geometry><box size="0.073450 0.028114 0.068548"/></geometry></collision>
    <inertial><origin xyz="-0.032802 0.007165 0.006884"/><mass value="0.30000"/><inertia ixx="1.6185e-04" ixy="0" ixz="0" iyy="1.6185e-04" iyz="0" izz="1.6185e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009505"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009505"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8069e-07" ixy="0" ixz="0" iyy="1.8069e-07" iyz="0" izz="1.8069e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.026317" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009505" length="0.052633"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026317" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009505" length="0.052633"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026317"/><mass value="0.01000"/><inertia ixx="1.1081e-05" ixy="0" ixz="0" iyy="1.1081e-05" iyz="0" izz="1.1081e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.013336 0.000785 -0.007173" rpy="-2.063667 -0.019983 -1.501254"/><geometry><cylinder radius="0.008745" length="0.030327"/></geometry></visual>
    <collision><origin xyz="0.013336 0.000785 -0.007173" rpy="-2.063667 -0.019983 -1.501254"/><geometry><cylinder radius="0.008745" length="0.030327"/></geometry></collision>
    <inertial><origin xyz="0.013336 0.000785 -0.007173"/><mass value="0.01000"/><inertia ixx="3.6789e-06" ixy="0" ixz="0" iyy="3.6789e-06" iyz="0" izz="3.6789e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.014586 0.021354 -0.009501" rpy="-2.578075 -1.150609 0.366149"/><geometry><cylinder radius="0.008641" length="0.055100"/></geometry></visual>
    <collision><origin xyz="0.014586 0.021354 -0.009501" rpy="-2.578075 -1.150609 0.366149"/><geometry><cylinder radius="0.008641" length="0.055100"/></geometry></collision>
    <inertial><origin xyz="0.014586 0.021354 -0.009501"/><mass value="0.01000"/><inertia ixx="1.2144e-05" ixy="0" ixz="0" iyy="1.2144e-05" iyz="0" izz="1.2144e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018857" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007950" length="0.037714"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018857" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007950" length="0.037714"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018857"/><mass value="0.01000"/><inertia ixx="5.6892e-06" ixy="0" ixz="0" iyy="5.6892e-06" iyz="0" izz="5.6892e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022387" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008641" length="0.044775"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022387" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008641" length="0.044775"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022387"/><mass value="0.01000"/><inertia ixx="8.0191e-06" ixy="0" ixz="0" iyy="8.0191e-06" iyz="0" izz="8.0191e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000990 -0.019531 0.002620" rpy="0.584311 1.410893 -1.031228"/><geometry><cylinder radius="0.007950" length="0.039462"/></geometry></visual>
    <collision><origin xyz="-0.000990 -0.019531 0.002620" rpy="0.584311 1.410893 -1.031228"/><geometry><cylinder radius="0.007950" length="0.039462"/></geometry></collision>
    <inertial><origin xyz="-0.000990 -0.019531 0.002620"/><mass value="0.01000"/><inertia ixx="6.2291e-06" ixy="0" ixz="0" iyy="6.2291e-06" iyz="0" izz="6.2291e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.037388" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008641" length="0.074775"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037388" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008641" length="0.074775"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037388"/><mass value="0.01000"/><inertia ixx="2.2365e-05" ixy="0" ixz="0" iyy="2.2365e-05" iyz="0" izz="2.2365e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.016770 0.018044 0.003695" rpy="-1.724034 -1.366122 -0.058599"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.028955 -0.001578 -0.048680" rpy="3.141593 -0.436724 3.141593"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.60254" upper="0.60254" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01234" upper="1.15607" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.052633" rpy="3.032560 -1.074823 -1.424288"/>
    <axis xyz="-0.069472 0.997384 -0.019981"/>
    <limit lower="-1.59579" upper="-0.07479" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.026673 0.001570 -0.014347" rpy="-2.063667 -0.019983 -1.501254"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.021676 -0.058624 -0.019410" rpy="-1.911442 -0.860295 -0.921329"/>
    <axis xyz="-0.380891 -0.146048 -0.913013"/>
    <limit lower="-1.39676" upper="-0.04833" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.029172 0.042707 -0.019002" rpy="-2.578075 -1.150609 0.366149"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.72624" upper="-0.38701" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.91901" offset="-0.39260"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.037714" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.058624 -0.017220" rpy="1.570796 -0.000000 -0.057451"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18445" upper="0.08482" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.044775" rpy="-1.437427 0.050216 1.488798"/>
    <axis xyz="-0.081803 0.136602 0.987243"/>
    <limit lower="-1.33084" upper="0.20202" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.12889" offset="0.05627"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.001981 -0.039063 0.005241" rpy="0.584311 1.410893 -1.031228"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.021676 -0.058624 -0.015430" rpy="1.570796 -0.000000 -0.000414"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09322" upper="1.12920" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.074775" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
