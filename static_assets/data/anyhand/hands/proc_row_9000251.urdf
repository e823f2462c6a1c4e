<?xml version="1.0"?>
<robot name="proc_row_9000251">
  <link name="palm">
    <visual><origin xyz="-0.014618 -0.011455 -0.051069" rpy="2.794706 -0.037148 -1.008532"/><geometry><box size="0.081622 0.031443 0.108682"/></geometry></visual>
    <collision><origin xyz="-0.014618 -0.011455 -0.051069" rpy="2.794706 -0.037148 -1.008532"/><geometry><box size="0.081622 0.031443 0.108682"/></geometry></collision>
    <inertial><origin xyz="-0.014618 -0.011455 -0.051069"/><mass value="0.30000"/><inertia ixx="3.5435e-04" ixy="0" ixz="0" iyy="3.5435e-04" iyz="0" izz="3.5435e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.016704" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020134 0.020134 0.033408"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016704" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020134 0.020134 0.033408"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016704"/><mass value="0.01000"/><inertia ixx="1.1161e-06" ixy="0" ixz="0" iyy="1.1161e-06" iyz="0" izz="1.1161e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.010062" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009262" length="0.020125"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010062" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009262" length="0.020125"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010062"/><mass value="0.01000"/><inertia ixx="1.6200e-06" ixy="0" ixz="0" iyy="1.6200e-06" iyz="0" izz="1.6200e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.006272 0.004460 0.004475" rpy="0.407405 -0.991391 -1.094251"/><geometry><sphere radius="0.008903"/></geometry></visual>
    <collision><origin xyz="-0.006272 0.004460 0.004475" rpy="0.407405 -0.991391 -1.094251"/><geometry><sphere radius="0.008903"/></geometry></collision>
    <inertial><origin xyz="-0.006272 0.004460 0.004475"/><mass value="0.01000"/><inertia ixx="3.1703e-07" ixy="0" ixz="0" iyy="3.1703e-07" iyz="0" izz="3.1703e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.002615 0.002960 0.001645" rpy="-1.159953 0.273600 -0.606428"/><geometry><sphere radius="0.008557"/></geometry></visual>
    <collision><origin xyz="0.002615 0.002960 0.001645" rpy="-1.159953 0.273600 -0.606428"/><geometry><sphere radius="0.008557"/></geometry></collision>
    <inertial><origin xyz="0.002615 0.002960 0.001645"/><mass value="0.00400"/><inertia ixx="1.1716e-07" ixy="0" ixz="0" iyy="1.1716e-07" iyz="0" izz="1.1716e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.889995 0.432300 1.203751"/><geometry><sphere radius="0.009152"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.889995 0.432300 1.203751"/><geometry><sphere radius="0.009152"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6752e-07" ixy="0" ixz="0" iyy="1.6752e-07" iyz="0" izz="1.6752e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.024060" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018304 0.018304 0.048120"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024060" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018304 0.018304 0.048120"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024060"/><mass value="0.01000"/><inertia ixx="2.3155e-06" ixy="0" ixz="0" iyy="2.3155e-06" iyz="0" izz="2.3155e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.017081" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008420" length="0.034162"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017081" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008420" length="0.034162"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017081"/><mass value="0.01000"/><inertia ixx="4.6681e-06" ixy="0" ixz="0" iyy="4.6681e-06" iyz="0" izz="4.6681e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009152"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009152"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6752e-07" ixy="0" ixz="0" iyy="1.6752e-07" iyz="0" izz="1.6752e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016286" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009152" length="0.032571"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016286" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009152" length="0.032571"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016286"/><mass value="0.01000"/><inertia ixx="4.2435e-06" ixy="0" ixz="0" iyy="4.2435e-06" iyz="0" izz="4.2435e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.002503 -0.014905 -0.000310" rpy="-1.675376 1.372987 2.872673"/><geometry><box size="0.016840 0.016840 0.030233"/></geometry></visual>
    <collision><origin xyz="-0.002503 -0.014905 -0.000310" rpy="-1.675376 1.372987 2.872673"/><geometry><box size="0.016840 0.016840 0.030233"/></geometry></collision>
    <inertial><origin xyz="-0.002503 -0.014905 -0.000310"/><mass value="0.01000"/><inertia ixx="9.1406e-07" ixy="0" ixz="0" iyy="9.1406e-07" iyz="0" izz="9.1406e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.006681 0.004570 0.003455" rpy="1.162785 -0.145235 -2.108294"/><geometry><cylinder radius="0.007688" length="0.017603"/></geometry></visual>
    <collision><origin xyz="-0.006681 0.004570 0.003455" rpy="1.162785 -0.145235 -2.108294"/><geometry><cylinder radius="0.007688" length="0.017603"/></geometry></collision>
    <inertial><origin xyz="-0.006681 0.004570 0.003455"/><mass value="0.01000"/><inertia ixx="1.2394e-06" ixy="0" ixz="0" iyy="1.2394e-06" iyz="0" izz="1.2394e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009152"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009152"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6752e-07" ixy="0" ixz="0" iyy="1.6752e-07" iyz="0" izz="1.6752e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.004698 -0.005929 0.012846" rpy="-0.338582 -0.418830 2.954475"/><geometry><cylinder radius="0.009152" length="0.029814"/></geometry></visual>
    <collision><origin xyz="0.004698 -0.005929 0.012846" rpy="-0.338582 -0.418830 2.954475"/><geometry><cylinder radius="0.009152" length="0.029814"/></geometry></collision>
    <inertial><origin xyz="0.004698 -0.005929 0.012846"/><mass value="0.01000"/><inertia ixx="3.5556e-06" ixy="0" ixz="0" iyy="3.5556e-06" iyz="0" izz="3.5556e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012194" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016840 0.016840 0.024388"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012194" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016840 0.016840 0.024388"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012194"/><mass value="0.01000"/><inertia ixx="5.9479e-07" ixy="0" ixz="0" iyy="5.9479e-07" iyz="0" izz="5.9479e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.009274 -0.007600 0.000301" rpy="1.542400 -0.483588 0.897474"/><geometry><cylinder radius="0.007688" length="0.023987"/></geometry></visual>
    <collision><origin xyz="0.009274 -0.007600 0.000301" rpy="1.542400 -0.483588 0.897474"/><geometry><cylinder radius="0.007688" length="0.023987"/></geometry></collision>
    <inertial><origin xyz="0.009274 -0.007600 0.000301"/><mass value="0.01000"/><inertia ixx="2.3016e-06" ixy="0" ixz="0" iyy="2.3016e-06" iyz="0" izz="2.3016e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009152"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009152"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6752e-07" ixy="0" ixz="0" iyy="1.6752e-07" iyz="0" izz="1.6752e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.009487 -0.019155 -0.013635" rpy="2.175951 -0.332223 0.237983"/><geometry><box size="0.018304 0.018304 0.050709"/></geometry></visual>
    <collision><origin xyz="0.009487 -0.019155 -0.013635" rpy="2.175951 -0.332223 0.237983"/><geometry><box size="0.018304 0.018304 0.050709"/></geometry></collision>
    <inertial><origin xyz="0.009487 -0.019155 -0.013635"/><mass value="0.01000"/><inertia ixx="2.5714e-06" ixy="0" ixz="0" iyy="2.5714e-06" iyz="0" izz="2.5714e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.006050" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008420" length="0.012100"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006050" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008420" length="0.012100"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006050"/><mass value="0.01000"/><inertia ixx="5.8560e-07" ixy="0" ixz="0" iyy="5.8560e-07" iyz="0" izz="5.8560e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.000130 0.043612 -0.030534" rpy="1.752613 -0.299320 -3.034462"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74279" upper="0.05157" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.033408" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04788" upper="0.81075" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.020125" rpy="0.783636 0.781733 1.209064"/>
    <axis xyz="0.251157 -0.486524 0.836788"/>
    <limit lower="0.00924" upper="0.93121" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="0.95729" offset="0.10508"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="-0.012544 0.008919 0.008951" rpy="-3.098938 -1.344375 -2.864093"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.045551 -0.004246 -0.113520" rpy="-2.599073 -0.377286 0.227014"/>
    <axis xyz="0.704322 0.078004 0.705582"/>
    <limit lower="-0.36815" upper="0.36815" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.889995 0.432300 1.203751"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.44293" upper="0.13588" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.048120" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10199" upper="1.62324" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.031113 -0.014854 -0.115274" rpy="2.794927 -0.012547 -1.017425"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.47178" upper="0.47178" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13801" upper="0.60826" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.032571" rpy="-1.591600 0.166330 1.764108"/>
    <axis xyz="-0.189459 0.052214 -0.980499"/>
    <limit lower="0.02432" upper="0.79221" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.005006 -0.029810 -0.000620" rpy="1.942471 -0.447133 0.816658"/>
    <axis xyz="-0.506598 -0.849949 0.144724"/>
    <limit lower="-0.10366" upper="0.77058" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.00826" offset="-0.07817"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.013362 0.009141 0.006911" rpy="2.186631 -0.199052 0.406372"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.024176 -0.030049 -0.113851" rpy="2.791928 -0.128975 -0.975091"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.35044" upper="0.35044" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.432413 -0.320581 -2.810861"/>
    <axis xyz="-0.897619 0.169948 0.406692"/>
    <limit lower="0.09683" upper="1.14500" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.009395 -0.011858 0.025691" rpy="-0.338582 -0.418830 2.954475"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06254" upper="-0.08671" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.024388" rpy="-1.531147 -0.883882 -0.514417"/>
    <axis xyz="-0.552082 -0.692112 -0.464958"/>
    <limit lower="-1.08079" upper="0.15818" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.018547 -0.015200 0.000603" rpy="1.542400 -0.483588 0.897474"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.015692 -0.044298 -0.113084" rpy="2.794673 0.039517 -1.036239"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.41392" upper="0.41392" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-2.189416 -0.383522 -0.136897"/>
    <axis xyz="0.918676 0.222852 0.326145"/>
    <limit lower="-0.13900" upper="1.17865" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.018975 -0.038311 -0.027271" rpy="2.175951 -0.332223 0.237983"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04684" upper="1.00655" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.012100" rpy="-1.580196 -0.967675 -1.465052"/>
  </joint>
</robot>
