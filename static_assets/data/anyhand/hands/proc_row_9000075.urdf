<?xml version="1.0"?>
<robot name="proc_row_9000075">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.039240 0.012254 -0.017782" rpy="2.148955 -0.757632 -2.295016"/><geometry><box size="0.077518 0.024227 0.089580"/></geometry></visual>
    <collision><origin xyz="-0.039240 0.012254 -0.017782" rpy="2.148955 -0.757632 -2.295016"/><geometry><box size="0.077518 0.024227 0.089580"/></geometry></collision>
    <inertial><origin xyz="-0.039240 0.012254 -0.017782"/><mass value="0.30000"/><inertia ixx="2.4074e-04" ixy="0" ixz="0" iyy="2.4074e-04" iyz="0" izz="2.4074e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009276"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009276"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7211e-07" ixy="0" ixz="0" iyy="1.7211e-07" iyz="0" izz="1.7211e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.016540" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009276" length="0.033081"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016540" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009276" length="0.033081"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016540"/><mass value="0.01000"/><inertia ixx="4.3774e-06" ixy="0" ixz="0" iyy="4.3774e-06" iyz="0" izz="4.3774e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014879" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017069 0.017069 0.029757"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014879" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017069 0.017069 0.029757"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014879"/><mass value="0.01000"/><inertia ixx="8.8550e-07" ixy="0" ixz="0" iyy="8.8550e-07" iyz="0" izz="8.8550e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008433"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008433"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4224e-07" ixy="0" ixz="0" iyy="1.4224e-07" iyz="0" izz="1.4224e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.036686" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008433" length="0.073372"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036686" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008433" length="0.073372"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036686"/><mass value="0.01000"/><inertia ixx="2.1534e-05" ixy="0" ixz="0" iyy="2.1534e-05" iyz="0" izz="2.1534e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008433"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008433"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4224e-07" ixy="0" ixz="0" iyy="1.4224e-07" iyz="0" izz="1.4224e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.015181" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016866 0.016866 0.030363"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015181" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016866 0.016866 0.030363"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015181"/><mass value="0.01000"/><inertia ixx="9.2191e-07" ixy="0" ixz="0" iyy="9.2191e-07" iyz="0" izz="9.2191e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.003004 0.001322 -0.006709" rpy="2.687663 -0.031331 -2.049540"/><geometry><box size="0.015517 0.015517 0.014938"/></geometry></visual>
    <collision><origin xyz="-0.003004 0.001322 -0.006709" rpy="2.687663 -0.031331 -2.049540"/><geometry><box size="0.015517 0.015517 0.014938"/></geometry></collision>
    <inertial><origin xyz="-0.003004 0.001322 -0.006709"/><mass value="0.01000"/><inertia ixx="2.4078e-07" ixy="0" ixz="0" iyy="2.4078e-07" iyz="0" izz="2.4078e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.006142 -0.002379 0.002982" rpy="0.452744 1.094362 -2.271183"/><geometry><cylinder radius="0.007084" length="0.014459"/></geometry></visual>
    <collision><origin xyz="-0.006142 -0.002379 0.002982" rpy="0.452744 1.094362 -2.271183"/><geometry><cylinder radius="0.007084" length="0.014459"/></geometry></collision>
    <inertial><origin xyz="-0.006142 -0.002379 0.002982"/><mass value="0.01000"/><inertia ixx="8.3630e-07" ixy="0" ixz="0" iyy="8.3630e-07" iyz="0" izz="8.3630e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.001346 0.005966 -0.003313" rpy="2.882865 -1.055556 1.644173"/><geometry><box size="0.012818 0.012818 0.013911"/></geometry></visual>
    <collision><origin xyz="0.001346 0.005966 -0.003313" rpy="2.882865 -1.055556 1.644173"/><geometry><box size="0.012818 0.012818 0.013911"/></geometry></collision>
    <inertial><origin xyz="0.001346 0.005966 -0.003313"/><mass value="0.01000"/><inertia ixx="1.9350e-07" ixy="0" ixz="0" iyy="1.9350e-07" iyz="0" izz="1.9350e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.567179 0.212496 -0.958440"/><geometry><sphere radius="0.008433"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.567179 0.212496 -0.958440"/><geometry><sphere radius="0.008433"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4224e-07" ixy="0" ixz="0" iyy="1.4224e-07" iyz="0" izz="1.4224e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.025589" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016866 0.016866 0.051178"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025589" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016866 0.016866 0.051178"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025589"/><mass value="0.01000"/><inertia ixx="2.6192e-06" ixy="0" ixz="0" iyy="2.6192e-06" iyz="0" izz="2.6192e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.024571" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007759" length="0.049143"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024571" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007759" length="0.049143"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024571"/><mass value="0.01000"/><inertia ixx="9.6600e-06" ixy="0" ixz="0" iyy="9.6600e-06" iyz="0" izz="9.6600e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.087274 -0.024485 0.084219" rpy="-1.644898 -0.167808 1.886784"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.002470 -0.004438 -0.047241" rpy="2.705434 0.348946 1.110089"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.04307" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07208" upper="1.21405" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.033081" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27834" upper="0.11430" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.00505" offset="-0.00815"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.076124 0.037628 -0.058001" rpy="2.175678 -0.738283 -2.334302"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.29124" upper="0.29124" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08854" upper="1.50611" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.073372" rpy="-1.555369 0.994385 -1.949441"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.087557 0.025558 -0.041088" rpy="2.187188 -0.729351 -2.351487"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.38595" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84061" upper="0.00873" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.030363" rpy="2.947029 0.413887 -2.097748"/>
    <axis xyz="-0.460438 -0.887139 0.031326"/>
    <limit lower="-0.13840" upper="0.62204" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.006008 0.002644 -0.013419" rpy="-2.830838 -1.238741 1.154257"/>
    <axis xyz="-0.295582 -0.350653 -0.888636"/>
    <limit lower="-0.13104" upper="0.69673" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.012283 -0.004758 0.005963" rpy="-3.022204 -0.313708 -1.277738"/>
    <axis xyz="0.036124 -0.491418 -0.870174"/>
    <limit lower="-0.73244" upper="-0.02664" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.73184" offset="-0.17254"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.002692 0.011931 -0.006626" rpy="1.764471 0.990670 -0.266508"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.098933 0.011872 -0.025415" rpy="-2.420122 -0.072490 -2.899740"/>
    <axis xyz="-0.118264 0.174657 -0.977501"/>
    <limit lower="0.00000" upper="0.23428" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.567179 0.212496 -0.958440"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27331" upper="0.11950" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.051178" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.10200" upper="0.21539" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.87405" offset="0.06094"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.049143" rpy="-2.890659 -0.795392 0.281705"/>
  </joint>
</robot>
