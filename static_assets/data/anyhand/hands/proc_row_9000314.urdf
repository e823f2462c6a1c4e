<?xml version="1.0"?>
<robot name="proc_row_9000314">
  <link name="palm">
    <visual><origin xyz="0.011996 -0.017293 0.031262" rpy="0.543073 0.249896 0.217646"/><geometry><box size="0.088546 0.017651 0.075372"/></geometry></visual>
    <collision><origin xyz="0.011996 -0.017293 0.031262" rpy="0.543073 0.249896 0.217646"/><geometry><box size="0.088546 0.017651 0.075372"/></geometry></collision>
    <inertial><origin xyz="0.011996 -0.017293 0.031262"/><mass value="0.30000"/><inertia ixx="2.3521e-04" ixy="0" ixz="0" iyy="2.3521e-04" iyz="0" izz="2.3521e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.003853 0.012173 -0.006500" rpy="-2.384305 -0.896542 0.997123"/><geometry><box size="0.018920 0.018920 0.028655"/></geometry></visual>
    <collision><origin xyz="-0.003853 0.012173 -0.006500" rpy="-2.384305 -0.896542 0.997123"/><geometry><box size="0.018920 0.018920 0.028655"/></geometry></collision>
    <inertial><origin xyz="-0.003853 0.012173 -0.006500"/><mass value="0.01000"/><inertia ixx="8.2114e-07" ixy="0" ixz="0" iyy="8.2114e-07" iyz="0" izz="8.2114e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.001497 0.008014 -0.004119" rpy="2.630688 1.027535 -2.335245"/><geometry><box size="0.017406 0.017406 0.018268"/></geometry></visual>
    <collision><origin xyz="0.001497 0.008014 -0.004119" rpy="2.630688 1.027535 -2.335245"/><geometry><box size="0.017406 0.017406 0.018268"/></geometry></collision>
    <inertial><origin xyz="0.001497 0.008014 -0.004119"/><mass value="0.01000"/><inertia ixx="3.3372e-07" ixy="0" ixz="0" iyy="3.3372e-07" iyz="0" izz="3.3372e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.001616 0.004920 0.007068" rpy="-0.347142 0.539771 1.274863"/><geometry><box size="0.015892 0.015892 0.017523"/></geometry></visual>
    <collision><origin xyz="-0.001616 0.004920 0.007068" rpy="-0.347142 0.539771 1.274863"/><geometry><box size="0.015892 0.015892 0.017523"/></geometry></collision>
    <inertial><origin xyz="-0.001616 0.004920 0.007068"/><mass value="0.01000"/><inertia ixx="3.0707e-07" ixy="0" ixz="0" iyy="3.0707e-07" iyz="0" izz="3.0707e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008600"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008600"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4791e-07" ixy="0" ixz="0" iyy="1.4791e-07" iyz="0" izz="1.4791e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.005188 0.008961 -0.028291" rpy="2.868457 -0.223039 2.998044"/><geometry><box size="0.017200 0.017200 0.060252"/></geometry></visual>
    <collision><origin xyz="-0.005188 0.008961 -0.028291" rpy="2.868457 -0.223039 2.998044"/><geometry><box size="0.017200 0.017200 0.060252"/></geometry></collision>
    <inertial><origin xyz="-0.005188 0.008961 -0.028291"/><mass value="0.01000"/><inertia ixx="3.6304e-06" ixy="0" ixz="0" iyy="3.6304e-06" iyz="0" izz="3.6304e-06"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.032944 -0.036560 0.010645" rpy="0.333034 0.602147 1.823586"/>
    <axis xyz="-0.338829 -0.524370 -0.781173"/>
    <limit lower="-0.89681" upper="0.18464" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.007705 0.024346 -0.013001" rpy="-2.180956 -0.040417 -3.041214"/>
    <axis xyz="-0.357788 -0.373102 -0.856027"/>
    <limit lower="-0.08919" upper="1.23823" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.002994 0.016028 -0.008237" rpy="-1.568166 0.380308 -0.623160"/>
    <axis xyz="0.250170 0.820537 -0.513939"/>
    <limit lower="0.23812" upper="1.74458" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="1.05954" offset="0.38262"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.003233 0.009839 0.014135" rpy="-0.347142 0.539771 1.274863"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.027535 -0.041870 0.069913" rpy="0.536188 0.199628 0.186768"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.26818" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.834845 0.173077 2.940447"/>
    <axis xyz="0.965199 -0.139512 -0.221194"/>
    <limit lower="-1.29616" upper="-0.08069" effort="2" velocity="4"/>
  </joint>
</robot>
