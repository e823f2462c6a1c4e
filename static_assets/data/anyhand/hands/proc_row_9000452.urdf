<?xml version="1.0"?>
<robot name="proc_row_9000452">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.051516" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074341 0.028451 0.103031"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051516" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074341 0.028451 0.103031"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051516"/><mass value="0.30000"/><inertia ixx="3.1846e-04" ixy="0" ixz="0" iyy="3.1846e-04" iyz="0" izz="3.1846e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008947"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008947"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6011e-07" ixy="0" ixz="0" iyy="1.6011e-07" iyz="0" izz="1.6011e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.012142 0.008887 -0.010545" rpy="3.074338 0.957948 -0.713957"/><geometry><cylinder radius="0.008947" length="0.036748"/></geometry></visual>
    <collision><origin xyz="-0.012142 0.008887 -0.010545" rpy="3.074338 0.957948 -0.713957"/><geometry><cylinder radius="0.008947" length="0.036748"/></geometry></collision>
    <inertial><origin xyz="-0.012142 0.008887 -0.010545"/><mass value="0.01000"/><inertia ixx="5.4015e-06" ixy="0" ixz="0" iyy="5.4015e-06" iyz="0" izz="5.4015e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.013412" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016463 0.016463 0.026824"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013412" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016463 0.016463 0.026824"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013412"/><mass value="0.01000"/><inertia ixx="7.1955e-07" ixy="0" ixz="0" iyy="7.1955e-07" iyz="0" izz="7.1955e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.412566 0.212262 -1.724683"/><geometry><sphere radius="0.008134"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.412566 0.212262 -1.724683"/><geometry><sphere radius="0.008134"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3233e-07" ixy="0" ixz="0" iyy="1.3233e-07" iyz="0" izz="1.3233e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.008858 -0.002828 -0.011933" rpy="-2.650538 -0.463503 -1.183455"/><geometry><box size="0.016268 0.016268 0.030256"/></geometry></visual>
    <collision><origin xyz="0.008858 -0.002828 -0.011933" rpy="-2.650538 -0.463503 -1.183455"/><geometry><box size="0.016268 0.016268 0.030256"/></geometry></collision>
    <inertial><origin xyz="0.008858 -0.002828 -0.011933"/><mass value="0.01000"/><inertia ixx="9.1541e-07" ixy="0" ixz="0" iyy="9.1541e-07" iyz="0" izz="9.1541e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013090" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007483" length="0.026179"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013090" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007483" length="0.026179"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013090"/><mass value="0.01000"/><inertia ixx="2.7414e-06" ixy="0" ixz="0" iyy="2.7414e-06" iyz="0" izz="2.7414e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.011527" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006833" length="0.023055"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011527" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006833" length="0.023055"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011527"/><mass value="0.01000"/><inertia ixx="2.1261e-06" ixy="0" ixz="0" iyy="2.1261e-06" iyz="0" izz="2.1261e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.006020 -0.004937 0.006095" rpy="-0.635344 0.698385 -1.540502"/><geometry><sphere radius="0.009887"/></geometry></visual>
    <collision><origin xyz="0.006020 -0.004937 0.006095" rpy="-0.635344 0.698385 -1.540502"/><geometry><sphere radius="0.009887"/></geometry></collision>
    <inertial><origin xyz="0.006020 -0.004937 0.006095"/><mass value="0.01000"/><inertia ixx="3.9104e-07" ixy="0" ixz="0" iyy="3.9104e-07" iyz="0" izz="3.9104e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.023241 -0.011932 0.083580" rpy="-0.501103 -0.349054 1.685433"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.028854 -0.034470 0.030086" rpy="-1.570796 -0.000000 2.764363"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.10795" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.441320 0.721944 -0.953017"/>
    <axis xyz="0.434723 -0.376658 -0.818013"/>
    <limit lower="-0.03557" upper="1.44756" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.024284 0.017773 -0.021089" rpy="3.074338 0.957948 -0.713957"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.88335" upper="-0.18998" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.07433" offset="-0.27820"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.026824" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.000078 0.113166" rpy="-0.156001 -0.390854 1.688220"/>
    <axis xyz="0.918217 -0.056946 -0.391962"/>
    <limit lower="-0.37857" upper="0.37857" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.816435 -0.836078 -2.441172"/>
    <axis xyz="-0.337875 0.828225 -0.447084"/>
    <limit lower="-0.68526" upper="-0.00517" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.017716 -0.005656 -0.023866" rpy="-2.650538 -0.463503 -1.183455"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13032" upper="0.88279" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.026179" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73428" upper="0.10313" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.023055" rpy="-0.680800 -0.654620 1.541549"/>
    <axis xyz="0.023198 -0.765530 -0.642982"/>
    <limit lower="-0.15981" upper="0.64706" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.012040 -0.009874 0.012190" rpy="2.359199 -0.822020 2.602626"/>
  </joint>
</robot>
