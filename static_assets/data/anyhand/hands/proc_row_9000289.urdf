<?xml version="1.0"?>
<robot name="proc_row_9000289">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.039904" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.044347" length="0.079808"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039904" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.044347" length="0.079808"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039904"/><mass value="0.30000"/><inertia ixx="7.6432e-04" ixy="0" ixz="0" iyy="7.6432e-04" iyz="0" izz="7.6432e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.024022 0.008667 0.009794" rpy="1.076141 0.716230 1.576711"/><geometry><cylinder radius="0.010820" length="0.054703"/></geometry></visual>
    <collision><origin xyz="0.024022 0.008667 0.009794" rpy="1.076141 0.716230 1.576711"/><geometry><cylinder radius="0.010820" length="0.054703"/></geometry></collision>
    <inertial><origin xyz="0.024022 0.008667 0.009794"/><mass value="0.01000"/><inertia ixx="1.1970e-05" ixy="0" ixz="0" iyy="1.1970e-05" iyz="0" izz="1.1970e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016404" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.016404"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016404" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.016404"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016404"/><mass value="0.01000"/><inertia ixx="1.0764e-06" ixy="0" ixz="0" iyy="1.0764e-06" iyz="0" izz="1.0764e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004598" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009197"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004598" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009197"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004598"/><mass value="0.00400"/><inertia ixx="1.3533e-07" ixy="0" ixz="0" iyy="1.3533e-07" iyz="0" izz="1.3533e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025505" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009836" length="0.051010"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025505" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009836" length="0.051010"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025505"/><mass value="0.01000"/><inertia ixx="1.0408e-05" ixy="0" ixz="0" iyy="1.0408e-05" iyz="0" izz="1.0408e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.025200" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009049" length="0.050399"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025200" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009049" length="0.050399"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025200"/><mass value="0.01000"/><inertia ixx="1.0160e-05" ixy="0" ixz="0" iyy="1.0160e-05" iyz="0" izz="1.0160e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.005323 -0.031181 -0.012969" rpy="2.011695 0.475766 0.381947"/><geometry><cylinder radius="0.009836" length="0.068374"/></geometry></visual>
    <collision><origin xyz="0.005323 -0.031181 -0.012969" rpy="2.011695 0.475766 0.381947"/><geometry><cylinder radius="0.009836" length="0.068374"/></geometry></collision>
    <inertial><origin xyz="0.005323 -0.031181 -0.012969"/><mass value="0.01000"/><inertia ixx="1.8700e-05" ixy="0" ixz="0" iyy="1.8700e-05" iyz="0" izz="1.8700e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004180" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008361"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004180" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008361"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004180"/><mass value="0.00400"/><inertia ixx="1.1185e-07" ixy="0" ixz="0" iyy="1.1185e-07" iyz="0" izz="1.1185e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.020432" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009836" length="0.040863"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020432" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009836" length="0.040863"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020432"/><mass value="0.01000"/><inertia ixx="6.6793e-06" ixy="0" ixz="0" iyy="6.6793e-06" iyz="0" izz="6.6793e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.002066 -0.000543 0.012369" rpy="-0.075009 -0.153821 -2.942393"/><geometry><cylinder radius="0.009049" length="0.025105"/></geometry></visual>
    <collision><origin xyz="0.002066 -0.000543 0.012369" rpy="-0.075009 -0.153821 -2.942393"/><geometry><cylinder radius="0.009049" length="0.025105"/></geometry></collision>
    <inertial><origin xyz="0.002066 -0.000543 0.012369"/><mass value="0.01000"/><inertia ixx="2.5210e-06" ixy="0" ixz="0" iyy="2.5210e-06" iyz="0" izz="2.5210e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.008431" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008431"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008431" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008431"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008431"/><mass value="0.01000"/><inertia ixx="2.8433e-07" ixy="0" ixz="0" iyy="2.8433e-07" iyz="0" izz="2.8433e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.044347 0.023942" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.041666 -0.060795 0.027908" rpy="-2.427782 -0.498533 -2.765231"/>
    <axis xyz="0.004461 -0.754273 0.656546"/>
    <limit lower="-1.18486" upper="-0.07646" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.048044 0.017334 0.019588" rpy="1.076141 0.716230 1.576711"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05045" upper="0.78381" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.66245" offset="-0.05110"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.000000 0.000000 0.032808" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.021358 -0.004567 0.091644" rpy="0.000000 0.010692 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.31524" upper="0.19946" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.051010" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.98885" upper="-0.07099" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.20014" offset="-0.36037"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.050399" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.002206 0.091644" rpy="-2.023778 -0.242793 0.594209"/>
    <axis xyz="-0.824885 -0.331334 0.458020"/>
    <limit lower="-1.39633" upper="0.15212" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="0.010646 -0.062361 -0.025938" rpy="2.011695 0.475766 0.381947"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.021358 -0.007829 0.091644" rpy="0.000000 -0.114826 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93366" upper="-0.07991" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.040863" rpy="-0.043834 -0.165345 2.951809"/>
    <axis xyz="0.968652 0.195548 -0.153215"/>
    <limit lower="-0.88797" upper="-0.07297" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.004132 -0.001085 0.024739" rpy="-0.075009 -0.153821 -2.942393"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23009" upper="-0.37706" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="0.92396" offset="-0.35965"/>
  </joint>
</robot>
