<?xml version="1.0"?>
<robot name="proc_row_9000321">
  <link name="palm">
    <visual><origin xyz="-0.029899 -0.026813 -0.021538" rpy="-2.100560 0.361768 2.097454"/><geometry><box size="0.062398 0.015907 0.091143"/></geometry></visual>
    <collision><origin xyz="-0.029899 -0.026813 -0.021538" rpy="-2.100560 0.361768 2.097454"/><geometry><box size="0.062398 0.015907 0.091143"/></geometry></collision>
    <inertial><origin xyz="-0.029899 -0.026813 -0.021538"/><mass value="0.30000"/><inertia ixx="2.4921e-04" ixy="0" ixz="0" iyy="2.4921e-04" iyz="0" izz="2.4921e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010012"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010012"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0050e-07" ixy="0" ixz="0" iyy="2.0050e-07" iyz="0" izz="2.0050e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.016222" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010012" length="0.032443"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016222" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010012" length="0.032443"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016222"/><mass value="0.01000"/><inertia ixx="4.2103e-06" ixy="0" ixz="0" iyy="4.2103e-06" iyz="0" izz="4.2103e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.001695 -0.006884 0.005763" rpy="0.560393 0.730744 -1.057594"/><geometry><box size="0.018423 0.018423 0.018273"/></geometry></visual>
    <collision><origin xyz="-0.001695 -0.006884 0.005763" rpy="0.560393 0.730744 -1.057594"/><geometry><box size="0.018423 0.018423 0.018273"/></geometry></collision>
    <inertial><origin xyz="-0.001695 -0.006884 0.005763"/><mass value="0.01000"/><inertia ixx="3.3940e-07" ixy="0" ixz="0" iyy="3.3940e-07" iyz="0" izz="3.3940e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.007080" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008410" length="0.014160"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007080" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008410" length="0.014160"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007080"/><mass value="0.01000"/><inertia ixx="8.0197e-07" ixy="0" ixz="0" iyy="8.0197e-07" iyz="0" izz="8.0197e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009102"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009102"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6570e-07" ixy="0" ixz="0" iyy="1.6570e-07" iyz="0" izz="1.6570e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.014268" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009102" length="0.028537"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014268" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009102" length="0.028537"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014268"/><mass value="0.01000"/><inertia ixx="3.2574e-06" ixy="0" ixz="0" iyy="3.2574e-06" iyz="0" izz="3.2574e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011867" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016748 0.016748 0.023734"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011867" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016748 0.016748 0.023734"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011867"/><mass value="0.01000"/><inertia ixx="5.6329e-07" ixy="0" ixz="0" iyy="5.6329e-07" iyz="0" izz="5.6329e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005715" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007646" length="0.011431"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005715" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007646" length="0.011431"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005715"/><mass value="0.01000"/><inertia ixx="5.2264e-07" ixy="0" ixz="0" iyy="5.2264e-07" iyz="0" izz="5.2264e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009102"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009102"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6570e-07" ixy="0" ixz="0" iyy="1.6570e-07" iyz="0" izz="1.6570e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016058" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009102" length="0.032115"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016058" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009102" length="0.032115"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016058"/><mass value="0.01000"/><inertia ixx="4.1255e-06" ixy="0" ixz="0" iyy="4.1255e-06" iyz="0" izz="4.1255e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.002276 -0.004091 0.005903" rpy="-0.565766 -0.381329 2.103872"/><geometry><box size="0.016748 0.016748 0.015068"/></geometry></visual>
    <collision><origin xyz="-0.002276 -0.004091 0.005903" rpy="-0.565766 -0.381329 2.103872"/><geometry><box size="0.016748 0.016748 0.015068"/></geometry></collision>
    <inertial><origin xyz="-0.002276 -0.004091 0.005903"/><mass value="0.01000"/><inertia ixx="2.8050e-07" ixy="0" ixz="0" iyy="2.8050e-07" iyz="0" izz="2.8050e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000933 0.006432 -0.000426" rpy="-1.636291 -0.017815 -0.142877"/><geometry><cylinder radius="0.007646" length="0.013026"/></geometry></visual>
    <collision><origin xyz="0.000933 0.006432 -0.000426" rpy="-1.636291 -0.017815 -0.142877"/><geometry><cylinder radius="0.007646" length="0.013026"/></geometry></collision>
    <inertial><origin xyz="0.000933 0.006432 -0.000426"/><mass value="0.01000"/><inertia ixx="6.7875e-07" ixy="0" ixz="0" iyy="6.7875e-07" iyz="0" izz="6.7875e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000931 -0.000342 0.005018" rpy="-0.003844 -0.195049 2.809135"/><geometry><cylinder radius="0.006918" length="0.010231"/></geometry></visual>
    <collision><origin xyz="0.000931 -0.000342 0.005018" rpy="-0.003844 -0.195049 2.809135"/><geometry><cylinder radius="0.006918" length="0.010231"/></geometry></collision>
    <inertial><origin xyz="0.000931 -0.000342 0.005018"/><mass value="0.01000"/><inertia ixx="4.1867e-07" ixy="0" ixz="0" iyy="4.1867e-07" iyz="0" izz="4.1867e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.017648 -0.036347 0.018750" rpy="0.578814 0.527689 -0.521882"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.61676" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04169" upper="0.76723" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.032443" rpy="-0.873802 0.186563 1.189557"/>
    <axis xyz="0.365615 -0.648746 -0.667424"/>
    <limit lower="-0.00533" upper="1.26546" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.003389 -0.013768 0.011526" rpy="0.560393 0.730744 -1.057594"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08425" upper="1.27393" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.060754 -0.073304 -0.040743" rpy="-2.064219 0.411855 2.193695"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.35259" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.32172" upper="0.15034" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.028537" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08670" upper="0.25615" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.84430" offset="0.07922"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.023734" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.21366" upper="1.51527" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.81628" offset="0.38638"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.074801 -0.046988 -0.054004" rpy="-2.124568 0.321111 2.025795"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.27999" upper="0.27999" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03402" upper="0.75815" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.032115" rpy="-0.606010 0.306821 -2.088389"/>
    <axis xyz="-0.471682 0.799385 0.372154"/>
    <limit lower="-0.15341" upper="0.57823" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.004551 -0.008182 0.011807" rpy="1.031153 -0.496579 2.199297"/>
    <axis xyz="-0.989653 0.142369 -0.017814"/>
    <limit lower="-0.85397" upper="-0.06247" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.001866 0.012864 -0.000852" rpy="1.630523 -0.302482 2.784466"/>
    <axis xyz="0.927320 -0.320179 -0.193814"/>
    <limit lower="-1.01621" upper="-0.00455" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="1.15181" offset="0.01740"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.001861 -0.000684 0.010037" rpy="-2.870260 -0.414611 1.669455"/>
  </joint>
</robot>
