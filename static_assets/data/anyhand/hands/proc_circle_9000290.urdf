<?xml version="1.0"?>
<robot name="proc_circle_9000290">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.026576" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.051222" length="0.053153"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026576" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.051222" length="0.053153"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026576"/><mass value="0.30000"/><inertia ixx="3.3903e-04" ixy="0" ixz="0" iyy="3.3903e-04" iyz="0" izz="3.3903e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.503240 0.633348 -1.185523"/><geometry><sphere radius="0.009634"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.503240 0.633348 -1.185523"/><geometry><sphere radius="0.009634"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.8562e-07" ixy="0" ixz="0" iyy="1.8562e-07" iyz="0" izz="1.8562e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.013344" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009634" length="0.026689"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013344" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009634" length="0.026689"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013344"/><mass value="0.01000"/><inertia ixx="2.8491e-06" ixy="0" ixz="0" iyy="2.8491e-06" iyz="0" izz="2.8491e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012797" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.017726 0.017726 0.025593"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012797" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.017726 0.017726 0.025593"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012797"/><mass value="0.01000"/><inertia ixx="6.5503e-07" ixy="0" ixz="0" iyy="6.5503e-07" iyz="0" izz="6.5503e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.008259 -0.004148 -0.006676" rpy="2.554649 -0.790816 0.286746"/><geometry><box size="0.016185 0.016185 0.022803"/></geometry></visual>
    <collision><origin xyz="0.008259 -0.004148 -0.006676" rpy="2.554649 -0.790816 0.286746"/><geometry><box size="0.016185 0.016185 0.022803"/></geometry></collision>
    <inertial><origin xyz="0.008259 -0.004148 -0.006676"/><mass value="0.01000"/><inertia ixx="5.1998e-07" ixy="0" ixz="0" iyy="5.1998e-07" iyz="0" izz="5.1998e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.001271 -0.001813 0.007065" rpy="-0.150509 0.264819 -2.707278"/><geometry><box size="0.014644 0.014644 0.014807"/></geometry></visual>
    <collision><origin xyz="-0.001271 -0.001813 0.007065" rpy="-0.150509 0.264819 -2.707278"/><geometry><box size="0.014644 0.014644 0.014807"/></geometry></collision>
    <inertial><origin xyz="-0.001271 -0.001813 0.007065"/><mass value="0.01000"/><inertia ixx="2.1925e-07" ixy="0" ixz="0" iyy="2.1925e-07" iyz="0" izz="2.1925e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009634"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009634"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8562e-07" ixy="0" ixz="0" iyy="1.8562e-07" iyz="0" izz="1.8562e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.017919 -0.012920 -0.000496" rpy="-1.594047 0.265203 2.189400"/><geometry><cylinder radius="0.009634" length="0.044194"/></geometry></visual>
    <collision><origin xyz="-0.017919 -0.012920 -0.000496" rpy="-1.594047 0.265203 2.189400"/><geometry><cylinder radius="0.009634" length="0.044194"/></geometry></collision>
    <inertial><origin xyz="-0.017919 -0.012920 -0.000496"/><mass value="0.01000"/><inertia ixx="7.8123e-06" ixy="0" ixz="0" iyy="7.8123e-06" iyz="0" izz="7.8123e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.012415" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017726 0.017726 0.024831"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.012415" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017726 0.017726 0.024831"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.012415"/><mass value="0.01000"/><inertia ixx="6.1656e-07" ixy="0" ixz="0" iyy="6.1656e-07" iyz="0" izz="6.1656e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.006557" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016185 0.016185 0.013114"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006557" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016185 0.016185 0.013114"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006557"/><mass value="0.01000"/><inertia ixx="2.6195e-07" ixy="0" ixz="0" iyy="2.6195e-07" iyz="0" izz="2.6195e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.001103 0.005297 -0.002650" rpy="2.943959 1.105667 -1.585991"/><geometry><box size="0.014644 0.014644 0.012049"/></geometry></visual>
    <collision><origin xyz="-0.001103 0.005297 -0.002650" rpy="2.943959 1.105667 -1.585991"/><geometry><box size="0.014644 0.014644 0.012049"/></geometry></collision>
    <inertial><origin xyz="-0.001103 0.005297 -0.002650"/><mass value="0.01000"/><inertia ixx="2.1443e-07" ixy="0" ixz="0" iyy="2.1443e-07" iyz="0" izz="2.1443e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009634"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009634"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8562e-07" ixy="0" ixz="0" iyy="1.8562e-07" iyz="0" izz="1.8562e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.041944" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009634" length="0.083888"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.041944" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009634" length="0.083888"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.041944"/><mass value="0.01000"/><inertia ixx="2.8149e-05" ixy="0" ixz="0" iyy="2.8149e-05" iyz="0" izz="2.8149e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.006981" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008863" length="0.013963"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006981" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008863" length="0.013963"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006981"/><mass value="0.01000"/><inertia ixx="7.7985e-07" ixy="0" ixz="0" iyy="7.7985e-07" iyz="0" izz="7.7985e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009634"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009634"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8562e-07" ixy="0" ixz="0" iyy="1.8562e-07" iyz="0" izz="1.8562e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.019002" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019268 0.019268 0.038004"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019002" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019268 0.019268 0.038004"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019002"/><mass value="0.01000"/><inertia ixx="1.4443e-06" ixy="0" ixz="0" iyy="1.4443e-06" iyz="0" izz="1.4443e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014054" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008863" length="0.028108"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014054" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008863" length="0.028108"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014054"/><mass value="0.01000"/><inertia ixx="3.1602e-06" ixy="0" ixz="0" iyy="3.1602e-06" iyz="0" izz="3.1602e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.005260 -0.006538 -0.005368" rpy="2.725836 0.940891 1.748273"/><geometry><box size="0.016185 0.016185 0.019922"/></geometry></visual>
    <collision><origin xyz="0.005260 -0.006538 -0.005368" rpy="2.725836 0.940891 1.748273"/><geometry><box size="0.016185 0.016185 0.019922"/></geometry></collision>
    <inertial><origin xyz="0.005260 -0.006538 -0.005368"/><mass value="0.01000"/><inertia ixx="3.9690e-07" ixy="0" ixz="0" iyy="3.9690e-07" iyz="0" izz="3.9690e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.001486 0.007680 -0.000864" rpy="1.719831 -0.739210 2.849621"/><geometry><cylinder radius="0.007322" length="0.015740"/></geometry></visual>
    <collision><origin xyz="0.001486 0.007680 -0.000864" rpy="1.719831 -0.739210 2.849621"/><geometry><cylinder radius="0.007322" length="0.015740"/></geometry></collision>
    <inertial><origin xyz="0.001486 0.007680 -0.000864"/><mass value="0.01000"/><inertia ixx="9.9093e-07" ixy="0" ixz="0" iyy="9.9093e-07" iyz="0" izz="9.9093e-07"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009634"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009634"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8562e-07" ixy="0" ixz="0" iyy="1.8562e-07" iyz="0" izz="1.8562e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.008934 -0.006173 0.004997" rpy="-1.098704 0.404577 2.373807"/><geometry><box size="0.019268 0.019268 0.023907"/></geometry></visual>
    <collision><origin xyz="-0.008934 -0.006173 0.004997" rpy="-1.098704 0.404577 2.373807"/><geometry><box size="0.019268 0.019268 0.023907"/></geometry></collision>
    <inertial><origin xyz="-0.008934 -0.006173 0.004997"/><mass value="0.01000"/><inertia ixx="5.7156e-07" ixy="0" ixz="0" iyy="5.7156e-07" iyz="0" izz="5.7156e-07"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.011609" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017726 0.017726 0.023218"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011609" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.017726 0.017726 0.023218"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011609"/><mass value="0.01000"/><inertia ixx="5.3910e-07" ixy="0" ixz="0" iyy="5.3910e-07" iyz="0" izz="5.3910e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.009769" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008092" length="0.019538"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.009769" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008092" length="0.019538"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.009769"/><mass value="0.01000"/><inertia ixx="1.5269e-06" ixy="0" ixz="0" iyy="1.5269e-06" iyz="0" izz="1.5269e-06"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.008301" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.014644 0.014644 0.016603"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.008301" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.014644 0.014644 0.016603"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.008301"/><mass value="0.01000"/><inertia ixx="2.7565e-07" ixy="0" ixz="0" iyy="2.7565e-07" iyz="0" izz="2.7565e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.026765 -0.023455 0.064787" rpy="-0.477481 -0.541961 -1.081010"/>
    <axis xyz="-0.641762 0.299225 -0.706120"/>
    <limit lower="0.00000" upper="0.35643" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.503240 0.633348 -1.185523"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.17733" upper="0.71858" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.026689" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03421" upper="-0.02832" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.025593" rpy="-2.585692 -0.810182 -0.207696"/>
    <axis xyz="-0.674551 -0.198907 -0.710927"/>
    <limit lower="-0.76397" upper="0.05051" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.016519 -0.008295 -0.013353" rpy="-2.594332 0.353328 -2.550699"/>
    <axis xyz="-0.875535 -0.406120 -0.261735"/>
    <limit lower="-0.17482" upper="0.77138" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.033647 0.011593 0.064787" rpy="-0.257642 -0.000000 -1.238971"/>
    <axis xyz="-0.000000 -0.000000 1.000000"/>
    <limit lower="-0.37405" upper="0.37405" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.609149 0.945748 2.845215"/>
    <axis xyz="0.559625 -0.786207 0.262105"/>
    <limit lower="-0.68855" upper="0.44850" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.035838 -0.025840 -0.000992" rpy="-1.594047 0.265203 2.189400"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87864" upper="-0.03485" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.024831" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79471" upper="0.10440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.013114" rpy="2.034611 0.184048 -1.577729"/>
    <axis xyz="-0.006815 -0.448487 -0.893763"/>
    <limit lower="-0.05328" upper="0.73197" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.005588 0.035147 0.064787" rpy="-0.111431 -0.000000 -0.157670"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.49015" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.47387" upper="1.65889" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.083888" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.01052" upper="0.19980" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.013963" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.033501 0.012008 0.064787" rpy="-0.065296 -0.000000 1.226617"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.21486" upper="0.21486" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.83638" upper="0.25162" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.038004" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.83736" upper="0.06231" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.028108" rpy="-2.258249 -0.556302 1.693568"/>
    <axis xyz="0.103998 -0.579815 0.808083"/>
    <limit lower="-0.77350" upper="0.05589" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.010520 -0.013076 -0.010736" rpy="-1.984359 -0.684259 -0.268613"/>
    <axis xyz="0.707725 -0.212715 -0.673704"/>
    <limit lower="-0.84403" upper="-0.05705" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="-0.021407 -0.028430 0.064787" rpy="-0.112420 -0.000000 2.496200"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.49155" upper="0.49155" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.890304 0.844077 -3.045688"/>
    <axis xyz="0.661368 -0.638472 0.393630"/>
    <limit lower="-0.63180" upper="0.32231" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.017867 -0.012346 0.009994" rpy="-1.098704 0.404577 2.373807"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61026" upper="0.04108" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.000000 0.000000 0.023218" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.11228" upper="0.56426" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="-0.000000 0.000000 0.019538" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67367" upper="-0.07367" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_tip"/>
    <origin xyz="-0.000000 -0.000000 0.016603" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
</robot>
