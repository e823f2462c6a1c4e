<?xml version="1.0"?>
<robot name="proc_row_9000311">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.041892" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.098428 0.033360 0.083784"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041892" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.098428 0.033360 0.083784"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041892"/><mass value="0.30000"/><inertia ixx="2.9064e-04" ixy="0" ixz="0" iyy="2.9064e-04" iyz="0" izz="2.9064e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.015162 -0.000236 0.012881" rpy="-0.574317 -0.690208 -2.363671"/><geometry><cylinder radius="0.008104" length="0.039792"/></geometry></visual>
    <collision><origin xyz="0.015162 -0.000236 0.012881" rpy="-0.574317 -0.690208 -2.363671"/><geometry><cylinder radius="0.008104" length="0.039792"/></geometry></collision>
    <inertial><origin xyz="0.015162 -0.000236 0.012881"/><mass value="0.01000"/><inertia ixx="6.3336e-06" ixy="0" ixz="0" iyy="6.3336e-06" iyz="0" izz="6.3336e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.003308 0.003978 -0.014003" rpy="3.025664 0.335165 -1.217440"/><geometry><box size="0.014911 0.014911 0.029856"/></geometry></visual>
    <collision><origin xyz="-0.003308 0.003978 -0.014003" rpy="3.025664 0.335165 -1.217440"/><geometry><box size="0.014911 0.014911 0.029856"/></geometry></collision>
    <inertial><origin xyz="-0.003308 0.003978 -0.014003"/><mass value="0.01000"/><inertia ixx="8.9137e-07" ixy="0" ixz="0" iyy="8.9137e-07" iyz="0" izz="8.9137e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.003444" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006888"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003444" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006888"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003444"/><mass value="0.00400"/><inertia ixx="7.5916e-08" ixy="0" ixz="0" iyy="7.5916e-08" iyz="0" izz="7.5916e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016112" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014734 0.014734 0.032223"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016112" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014734 0.014734 0.032223"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016112"/><mass value="0.01000"/><inertia ixx="1.0384e-06" ixy="0" ixz="0" iyy="1.0384e-06" iyz="0" izz="1.0384e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.001362 0.001683 0.009721" rpy="-0.161761 0.148503 1.416592"/><geometry><box size="0.013555 0.013555 0.019918"/></geometry></visual>
    <collision><origin xyz="-0.001362 0.001683 0.009721" rpy="-0.161761 0.148503 1.416592"/><geometry><box size="0.013555 0.013555 0.019918"/></geometry></collision>
    <inertial><origin xyz="-0.001362 0.001683 0.009721"/><mass value="0.01000"/><inertia ixx="3.9671e-07" ixy="0" ixz="0" iyy="3.9671e-07" iyz="0" izz="3.9671e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.001630 0.000955 -0.007675" rpy="-2.968104 0.168567 -1.804539"/><geometry><box size="0.012377 0.012377 0.015809"/></geometry></visual>
    <collision><origin xyz="0.001630 0.000955 -0.007675" rpy="-2.968104 0.168567 -1.804539"/><geometry><box size="0.012377 0.012377 0.015809"/></geometry></collision>
    <inertial><origin xyz="0.001630 0.000955 -0.007675"/><mass value="0.01000"/><inertia ixx="2.4991e-07" ixy="0" ixz="0" iyy="2.4991e-07" iyz="0" izz="2.4991e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.026675 -0.021087 -0.041507" rpy="-2.872206 0.639298 2.906072"/><geometry><cylinder radius="0.007367" length="0.107314"/></geometry></visual>
    <collision><origin xyz="0.026675 -0.021087 -0.041507" rpy="-2.872206 0.639298 2.906072"/><geometry><cylinder radius="0.007367" length="0.107314"/></geometry></collision>
    <inertial><origin xyz="0.026675 -0.021087 -0.041507"/><mass value="0.01000"/><inertia ixx="4.6065e-05" ixy="0" ixz="0" iyy="4.6065e-05" iyz="0" izz="4.6065e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.012049" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014734 0.014734 0.024098"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012049" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014734 0.014734 0.024098"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012049"/><mass value="0.01000"/><inertia ixx="5.8073e-07" ixy="0" ixz="0" iyy="5.8073e-07" iyz="0" izz="5.8073e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.011854" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006778" length="0.023708"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011854" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006778" length="0.023708"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011854"/><mass value="0.01000"/><inertia ixx="2.2483e-06" ixy="0" ixz="0" iyy="2.2483e-06" iyz="0" izz="2.2483e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.010493" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012377 0.012377 0.020985"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010493" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012377 0.012377 0.020985"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010493"/><mass value="0.01000"/><inertia ixx="4.4039e-07" ixy="0" ixz="0" iyy="4.4039e-07" iyz="0" izz="4.4039e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.005874" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005874"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005874" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005874"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005874"/><mass value="0.01000"/><inertia ixx="1.3802e-07" ixy="0" ixz="0" iyy="1.3802e-07" iyz="0" izz="1.3802e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.002921 0.023219 0.015315" rpy="0.157153 0.983134 1.633782"/><geometry><cylinder radius="0.007367" length="0.055936"/></geometry></visual>
    <collision><origin xyz="0.002921 0.023219 0.015315" rpy="0.157153 0.983134 1.633782"/><geometry><cylinder radius="0.007367" length="0.055936"/></geometry></collision>
    <inertial><origin xyz="0.002921 0.023219 0.015315"/><mass value="0.01000"/><inertia ixx="1.2515e-05" ixy="0" ixz="0" iyy="1.2515e-05" iyz="0" izz="1.2515e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.004716 0.008002 0.018829" rpy="0.283098 0.365370 2.786668"/><geometry><box size="0.013555 0.013555 0.041990"/></geometry></visual>
    <collision><origin xyz="-0.004716 0.008002 0.018829" rpy="0.283098 0.365370 2.786668"/><geometry><box size="0.013555 0.013555 0.041990"/></geometry></collision>
    <inertial><origin xyz="-0.004716 0.008002 0.018829"/><mass value="0.01000"/><inertia ixx="1.7632e-06" ixy="0" ixz="0" iyy="1.7632e-06" iyz="0" izz="1.7632e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.045463 -0.032437 0.027358" rpy="1.108576 0.349897 -1.916213"/>
    <axis xyz="-0.549321 -0.541168 0.636697"/>
    <limit lower="0.07104" upper="1.58932" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.030324 -0.000472 0.025761" rpy="-2.878122 -0.466202 2.407693"/>
    <axis xyz="-0.326793 0.886011 0.328925"/>
    <limit lower="-1.93260" upper="-0.39115" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.94939" offset="-0.37371"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.006616 0.007957 -0.028005" rpy="3.025664 0.335165 -1.217440"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.034062 -0.002750 0.093151" rpy="0.000000 0.115161 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06634" upper="1.01564" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.032223" rpy="0.171472 0.137146 -1.416845"/>
    <axis xyz="-0.151904 -0.977258 0.147958"/>
    <limit lower="-0.91325" upper="0.02194" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.002723 0.003367 0.019441" rpy="2.901889 -0.396954 -0.342952"/>
    <axis xyz="0.228337 0.959018 0.167769"/>
    <limit lower="-1.26790" upper="0.19117" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.003260 0.001909 -0.015351" rpy="0.483620 1.085566 2.075555"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.011354 -0.001550 0.093151" rpy="-2.700146 -0.467569 2.702687"/>
    <axis xyz="0.780359 -0.187267 0.596632"/>
    <limit lower="-1.02004" upper="-0.03284" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.053349 -0.042174 -0.083015" rpy="-2.872206 0.639298 2.906072"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.011354 -0.004587 0.093151" rpy="0.000000 -0.105948 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.54772" upper="0.05228" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.024098" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.53947" upper="-0.07136" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.61352" offset="-0.15343"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.023708" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07833" upper="0.62309" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.74126" offset="0.16708"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.020985" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.88557" upper="-0.28123" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.84057" offset="-0.37517"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.011748" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.034062 0.002525 0.093151" rpy="0.962229 -0.105504 -1.603220"/>
    <axis xyz="0.034898 -0.553318 0.832239"/>
    <limit lower="-1.42983" upper="0.08813" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.005843 0.046439 0.030630" rpy="-0.166772 -0.605030 -1.018130"/>
    <axis xyz="-0.875779 0.324581 -0.357295"/>
    <limit lower="-0.05203" upper="1.60365" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.009432 0.016004 0.037658" rpy="0.283098 0.365370 2.786668"/>
  </joint>
</robot>
