<?xml version="1.0"?>
<robot name="proc_row_9000093">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.010384 0.004645 0.028144" rpy="0.361756 -0.132065 2.326266"/><geometry><box size="0.065304 0.033861 0.060711"/></geometry></visual>
    <collision><origin xyz="0.010384 0.004645 0.028144" rpy="0.361756 -0.132065 2.326266"/><geometry><box size="0.065304 0.033861 0.060711"/></geometry></collision>
    <inertial><origin xyz="0.010384 0.004645 0.028144"/><mass value="0.30000"/><inertia ixx="1.2794e-04" ixy="0" ixz="0" iyy="1.2794e-04" iyz="0" izz="1.2794e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009745"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009745"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8991e-07" ixy="0" ixz="0" iyy="1.8991e-07" iyz="0" izz="1.8991e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.016571" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009745" length="0.033142"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016571" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009745" length="0.033142"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016571"/><mass value="0.01000"/><inertia ixx="4.3936e-06" ixy="0" ixz="0" iyy="4.3936e-06" iyz="0" izz="4.3936e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.003704 -0.005797 0.010241" rpy="-0.437122 -0.412249 1.864198"/><geometry><cylinder radius="0.008965" length="0.024674"/></geometry></visual>
    <collision><origin xyz="-0.003704 -0.005797 0.010241" rpy="-0.437122 -0.412249 1.864198"/><geometry><cylinder radius="0.008965" length="0.024674"/></geometry></collision>
    <inertial><origin xyz="-0.003704 -0.005797 0.010241"/><mass value="0.01000"/><inertia ixx="2.4352e-06" ixy="0" ixz="0" iyy="2.4352e-06" iyz="0" izz="2.4352e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.001812 0.010243 0.005170" rpy="0.893532 0.781029 2.451333"/><geometry><sphere radius="0.011616"/></geometry></visual>
    <collision><origin xyz="0.001812 0.010243 0.005170" rpy="0.893532 0.781029 2.451333"/><geometry><sphere radius="0.011616"/></geometry></collision>
    <inertial><origin xyz="0.001812 0.010243 0.005170"/><mass value="0.01000"/><inertia ixx="5.3968e-07" ixy="0" ixz="0" iyy="5.3968e-07" iyz="0" izz="5.3968e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017192" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008859" length="0.034383"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017192" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008859" length="0.034383"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017192"/><mass value="0.01000"/><inertia ixx="4.7289e-06" ixy="0" ixz="0" iyy="4.7289e-06" iyz="0" izz="4.7289e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015020" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016300 0.016300 0.030040"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015020" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016300 0.016300 0.030040"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015020"/><mass value="0.01000"/><inertia ixx="9.0242e-07" ixy="0" ixz="0" iyy="9.0242e-07" iyz="0" izz="9.0242e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.005705 -0.003306 -0.002931" rpy="-2.420254 0.999275 -2.859088"/><geometry><sphere radius="0.007441"/></geometry></visual>
    <collision><origin xyz="0.005705 -0.003306 -0.002931" rpy="-2.420254 0.999275 -2.859088"/><geometry><sphere radius="0.007441"/></geometry></collision>
    <inertial><origin xyz="0.005705 -0.003306 -0.002931"/><mass value="0.01000"/><inertia ixx="2.2149e-07" ixy="0" ixz="0" iyy="2.2149e-07" iyz="0" izz="2.2149e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.015885 0.014522 -0.008742" rpy="2.458222 -1.064098 1.490436"/><geometry><box size="0.017717 0.017717 0.046461"/></geometry></visual>
    <collision><origin xyz="0.015885 0.014522 -0.008742" rpy="2.458222 -1.064098 1.490436"/><geometry><box size="0.017717 0.017717 0.046461"/></geometry></collision>
    <inertial><origin xyz="0.015885 0.014522 -0.008742"/><mass value="0.01000"/><inertia ixx="2.1586e-06" ixy="0" ixz="0" iyy="2.1586e-06" iyz="0" izz="2.1586e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011543" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008150" length="0.023085"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011543" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008150" length="0.023085"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011543"/><mass value="0.01000"/><inertia ixx="2.1317e-06" ixy="0" ixz="0" iyy="2.1317e-06" iyz="0" izz="2.1317e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009635" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014883 0.014883 0.019270"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009635" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014883 0.014883 0.019270"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009635"/><mass value="0.01000"/><inertia ixx="3.7133e-07" ixy="0" ixz="0" iyy="3.7133e-07" iyz="0" izz="3.7133e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000485 -0.003611 0.000950" rpy="-1.275573 0.521291 -3.124716"/><geometry><sphere radius="0.007530"/></geometry></visual>
    <collision><origin xyz="-0.000485 -0.003611 0.000950" rpy="-1.275573 0.521291 -3.124716"/><geometry><sphere radius="0.007530"/></geometry></collision>
    <inertial><origin xyz="-0.000485 -0.003611 0.000950"/><mass value="0.00400"/><inertia ixx="9.0718e-08" ixy="0" ixz="0" iyy="9.0718e-08" iyz="0" izz="9.0718e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.037425 -0.032921 0.006107" rpy="-0.385340 0.040819 1.640746"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.047282 0.004932 -0.001447" rpy="-1.895273 -0.209304 -1.703552"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.90423" upper="0.90423" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05502" upper="0.93949" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.033142" rpy="-0.515131 0.304966 -1.852299"/>
    <axis xyz="0.264981 -0.877068 -0.400671"/>
    <limit lower="-0.93489" upper="-0.01184" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.007409 -0.011595 0.020481" rpy="1.701961 -0.230994 -0.505866"/>
    <axis xyz="-0.547613 0.452204 -0.704010"/>
    <limit lower="0.09580" upper="0.91663" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.78093" offset="0.13655"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.038122 -0.000310 0.063181" rpy="0.361375 -0.124243 2.329248"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.35777" upper="0.01769" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.034383" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08814" upper="0.97960" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.030040" rpy="-2.296142 -0.911855 2.583789"/>
    <axis xyz="0.519470 0.150786 0.841079"/>
    <limit lower="-0.95617" upper="0.12077" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.011410 -0.006612 -0.005862" rpy="-2.420254 0.999275 -2.859088"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.016066 0.027646 0.066705" rpy="1.757756 -1.100343 -2.135045"/>
    <axis xyz="0.038956 0.483727 0.874352"/>
    <limit lower="-0.17842" upper="0.77931" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.031770 0.029045 -0.017484" rpy="2.458222 -1.064098 1.490436"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81026" upper="0.07420" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.023085" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.24774" upper="-0.04343" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.019270" rpy="-1.313543 0.129087 2.634846"/>
  </joint>
</robot>
