<?xml version="1.0"?>
<robot name="proc_row_9000412">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.101305" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014004" length="0.202610"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.101305" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014004" length="0.202610"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.101305"/><mass value="0.50000"/><inertia ixx="8.2102e-03" ixy="0" ixz="0" iyy="8.2102e-03" iyz="0" izz="8.2102e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.012783 0.004492 -0.028369" rpy="3.133375 -0.445510 0.356966"/><geometry><cylinder radius="0.037887" length="0.062877"/></geometry></visual>
    <collision><origin xyz="0.012783 0.004492 -0.028369" rpy="3.133375 -0.445510 0.356966"/><geometry><cylinder radius="0.037887" length="0.062877"/></geometry></collision>
    <inertial><origin xyz="0.012783 0.004492 -0.028369"/><mass value="0.30000"/><inertia ixx="4.7442e-04" ixy="0" ixz="0" iyy="4.7442e-04" iyz="0" izz="4.7442e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.026476" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008611" length="0.052952"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026476" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008611" length="0.052952"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026476"/><mass value="0.01000"/><inertia ixx="1.1216e-05" ixy="0" ixz="0" iyy="1.1216e-05" iyz="0" izz="1.1216e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.011356" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015845 0.015845 0.022711"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011356" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015845 0.015845 0.022711"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011356"/><mass value="0.01000"/><inertia ixx="5.1580e-07" ixy="0" ixz="0" iyy="5.1580e-07" iyz="0" izz="5.1580e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.002036 0.002925 -0.002287" rpy="2.662559 -0.916463 1.542365"/><geometry><cylinder radius="0.007234" length="0.008470"/></geometry></visual>
    <collision><origin xyz="0.002036 0.002925 -0.002287" rpy="2.662559 -0.916463 1.542365"/><geometry><cylinder radius="0.007234" length="0.008470"/></geometry></collision>
    <inertial><origin xyz="0.002036 0.002925 -0.002287"/><mass value="0.01000"/><inertia ixx="2.8695e-07" ixy="0" ixz="0" iyy="2.8695e-07" iyz="0" izz="2.8695e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.204071 0.665521 -1.495951"/><geometry><sphere radius="0.007829"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.204071 0.665521 -1.495951"/><geometry><sphere radius="0.007829"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2257e-07" ixy="0" ixz="0" iyy="1.2257e-07" iyz="0" izz="1.2257e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022211" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015657 0.015657 0.044422"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022211" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015657 0.015657 0.044422"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022211"/><mass value="0.01000"/><inertia ixx="1.9733e-06" ixy="0" ixz="0" iyy="1.9733e-06" iyz="0" izz="1.9733e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.005592 0.000831 0.011005" rpy="-0.238900 -0.414054 0.396796"/><geometry><box size="0.014405 0.014405 0.024745"/></geometry></visual>
    <collision><origin xyz="-0.005592 0.000831 0.011005" rpy="-0.238900 -0.414054 0.396796"/><geometry><box size="0.014405 0.014405 0.024745"/></geometry></collision>
    <inertial><origin xyz="-0.005592 0.000831 0.011005"/><mass value="0.01000"/><inertia ixx="6.1232e-07" ixy="0" ixz="0" iyy="6.1232e-07" iyz="0" izz="6.1232e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.588740 -0.446506 0.912016"/><geometry><sphere radius="0.007829"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.588740 -0.446506 0.912016"/><geometry><sphere radius="0.007829"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2257e-07" ixy="0" ixz="0" iyy="1.2257e-07" iyz="0" izz="1.2257e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.043201" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015657 0.015657 0.086402"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.043201" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015657 0.015657 0.086402"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.043201"/><mass value="0.01000"/><inertia ixx="7.4653e-06" ixy="0" ixz="0" iyy="7.4653e-06" iyz="0" izz="7.4653e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.010232" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014405 0.014405 0.020464"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010232" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014405 0.014405 0.020464"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010232"/><mass value="0.01000"/><inertia ixx="4.1876e-07" ixy="0" ixz="0" iyy="4.1876e-07" iyz="0" izz="4.1876e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="1.031312 1.112721 -1.483231"/><geometry><sphere radius="0.007829"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="1.031312 1.112721 -1.483231"/><geometry><sphere radius="0.007829"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.2257e-07" ixy="0" ixz="0" iyy="1.2257e-07" iyz="0" izz="1.2257e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.013758 -0.016385 0.013786" rpy="-0.224150 0.981777 -1.139949"/><geometry><box size="0.015657 0.015657 0.050903"/></geometry></visual>
    <collision><origin xyz="0.013758 -0.016385 0.013786" rpy="-0.224150 0.981777 -1.139949"/><geometry><box size="0.015657 0.015657 0.050903"/></geometry></collision>
    <inertial><origin xyz="0.013758 -0.016385 0.013786"/><mass value="0.01000"/><inertia ixx="2.5911e-06" ixy="0" ixz="0" iyy="2.5911e-06" iyz="0" izz="2.5911e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.021198" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007202" length="0.042396"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021198" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007202" length="0.042396"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021198"/><mass value="0.01000"/><inertia ixx="7.1897e-06" ixy="0" ixz="0" iyy="7.1897e-06" iyz="0" izz="7.1897e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007829"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007829"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2257e-07" ixy="0" ixz="0" iyy="1.2257e-07" iyz="0" izz="1.2257e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.025010" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015657 0.015657 0.050021"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025010" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015657 0.015657 0.050021"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025010"/><mass value="0.01000"/><inertia ixx="2.5021e-06" ixy="0" ixz="0" iyy="2.5021e-06" iyz="0" izz="2.5021e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.019879" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014405 0.014405 0.039757"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019879" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014405 0.014405 0.039757"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019879"/><mass value="0.01000"/><inertia ixx="1.5807e-06" ixy="0" ixz="0" iyy="1.5807e-06" iyz="0" izz="1.5807e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.018863 -0.039887" rpy="-1.562892 -0.353414 -0.448259"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.040135 0.040827 -0.032535" rpy="1.987178 0.163506 -1.585587"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68781" upper="-0.02902" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.052952" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04978" upper="0.79125" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.022711" rpy="2.234422 -0.501512 1.551063"/>
    <axis xyz="0.017302 0.608384 0.793454"/>
    <limit lower="-0.15564" upper="1.04087" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.004072 0.005851 -0.004575" rpy="-2.366610 -0.953020 2.557849"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.013819 0.005504 -0.073474" rpy="2.809406 -0.175719 -1.214128"/>
    <axis xyz="-0.985865 0.051560 -0.159410"/>
    <limit lower="-0.40419" upper="0.40419" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.204071 0.665521 -1.495951"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.044422" rpy="0.075383 0.468981 -0.328373"/>
    <axis xyz="0.844367 0.353808 0.402324"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.022084 0.014806 -0.068276" rpy="2.082763 -0.031965 1.289222"/>
    <axis xyz="0.804402 -0.319477 -0.500871"/>
    <limit lower="-0.20186" upper="0.20186" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.588740 -0.446506 0.912016"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.086402" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.032745 0.017613 -0.063028" rpy="2.580047 -0.891617 -1.638512"/>
    <axis xyz="0.579023 -0.721648 0.379416"/>
    <limit lower="0.00000" upper="0.43221" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.568149 -0.223377 -1.532831"/>
    <axis xyz="-0.232019 0.504775 0.831486"/>
    <limit lower="-1.17812" upper="0.08956" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.027515 -0.032770 0.027571" rpy="-0.224150 0.981777 -1.139949"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.34028" upper="-0.19184" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.82705" offset="-0.31591"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.042396" rpy="-2.843896 0.040514 -2.390369"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.043589 0.019926 -0.057776" rpy="3.133501 -0.411527 0.356661"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.42742" upper="0.42742" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04596" upper="-0.01014" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.050021" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01672" upper="1.23570" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.039757" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
