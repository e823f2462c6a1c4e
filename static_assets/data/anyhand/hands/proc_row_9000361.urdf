<?xml version="1.0"?>
<robot name="proc_row_9000361">
  <link name="post">
    <visual><origin xyz="0.025057 0.009874 0.000124" rpy="-1.562895 0.950560 -1.188984"/><geometry><cylinder radius="0.016475" length="0.053865"/></geometry></visual>
    <collision><origin xyz="0.025057 0.009874 0.000124" rpy="-1.562895 0.950560 -1.188984"/><geometry><cylinder radius="0.016475" length="0.053865"/></geometry></collision>
    <inertial><origin xyz="0.025057 0.009874 0.000124"/><mass value="0.50000"/><inertia ixx="5.8029e-04" ixy="0" ixz="0" iyy="5.8029e-04" iyz="0" izz="5.8029e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.033011" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.093504 0.025555 0.066022"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033011" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.093504 0.025555 0.066022"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033011"/><mass value="0.30000"/><inertia ixx="2.6229e-04" ixy="0" ixz="0" iyy="2.6229e-04" iyz="0" izz="2.6229e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.027640" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013378 0.013378 0.055280"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.027640" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013378 0.013378 0.055280"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.027640"/><mass value="0.01000"/><inertia ixx="3.0559e-06" ixy="0" ixz="0" iyy="3.0559e-06" iyz="0" izz="3.0559e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.008284 0.000657 0.000305" rpy="-1.505066 0.977623 1.546188"/><geometry><box size="0.012308 0.012308 0.016631"/></geometry></visual>
    <collision><origin xyz="-0.008284 0.000657 0.000305" rpy="-1.505066 0.977623 1.546188"/><geometry><box size="0.012308 0.012308 0.016631"/></geometry></collision>
    <inertial><origin xyz="-0.008284 0.000657 0.000305"/><mass value="0.01000"/><inertia ixx="2.7657e-07" ixy="0" ixz="0" iyy="2.7657e-07" iyz="0" izz="2.7657e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.002062 0.000677 0.003326" rpy="0.552401 0.180428 -2.171180"/><geometry><cylinder radius="0.005619" length="0.007943"/></geometry></visual>
    <collision><origin xyz="-0.002062 0.000677 0.003326" rpy="0.552401 0.180428 -2.171180"/><geometry><cylinder radius="0.005619" length="0.007943"/></geometry></collision>
    <inertial><origin xyz="-0.002062 0.000677 0.003326"/><mass value="0.01000"/><inertia ixx="2.5235e-07" ixy="0" ixz="0" iyy="2.5235e-07" iyz="0" izz="2.5235e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.018045" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012162 0.012162 0.036090"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018045" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012162 0.012162 0.036090"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018045"/><mass value="0.01000"/><inertia ixx="1.3025e-06" ixy="0" ixz="0" iyy="1.3025e-06" iyz="0" izz="1.3025e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008501" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005595" length="0.017001"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008501" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005595" length="0.017001"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008501"/><mass value="0.01000"/><inertia ixx="1.1561e-06" ixy="0" ixz="0" iyy="1.1561e-06" iyz="0" izz="1.1561e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.004293" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010216 0.010216 0.008586"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004293" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010216 0.010216 0.008586"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004293"/><mass value="0.01000"/><inertia ixx="1.0437e-07" ixy="0" ixz="0" iyy="1.0437e-07" iyz="0" izz="1.0437e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.041561" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006081" length="0.083122"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041561" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006081" length="0.083122"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041561"/><mass value="0.01000"/><inertia ixx="2.7637e-05" ixy="0" ixz="0" iyy="2.7637e-05" iyz="0" izz="2.7637e-05"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.012691" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012162 0.012162 0.025381"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012691" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012162 0.012162 0.025381"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012691"/><mass value="0.01000"/><inertia ixx="6.4422e-07" ixy="0" ixz="0" iyy="6.4422e-07" iyz="0" izz="6.4422e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.003056 -0.007992 -0.004011" rpy="-2.014384 -0.148392 -2.706176"/><geometry><box size="0.011189 0.011189 0.018899"/></geometry></visual>
    <collision><origin xyz="0.003056 -0.007992 -0.004011" rpy="-2.014384 -0.148392 -2.706176"/><geometry><box size="0.011189 0.011189 0.018899"/></geometry></collision>
    <inertial><origin xyz="0.003056 -0.007992 -0.004011"/><mass value="0.01000"/><inertia ixx="3.5718e-07" ixy="0" ixz="0" iyy="3.5718e-07" iyz="0" izz="3.5718e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.008917" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010216 0.010216 0.017833"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008917" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010216 0.010216 0.017833"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008917"/><mass value="0.01000"/><inertia ixx="3.1802e-07" ixy="0" ixz="0" iyy="3.1802e-07" iyz="0" izz="3.1802e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.006518" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.009243 0.009243 0.013035"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006518" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.009243 0.009243 0.013035"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006518"/><mass value="0.01000"/><inertia ixx="1.6992e-07" ixy="0" ixz="0" iyy="1.6992e-07" iyz="0" izz="1.6992e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.014511 0.001105 0.017893" rpy="-0.388928 -0.576445 -2.420922"/><geometry><box size="0.012162 0.012162 0.046128"/></geometry></visual>
    <collision><origin xyz="0.014511 0.001105 0.017893" rpy="-0.388928 -0.576445 -2.420922"/><geometry><box size="0.012162 0.012162 0.046128"/></geometry></collision>
    <inertial><origin xyz="0.014511 0.001105 0.017893"/><mass value="0.01000"/><inertia ixx="2.1278e-06" ixy="0" ixz="0" iyy="2.1278e-06" iyz="0" izz="2.1278e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.021006" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005595" length="0.042013"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021006" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005595" length="0.042013"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021006"/><mass value="0.01000"/><inertia ixx="7.0603e-06" ixy="0" ixz="0" iyy="7.0603e-06" iyz="0" izz="7.0603e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.019608 0.009597 -0.011580" rpy="0.007902 0.950560 -1.188984"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.042721 -0.027508 0.015186" rpy="-1.570796 -0.000000 2.219440"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03379" upper="0.91659" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.055280" rpy="1.135725 1.483571 -1.412242"/>
    <axis xyz="0.013755 0.558826 -0.829171"/>
    <limit lower="0.05704" upper="0.66684" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.016567 0.001314 0.000611" rpy="1.679752 -0.079747 -1.098140"/>
    <axis xyz="0.555788 0.811725 0.179450"/>
    <limit lower="-0.71265" upper="-0.03816" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.004124 0.001354 0.006652" rpy="1.365417 0.414025 2.287730"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.033004 -0.001464 0.074103" rpy="0.000000 -0.086737 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08567" upper="0.85103" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.036090" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03986" upper="1.01184" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.017001" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.19896" upper="0.00054" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-1.04545" offset="-0.09113"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.011001 -0.000015 0.074103" rpy="0.000000 -0.023999 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08317" upper="1.35728" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.011001 -0.002765 0.074103" rpy="0.000000 -0.040129 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.70706" upper="-0.03061" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.025381" rpy="-2.035968 -0.329356 -2.816640"/>
    <axis xyz="0.896730 0.417153 -0.147848"/>
    <limit lower="-0.69953" upper="0.01370" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.006113 -0.015983 -0.008022" rpy="-2.014384 -0.148392 -2.706176"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13077" upper="0.11089" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.017833" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67747" upper="0.11016" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.033004 -0.002049 0.074103" rpy="0.038372 -0.654797 2.530158"/>
    <axis xyz="-0.629947 -0.553255 0.545047"/>
    <limit lower="-0.07640" upper="1.54900" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.029022 0.002209 0.035786" rpy="-0.388928 -0.576445 -2.420922"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27813" upper="0.06104" effort="2" velocity="4"/>
  </joint>
</robot>
