<?xml version="1.0"?>
<robot name="proc_row_9000495">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.042222" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074555 0.021198 0.084444"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042222" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074555 0.021198 0.084444"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042222"/><mass value="0.30000"/><inertia ixx="2.1393e-04" ixy="0" ixz="0" iyy="2.1393e-04" iyz="0" izz="2.1393e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="1.136577 0.859450 1.673156"/><geometry><sphere radius="0.009122"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="1.136577 0.859450 1.673156"/><geometry><sphere radius="0.009122"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6643e-07" ixy="0" ixz="0" iyy="1.6643e-07" iyz="0" izz="1.6643e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.021925 0.000556 0.007518" rpy="-0.208265 1.232965 2.895882"/><geometry><cylinder radius="0.009122" length="0.046370"/></geometry></visual>
    <collision><origin xyz="-0.021925 0.000556 0.007518" rpy="-0.208265 1.232965 2.895882"/><geometry><cylinder radius="0.009122" length="0.046370"/></geometry></collision>
    <inertial><origin xyz="-0.021925 0.000556 0.007518"/><mass value="0.01000"/><inertia ixx="8.6008e-06" ixy="0" ixz="0" iyy="8.6008e-06" iyz="0" izz="8.6008e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009345" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016785 0.016785 0.018690"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009345" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016785 0.016785 0.018690"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009345"/><mass value="0.01000"/><inertia ixx="3.4933e-07" ixy="0" ixz="0" iyy="3.4933e-07" iyz="0" izz="3.4933e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="3.115666 0.364094 -1.961740"/><geometry><sphere radius="0.008293"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="3.115666 0.364094 -1.961740"/><geometry><sphere radius="0.008293"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3755e-07" ixy="0" ixz="0" iyy="1.3755e-07" iyz="0" izz="1.3755e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.011884 0.000592 -0.002120" rpy="-1.795290 -0.663377 -1.381299"/><geometry><cylinder radius="0.008293" length="0.024172"/></geometry></visual>
    <collision><origin xyz="0.011884 0.000592 -0.002120" rpy="-1.795290 -0.663377 -1.381299"/><geometry><cylinder radius="0.008293" length="0.024172"/></geometry></collision>
    <inertial><origin xyz="0.011884 0.000592 -0.002120"/><mass value="0.01000"/><inertia ixx="2.3371e-06" ixy="0" ixz="0" iyy="2.3371e-06" iyz="0" izz="2.3371e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.002939 -0.010173 0.004726" rpy="1.098260 -0.461467 -0.057501"/><geometry><cylinder radius="0.007630" length="0.023191"/></geometry></visual>
    <collision><origin xyz="-0.002939 -0.010173 0.004726" rpy="1.098260 -0.461467 -0.057501"/><geometry><cylinder radius="0.007630" length="0.023191"/></geometry></collision>
    <inertial><origin xyz="-0.002939 -0.010173 0.004726"/><mass value="0.01000"/><inertia ixx="2.1513e-06" ixy="0" ixz="0" iyy="2.1513e-06" iyz="0" izz="2.1513e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.003458 0.002919 0.004396" rpy="-0.348406 0.735766 0.205011"/><geometry><cylinder radius="0.006966" length="0.012618"/></geometry></visual>
    <collision><origin xyz="0.003458 0.002919 0.004396" rpy="-0.348406 0.735766 0.205011"/><geometry><cylinder radius="0.006966" length="0.012618"/></geometry></collision>
    <inertial><origin xyz="0.003458 0.002919 0.004396"/><mass value="0.01000"/><inertia ixx="6.3681e-07" ixy="0" ixz="0" iyy="6.3681e-07" iyz="0" izz="6.3681e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.001549 0.000372 0.001494" rpy="-0.414637 -0.726542 0.349569"/><geometry><cylinder radius="0.006303" length="0.004367"/></geometry></visual>
    <collision><origin xyz="-0.001549 0.000372 0.001494" rpy="-0.414637 -0.726542 0.349569"/><geometry><cylinder radius="0.006303" length="0.004367"/></geometry></collision>
    <inertial><origin xyz="-0.001549 0.000372 0.001494"/><mass value="0.01000"/><inertia ixx="1.5889e-07" ixy="0" ixz="0" iyy="1.5889e-07" iyz="0" izz="1.5889e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003524" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007049"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003524" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007049"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003524"/><mass value="0.00400"/><inertia ixx="7.9501e-08" ixy="0" ixz="0" iyy="7.9501e-08" iyz="0" izz="7.9501e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008293"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008293"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3755e-07" ixy="0" ixz="0" iyy="1.3755e-07" iyz="0" izz="1.3755e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.015781" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008293" length="0.031563"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015781" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008293" length="0.031563"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015781"/><mass value="0.01000"/><inertia ixx="3.9849e-06" ixy="0" ixz="0" iyy="3.9849e-06" iyz="0" izz="3.9849e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013524" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015259 0.015259 0.027048"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013524" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015259 0.015259 0.027048"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013524"/><mass value="0.01000"/><inertia ixx="7.3162e-07" ixy="0" ixz="0" iyy="7.3162e-07" iyz="0" izz="7.3162e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000309 -0.009747 0.001496" rpy="1.236256 -1.090652 0.330739"/><geometry><box size="0.013932 0.013932 0.019732"/></geometry></visual>
    <collision><origin xyz="0.000309 -0.009747 0.001496" rpy="1.236256 -1.090652 0.330739"/><geometry><box size="0.013932 0.013932 0.019732"/></geometry></collision>
    <inertial><origin xyz="0.000309 -0.009747 0.001496"/><mass value="0.01000"/><inertia ixx="3.8937e-07" ixy="0" ixz="0" iyy="3.8937e-07" iyz="0" izz="3.8937e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.003254 0.000664 0.003403" rpy="0.042529 0.772396 3.001093"/><geometry><box size="0.012605 0.012605 0.009510"/></geometry></visual>
    <collision><origin xyz="-0.003254 0.000664 0.003403" rpy="0.042529 0.772396 3.001093"/><geometry><box size="0.012605 0.012605 0.009510"/></geometry></collision>
    <inertial><origin xyz="-0.003254 0.000664 0.003403"/><mass value="0.01000"/><inertia ixx="1.5889e-07" ixy="0" ixz="0" iyy="1.5889e-07" iyz="0" izz="1.5889e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.102075 -0.001956 -0.033838" rpy="2.830551 0.838267 -2.391962"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.010599 0.025333" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.033180 -0.000063 -0.038448" rpy="2.812218 0.625840 -2.494330"/>
    <axis xyz="0.488718 -0.640603 -0.592268"/>
    <limit lower="-0.90037" upper="0.90037" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.701427 0.045113 -2.462471"/>
    <axis xyz="0.321487 -0.080622 0.943476"/>
    <limit lower="-1.33879" upper="0.01953" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.043850 0.001112 0.015037" rpy="-0.208265 1.232965 2.895882"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.88193" upper="-0.05063" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.27460" offset="-0.12551"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.018690" rpy="-1.204855 1.233619 2.457544"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.022486 -0.069404 -0.010743" rpy="1.505838 1.188357 -2.775088"/>
    <axis xyz="-0.927757 0.372398 0.024224"/>
    <limit lower="-0.21859" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.903211 1.341907 0.819424"/>
    <axis xyz="-0.148416 0.773812 -0.615782"/>
    <limit lower="-0.71816" upper="0.18032" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.023768 0.001185 -0.004240" rpy="-2.603841 -1.073496 -1.734119"/>
    <axis xyz="0.893920 -0.051458 0.445263"/>
    <limit lower="-0.08946" upper="0.68146" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.005879 -0.020345 0.009451" rpy="1.794509 -0.216830 -0.823820"/>
    <axis xyz="-0.725793 -0.150915 0.671155"/>
    <limit lower="-0.80554" upper="-0.00928" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.006916 0.005838 0.008792" rpy="-1.221584 1.252552 -1.082588"/>
    <axis xyz="0.702269 0.256005 0.664289"/>
    <limit lower="0.03900" upper="0.88303" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-0.93442" offset="0.08033"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.003097 0.000744 0.002988" rpy="-0.414637 -0.726542 0.349569"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.022486 -0.069404 -0.011187" rpy="1.570796 -0.000000 0.101242"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.40844" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66870" upper="0.13497" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.031563" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05794" upper="0.65085" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.027048" rpy="-1.418473 -0.031316 -1.118438"/>
    <axis xyz="0.436873 0.150001 0.886928"/>
    <limit lower="-0.15909" upper="0.65751" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000618 -0.019494 0.002993" rpy="-2.570170 0.938465 1.878607"/>
    <axis xyz="-0.709183 0.100301 -0.697853"/>
    <limit lower="0.09046" upper="0.71217" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.63887" offset="0.24210"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.006509 0.001329 0.006806" rpy="0.042529 0.772396 3.001093"/>
  </joint>
</robot>
