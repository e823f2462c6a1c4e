<?xml version="1.0"?>
<robot name="proc_circle_9000142">
  <link name="post">
    <visual><origin xyz="0.017416 -0.011403 -0.049187" rpy="-3.120552 0.399833 2.615898"/><geometry><cylinder radius="0.017230" length="0.106820"/></geometry></visual>
    <collision><origin xyz="0.017416 -0.011403 -0.049187" rpy="-3.120552 0.399833 2.615898"/><geometry><cylinder radius="0.017230" length="0.106820"/></geometry></collision>
    <inertial><origin xyz="0.017416 -0.011403 -0.049187"/><mass value="0.50000"/><inertia ixx="2.2821e-03" ixy="0" ixz="0" iyy="2.2821e-03" iyz="0" izz="2.2821e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.008076 -0.000654 -0.008427" rpy="-2.419535 0.281770 1.345765"/><geometry><cylinder radius="0.058888" length="0.023381"/></geometry></visual>
    <collision><origin xyz="-0.008076 -0.000654 -0.008427" rpy="-2.419535 0.281770 1.345765"/><geometry><cylinder radius="0.058888" length="0.023381"/></geometry></collision>
    <inertial><origin xyz="-0.008076 -0.000654 -0.008427"/><mass value="0.30000"/><inertia ixx="4.1614e-04" ixy="0" ixz="0" iyy="4.1614e-04" iyz="0" izz="4.1614e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="2.421135 0.167841 2.198493"/><geometry><sphere radius="0.007201"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="2.421135 0.167841 2.198493"/><geometry><sphere radius="0.007201"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0370e-07" ixy="0" ixz="0" iyy="1.0370e-07" iyz="0" izz="1.0370e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.008217 -0.021828 -0.000516" rpy="1.592906 -0.008185 -0.360198"/><geometry><cylinder radius="0.007201" length="0.046658"/></geometry></visual>
    <collision><origin xyz="-0.008217 -0.021828 -0.000516" rpy="1.592906 -0.008185 -0.360198"/><geometry><cylinder radius="0.007201" length="0.046658"/></geometry></collision>
    <inertial><origin xyz="-0.008217 -0.021828 -0.000516"/><mass value="0.01000"/><inertia ixx="8.7080e-06" ixy="0" ixz="0" iyy="8.7080e-06" iyz="0" izz="8.7080e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.007328" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.013249 0.013249 0.014657"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007328" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.013249 0.013249 0.014657"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007328"/><mass value="0.01000"/><inertia ixx="2.1483e-07" ixy="0" ixz="0" iyy="2.1483e-07" iyz="0" izz="2.1483e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007201"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007201"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0370e-07" ixy="0" ixz="0" iyy="1.0370e-07" iyz="0" izz="1.0370e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.023533" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014401 0.014401 0.047066"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023533" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014401 0.014401 0.047066"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023533"/><mass value="0.01000"/><inertia ixx="2.2152e-06" ixy="0" ixz="0" iyy="2.2152e-06" iyz="0" izz="2.2152e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.020821" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013249 0.013249 0.041642"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.020821" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013249 0.013249 0.041642"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.020821"/><mass value="0.01000"/><inertia ixx="1.7341e-06" ixy="0" ixz="0" iyy="1.7341e-06" iyz="0" izz="1.7341e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007201"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007201"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0370e-07" ixy="0" ixz="0" iyy="1.0370e-07" iyz="0" izz="1.0370e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.026286" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014401 0.014401 0.052573"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026286" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014401 0.014401 0.052573"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026286"/><mass value="0.01000"/><inertia ixx="2.7639e-06" ixy="0" ixz="0" iyy="2.7639e-06" iyz="0" izz="2.7639e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.009595 0.005273 0.013365" rpy="0.306301 -0.624334 -0.998471"/><geometry><cylinder radius="0.006625" length="0.034555"/></geometry></visual>
    <collision><origin xyz="-0.009595 0.005273 0.013365" rpy="0.306301 -0.624334 -0.998471"/><geometry><cylinder radius="0.006625" length="0.034555"/></geometry></collision>
    <inertial><origin xyz="-0.009595 0.005273 0.013365"/><mass value="0.01000"/><inertia ixx="4.7761e-06" ixy="0" ixz="0" iyy="4.7761e-06" iyz="0" izz="4.7761e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.003384 -0.003845 -0.000626" rpy="-1.824658 1.066611 2.196529"/><geometry><box size="0.012097 0.012097 0.010320"/></geometry></visual>
    <collision><origin xyz="-0.003384 -0.003845 -0.000626" rpy="-1.824658 1.066611 2.196529"/><geometry><box size="0.012097 0.012097 0.010320"/></geometry></collision>
    <inertial><origin xyz="-0.003384 -0.003845 -0.000626"/><mass value="0.01000"/><inertia ixx="1.4634e-07" ixy="0" ixz="0" iyy="1.4634e-07" iyz="0" izz="1.4634e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007201"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007201"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0370e-07" ixy="0" ixz="0" iyy="1.0370e-07" iyz="0" izz="1.0370e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.013040 -0.031224 -0.034107" rpy="2.514919 0.502374 0.982476"/><geometry><cylinder radius="0.007201" length="0.096088"/></geometry></visual>
    <collision><origin xyz="0.013040 -0.031224 -0.034107" rpy="2.514919 0.502374 0.982476"/><geometry><cylinder radius="0.007201" length="0.096088"/></geometry></collision>
    <inertial><origin xyz="0.013040 -0.031224 -0.034107"/><mass value="0.01000"/><inertia ixx="3.6932e-05" ixy="0" ixz="0" iyy="3.6932e-05" iyz="0" izz="3.6932e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003060" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006121"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003060" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006121"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003060"/><mass value="0.00400"/><inertia ixx="5.9937e-08" ixy="0" ixz="0" iyy="5.9937e-08" iyz="0" izz="5.9937e-08"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007201"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007201"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.0370e-07" ixy="0" ixz="0" iyy="1.0370e-07" iyz="0" izz="1.0370e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.015675" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007201" length="0.031350"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015675" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007201" length="0.031350"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015675"/><mass value="0.01000"/><inertia ixx="3.9313e-06" ixy="0" ixz="0" iyy="3.9313e-06" iyz="0" izz="3.9313e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013157" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013249 0.013249 0.026313"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013157" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013249 0.013249 0.026313"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013157"/><mass value="0.01000"/><inertia ixx="6.9238e-07" ixy="0" ixz="0" iyy="6.9238e-07" iyz="0" izz="6.9238e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.007274 -0.000461 0.007888" rpy="0.724274 0.197183 -1.725409"/><geometry><cylinder radius="0.006049" length="0.021479"/></geometry></visual>
    <collision><origin xyz="-0.007274 -0.000461 0.007888" rpy="0.724274 0.197183 -1.725409"/><geometry><cylinder radius="0.006049" length="0.021479"/></geometry></collision>
    <inertial><origin xyz="-0.007274 -0.000461 0.007888"/><mass value="0.01000"/><inertia ixx="1.8455e-06" ixy="0" ixz="0" iyy="1.8455e-06" iyz="0" izz="1.8455e-06"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.000000 0.000000 0.003060" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006121"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003060" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006121"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003060"/><mass value="0.00400"/><inertia ixx="5.9937e-08" ixy="0" ixz="0" iyy="5.9937e-08" iyz="0" izz="5.9937e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000652 0.000427 0.001842" rpy="-2.959983 0.371754 -0.773834"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.013222 0.041205 -0.035725" rpy="0.546515 1.171405 1.158109"/>
    <axis xyz="0.607701 0.285835 -0.740943"/>
    <limit lower="-0.40612" upper="0.40612" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.838893 -0.094726 2.446083"/>
    <axis xyz="0.935796 -0.352447 0.008185"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.016433 -0.043656 -0.001031" rpy="1.592906 -0.008185 -0.360198"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.014657" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.010076 0.003253 -0.055107" rpy="-2.398171 -0.036867 1.689948"/>
    <axis xyz="-0.000000 -0.000000 1.000000"/>
    <limit lower="-0.28953" upper="0.28953" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.48394" upper="1.34530" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.047066" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.35881" upper="1.33552" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.87158" offset="0.11298"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.041642" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.010711 -0.045241 -0.031425" rpy="3.124498 0.735500 0.425646"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.46452" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.97588" upper="0.24193" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.052573" rpy="0.375805 0.588767 1.014099"/>
    <axis xyz="-0.439419 0.682059 -0.584557"/>
    <limit lower="-0.76387" upper="-0.03354" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.019189 0.010547 0.026731" rpy="-2.554004 0.525275 0.557819"/>
    <axis xyz="0.282944 -0.391565 0.875568"/>
    <limit lower="-0.92795" upper="0.04545" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.051396 -0.021781 0.005746" rpy="2.157630 0.269678 -1.198415"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.40844" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.400290 -0.274860 1.040993"/>
    <axis xyz="0.486394 0.729089 -0.481508"/>
    <limit lower="-0.29892" upper="1.03534" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="0.026079 -0.062448 -0.068213" rpy="2.514919 0.502374 0.982476"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="-0.050312 0.024829 0.001091" rpy="2.318254 -0.452286 -2.019794"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.37652" upper="0.37652" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.72319" upper="0.41569" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.031350" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08260" upper="0.65550" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.000000 0.000000 0.026313" rpy="-0.058403 0.744065 1.777524"/>
    <axis xyz="-0.151013 -0.968925 -0.195908"/>
    <limit lower="-0.04822" upper="0.83929" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_pad"/>
    <origin xyz="-0.014548 -0.000922 0.015776" rpy="0.724274 0.197183 -1.725409"/>
  </joint>
</robot>
