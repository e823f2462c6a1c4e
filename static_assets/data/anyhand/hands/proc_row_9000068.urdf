<?xml version="1.0"?>
<robot name="proc_row_9000068">
  <link name="palm">
    <visual><origin xyz="-0.022738 0.029727 0.021580" rpy="-0.648146 0.893634 1.452734"/><geometry><box size="0.064328 0.033462 0.086403"/></geometry></visual>
    <collision><origin xyz="-0.022738 0.029727 0.021580" rpy="-0.648146 0.893634 1.452734"/><geometry><box size="0.064328 0.033462 0.086403"/></geometry></collision>
    <inertial><origin xyz="-0.022738 0.029727 0.021580"/><mass value="0.30000"/><inertia ixx="2.2397e-04" ixy="0" ixz="0" iyy="2.2397e-04" iyz="0" izz="2.2397e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="1.947418 0.000768 -2.442691"/><geometry><sphere radius="0.008951"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="1.947418 0.000768 -2.442691"/><geometry><sphere radius="0.008951"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6025e-07" ixy="0" ixz="0" iyy="1.6025e-07" iyz="0" izz="1.6025e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.016741" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017903 0.017903 0.033482"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016741" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017903 0.017903 0.033482"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016741"/><mass value="0.01000"/><inertia ixx="1.1211e-06" ixy="0" ixz="0" iyy="1.1211e-06" iyz="0" izz="1.1211e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.010432 0.004192 0.006824" rpy="1.016209 -0.171318 -1.847650"/><geometry><box size="0.016470 0.016470 0.026302"/></geometry></visual>
    <collision><origin xyz="-0.010432 0.004192 0.006824" rpy="1.016209 -0.171318 -1.847650"/><geometry><box size="0.016470 0.016470 0.026302"/></geometry></collision>
    <inertial><origin xyz="-0.010432 0.004192 0.006824"/><mass value="0.01000"/><inertia ixx="6.9181e-07" ixy="0" ixz="0" iyy="6.9181e-07" iyz="0" izz="6.9181e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.004683" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007519"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004683" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007519"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004683"/><mass value="0.01000"/><inertia ixx="2.2615e-07" ixy="0" ixz="0" iyy="2.2615e-07" iyz="0" izz="2.2615e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.028201 -0.008550 -0.023973" rpy="-2.258748 -0.110899 1.955888"/><geometry><box size="0.016275 0.016275 0.075976"/></geometry></visual>
    <collision><origin xyz="-0.028201 -0.008550 -0.023973" rpy="-2.258748 -0.110899 1.955888"/><geometry><box size="0.016275 0.016275 0.075976"/></geometry></collision>
    <inertial><origin xyz="-0.028201 -0.008550 -0.023973"/><mass value="0.01000"/><inertia ixx="5.7724e-06" ixy="0" ixz="0" iyy="5.7724e-06" iyz="0" izz="5.7724e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008827" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008827"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008827" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008827"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008827"/><mass value="0.01000"/><inertia ixx="3.1166e-07" ixy="0" ixz="0" iyy="3.1166e-07" iyz="0" izz="3.1166e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.016225 0.011662 0.045192" rpy="2.868554 0.663764 1.577874"/>
    <axis xyz="-0.237169 0.281095 0.929912"/>
    <limit lower="-1.08122" upper="1.08122" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.947418 0.000768 -2.442691"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01674" upper="0.14718" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.033482" rpy="0.550823 0.916058 2.028939"/>
    <axis xyz="-0.269329 -0.947839 0.170481"/>
    <limit lower="-0.16722" upper="1.07448" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.020863 0.008383 0.013648" rpy="1.016209 -0.171318 -1.847650"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17000" upper="1.41937" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="1.19946" offset="0.08058"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.049855 0.066850 0.048651" rpy="-1.744042 0.389288 -1.658579"/>
    <axis xyz="-0.373337 0.921071 0.110672"/>
    <limit lower="-0.19397" upper="1.37170" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.056402 -0.017101 -0.047945" rpy="-2.258748 -0.110899 1.955888"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.61886" upper="-0.09873" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.017654" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
