<?xml version="1.0"?>
<robot name="proc_row_9000132">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.044176" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062619 0.019270 0.088351"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.044176" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062619 0.019270 0.088351"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.044176"/><mass value="0.30000"/><inertia ixx="2.3418e-04" ixy="0" ixz="0" iyy="2.3418e-04" iyz="0" izz="2.3418e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.011857 0.004843 -0.029282" rpy="-3.088381 0.409063 -0.254636"/><geometry><cylinder radius="0.009957" length="0.063921"/></geometry></visual>
    <collision><origin xyz="-0.011857 0.004843 -0.029282" rpy="-3.088381 0.409063 -0.254636"/><geometry><cylinder radius="0.009957" length="0.063921"/></geometry></collision>
    <inertial><origin xyz="-0.011857 0.004843 -0.029282"/><mass value="0.01000"/><inertia ixx="1.6344e-05" ixy="0" ixz="0" iyy="1.6344e-05" iyz="0" izz="1.6344e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.006342 -0.004997 0.009235" rpy="0.708542 -0.130740 1.054389"/><geometry><sphere radius="0.012267"/></geometry></visual>
    <collision><origin xyz="0.006342 -0.004997 0.009235" rpy="0.708542 -0.130740 1.054389"/><geometry><sphere radius="0.012267"/></geometry></collision>
    <inertial><origin xyz="0.006342 -0.004997 0.009235"/><mass value="0.01000"/><inertia ixx="6.0194e-07" ixy="0" ixz="0" iyy="6.0194e-07" iyz="0" izz="6.0194e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.075783 0.146379 -2.586768"/><geometry><sphere radius="0.009052"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.075783 0.146379 -2.586768"/><geometry><sphere radius="0.009052"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6387e-07" ixy="0" ixz="0" iyy="1.6387e-07" iyz="0" izz="1.6387e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016846" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009052" length="0.033692"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016846" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009052" length="0.033692"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016846"/><mass value="0.01000"/><inertia ixx="4.5407e-06" ixy="0" ixz="0" iyy="4.5407e-06" iyz="0" izz="4.5407e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015518" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008328" length="0.031035"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015518" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008328" length="0.031035"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015518"/><mass value="0.01000"/><inertia ixx="3.8528e-06" ixy="0" ixz="0" iyy="3.8528e-06" iyz="0" izz="3.8528e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.005269 -0.003486 -0.003050" rpy="-2.945988 -1.111664 -0.802048"/><geometry><box size="0.015207 0.015207 0.014031"/></geometry></visual>
    <collision><origin xyz="0.005269 -0.003486 -0.003050" rpy="-2.945988 -1.111664 -0.802048"/><geometry><box size="0.015207 0.015207 0.014031"/></geometry></collision>
    <inertial><origin xyz="0.005269 -0.003486 -0.003050"/><mass value="0.01000"/><inertia ixx="2.3126e-07" ixy="0" ixz="0" iyy="2.3126e-07" iyz="0" izz="2.3126e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.006209" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006879" length="0.012418"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006209" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006879" length="0.012418"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006209"/><mass value="0.01000"/><inertia ixx="6.1681e-07" ixy="0" ixz="0" iyy="6.1681e-07" iyz="0" izz="6.1681e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.791293 0.379494 -2.545483"/><geometry><sphere radius="0.009052"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.791293 0.379494 -2.545483"/><geometry><sphere radius="0.009052"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6387e-07" ixy="0" ixz="0" iyy="1.6387e-07" iyz="0" izz="1.6387e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.013008" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009052" length="0.026017"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013008" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009052" length="0.026017"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013008"/><mass value="0.01000"/><inertia ixx="2.7075e-06" ixy="0" ixz="0" iyy="2.7075e-06" iyz="0" izz="2.7075e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.003235 -0.002505 -0.010510" rpy="-2.906297 0.289835 1.356909"/><geometry><cylinder radius="0.008328" length="0.022556"/></geometry></visual>
    <collision><origin xyz="-0.003235 -0.002505 -0.010510" rpy="-2.906297 0.289835 1.356909"/><geometry><cylinder radius="0.008328" length="0.022556"/></geometry></collision>
    <inertial><origin xyz="-0.003235 -0.002505 -0.010510"/><mass value="0.01000"/><inertia ixx="2.0350e-06" ixy="0" ixz="0" iyy="2.0350e-06" iyz="0" izz="2.0350e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.006110" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007604" length="0.012220"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006110" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007604" length="0.012220"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006110"/><mass value="0.01000"/><inertia ixx="5.9727e-07" ixy="0" ixz="0" iyy="5.9727e-07" iyz="0" izz="5.9727e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.005523" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006879" length="0.011047"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005523" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006879" length="0.011047"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005523"/><mass value="0.01000"/><inertia ixx="4.8812e-07" ixy="0" ixz="0" iyy="4.8812e-07" iyz="0" izz="4.8812e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009052"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009052"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6387e-07" ixy="0" ixz="0" iyy="1.6387e-07" iyz="0" izz="1.6387e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.002351 -0.054937 0.000810" rpy="0.763588 1.550411 -0.849875"/><geometry><box size="0.018104 0.018104 0.109987"/></geometry></visual>
    <collision><origin xyz="-0.002351 -0.054937 0.000810" rpy="0.763588 1.550411 -0.849875"/><geometry><box size="0.018104 0.018104 0.109987"/></geometry></collision>
    <inertial><origin xyz="-0.002351 -0.054937 0.000810"/><mass value="0.01000"/><inertia ixx="1.2097e-05" ixy="0" ixz="0" iyy="1.2097e-05" iyz="0" izz="1.2097e-05"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.003847" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007694"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003847" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007694"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003847"/><mass value="0.00400"/><inertia ixx="9.4718e-08" ixy="0" ixz="0" iyy="9.4718e-08" iyz="0" izz="9.4718e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.019575 -0.076531 0.013526" rpy="1.963667 0.019147 2.635379"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.026901 -0.028102 0.023091" rpy="1.520065 -0.275481 1.883890"/>
    <axis xyz="-0.887909 0.231111 0.397749"/>
    <limit lower="-1.12511" upper="-0.06466" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.023714 0.009685 -0.058564" rpy="3.121393 0.686869 0.975059"/>
    <axis xyz="0.489545 0.862177 0.130368"/>
    <limit lower="-0.12482" upper="1.08491" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.012684 -0.009995 0.018470" rpy="0.708542 -0.130740 1.054389"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.016432 -0.001127 0.099403" rpy="1.000600 0.477854 2.981955"/>
    <axis xyz="0.141155 -0.471397 0.870552"/>
    <limit lower="-0.24021" upper="0.24021" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.075783 0.146379 -2.586768"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69720" upper="-0.02501" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.033692" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63077" upper="-0.03077" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.031035" rpy="-2.289520 -0.849655 -1.085286"/>
    <axis xyz="0.308108 -0.318543 0.896437"/>
    <limit lower="-0.03137" upper="0.84717" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.010538 -0.006972 -0.006100" rpy="-2.945988 -1.111664 -0.802048"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04370" upper="0.64370" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.002600 0.099403" rpy="1.771690 0.447225 -2.654623"/>
    <axis xyz="-0.421928 -0.021953 0.906364"/>
    <limit lower="-0.31899" upper="0.31899" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.791293 0.379494 -2.545483"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.95857" upper="-0.06318" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.026017" rpy="-2.907622 0.290894 1.356841"/>
    <axis xyz="0.203407 0.936455 -0.285794"/>
    <limit lower="0.06985" upper="0.91268" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.006469 -0.005010 -0.021019" rpy="-2.906297 0.289835 1.356909"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01131" upper="0.80992" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.012220" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.26122" upper="1.17280" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="1.01624" offset="0.29972"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.016432 -0.002254 0.099403" rpy="0.000000 -0.113049 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.26338" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.556058 0.042766 1.557328"/>
    <axis xyz="-0.013455 0.015313 0.999792"/>
    <limit lower="-1.26068" upper="-0.06104" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="-0.004702 -0.109874 0.001620" rpy="0.763588 1.550411 -0.849875"/>
  </joint>
</robot>
