<?xml version="1.0"?>
<robot name="proc_row_9000037">
  <link name="post">
    <visual><origin xyz="-0.066313 -0.058796 0.014779" rpy="-1.389053 0.427367 2.372210"/><geometry><cylinder radius="0.013065" length="0.179697"/></geometry></visual>
    <collision><origin xyz="-0.066313 -0.058796 0.014779" rpy="-1.389053 0.427367 2.372210"/><geometry><cylinder radius="0.013065" length="0.179697"/></geometry></collision>
    <inertial><origin xyz="-0.066313 -0.058796 0.014779"/><mass value="0.50000"/><inertia ixx="6.4582e-03" ixy="0" ixz="0" iyy="6.4582e-03" iyz="0" izz="6.4582e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.018390 0.044083 -0.013473" rpy="-1.858383 0.293971 0.309717"/><geometry><box size="0.080234 0.028657 0.099257"/></geometry></visual>
    <collision><origin xyz="-0.018390 0.044083 -0.013473" rpy="-1.858383 0.293971 0.309717"/><geometry><box size="0.080234 0.028657 0.099257"/></geometry></collision>
    <inertial><origin xyz="-0.018390 0.044083 -0.013473"/><mass value="0.30000"/><inertia ixx="2.9556e-04" ixy="0" ixz="0" iyy="2.9556e-04" iyz="0" izz="2.9556e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-3.109808 0.063447 -2.423281"/><geometry><sphere radius="0.009840"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-3.109808 0.063447 -2.423281"/><geometry><sphere radius="0.009840"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.9366e-07" ixy="0" ixz="0" iyy="1.9366e-07" iyz="0" izz="1.9366e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.009244 -0.022365 -0.005688" rpy="-1.880851 -0.722852 2.958504"/><geometry><cylinder radius="0.009840" length="0.049720"/></geometry></visual>
    <collision><origin xyz="-0.009244 -0.022365 -0.005688" rpy="-1.880851 -0.722852 2.958504"/><geometry><cylinder radius="0.009840" length="0.049720"/></geometry></collision>
    <inertial><origin xyz="-0.009244 -0.022365 -0.005688"/><mass value="0.01000"/><inertia ixx="9.8882e-06" ixy="0" ixz="0" iyy="9.8882e-06" iyz="0" izz="9.8882e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.007386" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009053" length="0.014772"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007386" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009053" length="0.014772"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007386"/><mass value="0.01000"/><inertia ixx="8.7289e-07" ixy="0" ixz="0" iyy="8.7289e-07" iyz="0" izz="8.7289e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-2.306683 -1.017818 2.884529"/><geometry><sphere radius="0.008946"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-2.306683 -1.017818 2.884529"/><geometry><sphere radius="0.008946"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6005e-07" ixy="0" ixz="0" iyy="1.6005e-07" iyz="0" izz="1.6005e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025361" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008946" length="0.050722"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025361" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008946" length="0.050722"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025361"/><mass value="0.01000"/><inertia ixx="1.0291e-05" ixy="0" ixz="0" iyy="1.0291e-05" iyz="0" izz="1.0291e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.010674" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008230" length="0.021347"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010674" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008230" length="0.021347"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010674"/><mass value="0.01000"/><inertia ixx="1.8228e-06" ixy="0" ixz="0" iyy="1.8228e-06" iyz="0" izz="1.8228e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009797" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009797"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009797" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009797"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009797"/><mass value="0.01000"/><inertia ixx="3.8392e-07" ixy="0" ixz="0" iyy="3.8392e-07" iyz="0" izz="3.8392e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.017027 -0.001626 -0.029339" rpy="1.989260 0.831282 2.210848"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.034689 0.014980 0.034143" rpy="2.310028 -0.406942 1.438528"/>
    <axis xyz="0.656265 -0.753864 0.031715"/>
    <limit lower="0.00000" upper="1.27885" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="1.336547 -0.450653 0.058458"/>
    <axis xyz="-0.737388 0.136537 0.661526"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.018488 -0.044731 -0.011376" rpy="-1.880851 -0.722852 2.958504"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.014772" rpy="-0.847596 1.178157 -0.542217"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.039497 0.100554 -0.023023" rpy="-1.236399 -0.853478 -1.776232"/>
    <axis xyz="-0.439380 0.809555 -0.389315"/>
    <limit lower="0.00000" upper="0.49505" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-2.306683 -1.017818 2.884529"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03998" upper="0.98125" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.050722" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66128" upper="-0.03527" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.021347" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07675" upper="1.02852" effort="2" velocity="4"/>
  </joint>
</robot>
