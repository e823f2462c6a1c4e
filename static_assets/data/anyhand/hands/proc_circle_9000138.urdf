<?xml version="1.0"?>
<robot name="proc_circle_9000138">
  <link name="palm">
    <visual><origin xyz="-0.008545 -0.017597 -0.017685" rpy="2.309858 0.093999 -0.366739"/><geometry><box size="0.129703 0.129703 0.052743"/></geometry></visual>
    <collision><origin xyz="-0.008545 -0.017597 -0.017685" rpy="2.309858 0.093999 -0.366739"/><geometry><box size="0.129703 0.129703 0.052743"/></geometry></collision>
    <inertial><origin xyz="-0.008545 -0.017597 -0.017685"/><mass value="0.30000"/><inertia ixx="5.0468e-04" ixy="0" ixz="0" iyy="5.0468e-04" iyz="0" izz="5.0468e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.315224 -0.784051 2.410132"/><geometry><sphere radius="0.010155"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.315224 -0.784051 2.410132"/><geometry><sphere radius="0.010155"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0625e-07" ixy="0" ixz="0" iyy="2.0625e-07" iyz="0" izz="2.0625e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.011411 -0.015075 -0.016397" rpy="-2.324283 -0.292125 -2.229779"/><geometry><cylinder radius="0.010155" length="0.050053"/></geometry></visual>
    <collision><origin xyz="0.011411 -0.015075 -0.016397" rpy="-2.324283 -0.292125 -2.229779"/><geometry><cylinder radius="0.010155" length="0.050053"/></geometry></collision>
    <inertial><origin xyz="0.011411 -0.015075 -0.016397"/><mass value="0.01000"/><inertia ixx="1.0021e-05" ixy="0" ixz="0" iyy="1.0021e-05" iyz="0" izz="1.0021e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011297" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009343" length="0.022594"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011297" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009343" length="0.022594"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011297"/><mass value="0.01000"/><inertia ixx="2.0420e-06" ixy="0" ixz="0" iyy="2.0420e-06" iyz="0" izz="2.0420e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.001227 -0.004058 0.000808" rpy="0.978891 1.228767 -0.270978"/><geometry><sphere radius="0.008632"/></geometry></visual>
    <collision><origin xyz="0.001227 -0.004058 0.000808" rpy="0.978891 1.228767 -0.270978"/><geometry><sphere radius="0.008632"/></geometry></collision>
    <inertial><origin xyz="0.001227 -0.004058 0.000808"/><mass value="0.00400"/><inertia ixx="1.1921e-07" ixy="0" ixz="0" iyy="1.1921e-07" iyz="0" izz="1.1921e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010155"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010155"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0625e-07" ixy="0" ixz="0" iyy="2.0625e-07" iyz="0" izz="2.0625e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.031487" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.020310 0.020310 0.062974"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.031487" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.020310 0.020310 0.062974"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.031487"/><mass value="0.01000"/><inertia ixx="3.9657e-06" ixy="0" ixz="0" iyy="3.9657e-06" iyz="0" izz="3.9657e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.004316" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008632"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004316" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008632"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004316"/><mass value="0.00400"/><inertia ixx="1.1921e-07" ixy="0" ixz="0" iyy="1.1921e-07" iyz="0" izz="1.1921e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010155"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010155"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0625e-07" ixy="0" ixz="0" iyy="2.0625e-07" iyz="0" izz="2.0625e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.031577 -0.032634 0.027196" rpy="1.011050 0.255042 -0.925713"/><geometry><box size="0.020310 0.020310 0.105862"/></geometry></visual>
    <collision><origin xyz="-0.031577 -0.032634 0.027196" rpy="1.011050 0.255042 -0.925713"/><geometry><box size="0.020310 0.020310 0.105862"/></geometry></collision>
    <inertial><origin xyz="-0.031577 -0.032634 0.027196"/><mass value="0.01000"/><inertia ixx="1.1207e-05" ixy="0" ixz="0" iyy="1.1207e-05" iyz="0" izz="1.1207e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="1.030346 0.312540 -0.854926"/><geometry><sphere radius="0.010155"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="1.030346 0.312540 -0.854926"/><geometry><sphere radius="0.010155"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0625e-07" ixy="0" ixz="0" iyy="2.0625e-07" iyz="0" izz="2.0625e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.004954 0.001811 0.018486" rpy="-0.032282 0.276127 0.232560"/><geometry><box size="0.020310 0.020310 0.038448"/></geometry></visual>
    <collision><origin xyz="0.004954 0.001811 0.018486" rpy="-0.032282 0.276127 0.232560"/><geometry><box size="0.020310 0.020310 0.038448"/></geometry></collision>
    <inertial><origin xyz="0.004954 0.001811 0.018486"/><mass value="0.01000"/><inertia ixx="1.4782e-06" ixy="0" ixz="0" iyy="1.4782e-06" iyz="0" izz="1.4782e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.002943 0.006548 -0.011013" rpy="2.581646 0.150316 -2.484697"/><geometry><box size="0.018685 0.018685 0.026292"/></geometry></visual>
    <collision><origin xyz="-0.002943 0.006548 -0.011013" rpy="2.581646 0.150316 -2.484697"/><geometry><box size="0.018685 0.018685 0.026292"/></geometry></collision>
    <inertial><origin xyz="-0.002943 0.006548 -0.011013"/><mass value="0.01000"/><inertia ixx="6.9127e-07" ixy="0" ixz="0" iyy="6.9127e-07" iyz="0" izz="6.9127e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.006915" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017060 0.017060 0.013831"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.006915" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017060 0.017060 0.013831"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.006915"/><mass value="0.01000"/><inertia ixx="2.9106e-07" ixy="0" ixz="0" iyy="2.9106e-07" iyz="0" izz="2.9106e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.001624 -0.003524 0.003637" rpy="-0.656188 0.529439 -2.129165"/><geometry><sphere radius="0.007718"/></geometry></visual>
    <collision><origin xyz="0.001624 -0.003524 0.003637" rpy="-0.656188 0.529439 -2.129165"/><geometry><sphere radius="0.007718"/></geometry></collision>
    <inertial><origin xyz="0.001624 -0.003524 0.003637"/><mass value="0.01000"/><inertia ixx="2.3826e-07" ixy="0" ixz="0" iyy="2.3826e-07" iyz="0" izz="2.3826e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010155"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010155"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0625e-07" ixy="0" ixz="0" iyy="2.0625e-07" iyz="0" izz="2.0625e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 0.000000 0.029480" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010155" length="0.058961"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.029480" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010155" length="0.058961"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.029480"/><mass value="0.01000"/><inertia ixx="1.3906e-05" ixy="0" ixz="0" iyy="1.3906e-05" iyz="0" izz="1.3906e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.010293 0.007210 -0.022002" rpy="2.650883 0.176178 -1.864867"/><geometry><box size="0.018685 0.018685 0.050676"/></geometry></visual>
    <collision><origin xyz="-0.010293 0.007210 -0.022002" rpy="2.650883 0.176178 -1.864867"/><geometry><box size="0.018685 0.018685 0.050676"/></geometry></collision>
    <inertial><origin xyz="-0.010293 0.007210 -0.022002"/><mass value="0.01000"/><inertia ixx="2.5681e-06" ixy="0" ixz="0" iyy="2.5681e-06" iyz="0" izz="2.5681e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.066819 -0.028446 -0.036182" rpy="-0.341682 0.919674 3.111836"/>
    <axis xyz="-0.779112 -0.600786 -0.178997"/>
    <limit lower="-0.29433" upper="0.29433" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.267229 0.912645 0.775296"/>
    <axis xyz="-0.586371 -0.757120 0.287988"/>
    <limit lower="-0.41442" upper="1.43019" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.022822 -0.030149 -0.032795" rpy="-2.324283 -0.292125 -2.229779"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02463" upper="0.16464" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.022594" rpy="-1.374347 -0.288284 1.226993"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.030916 -0.007201 -0.074668" rpy="-2.604004 -0.385178 3.064793"/>
    <axis xyz="0.000000 -0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.49002" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.51729" upper="0.19959" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.062974" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.009872 -0.025169 -0.076499" rpy="-2.406186 0.307575 2.398243"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.27852" upper="0.27852" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.876049 0.639212 0.759842"/>
    <axis xyz="0.581816 -0.773203 -0.252286"/>
    <limit lower="-0.46314" upper="1.64575" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.063153 -0.065269 0.054391" rpy="1.011050 0.255042 -0.925713"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.014564 -0.073820 -0.030358" rpy="1.424195 -0.097526 0.311244"/>
    <axis xyz="0.543160 0.682108 -0.489597"/>
    <limit lower="-0.23677" upper="0.23677" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.968488 0.364654 -1.231907"/>
    <axis xyz="-0.936218 -0.221739 0.272632"/>
    <limit lower="-0.94304" upper="0.37908" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.009909 0.003622 0.036972" rpy="2.467315 -0.016206 -2.281202"/>
    <axis xyz="-0.782962 -0.603776 -0.149751"/>
    <limit lower="-0.16126" upper="0.76502" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.005886 0.013096 -0.022026" rpy="2.581646 0.150316 -2.484697"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82715" upper="0.06290" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.000000 -0.000000 0.013831" rpy="-0.769634 -0.310392 2.071697"/>
    <axis xyz="0.457268 0.732005 0.505050"/>
    <limit lower="-0.98811" upper="0.19761" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="1.21983" offset="0.07087"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.003249 -0.007048 0.007274" rpy="-0.656188 0.529439 -2.129165"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="-0.034964 -0.072841 -0.007400" rpy="2.122654 0.005593 -0.447017"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.47617" upper="0.47617" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 -0.000000 0.058961" rpy="2.824935 0.418308 -1.888399"/>
    <axis xyz="0.285364 0.942257 0.175268"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="-0.020586 0.014420 -0.044005" rpy="2.650883 0.176178 -1.864867"/>
  </joint>
</robot>
