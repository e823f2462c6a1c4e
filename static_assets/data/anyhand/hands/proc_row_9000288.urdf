<?xml version="1.0"?>
<robot name="proc_row_9000288">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.074323" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019227" length="0.148646"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.074323" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019227" length="0.148646"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.074323"/><mass value="0.50000"/><inertia ixx="4.4191e-03" ixy="0" ixz="0" iyy="4.4191e-03" iyz="0" izz="4.4191e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.027689 -0.015583 -0.034469" rpy="-2.921276 0.717434 2.957306"/><geometry><cylinder radius="0.041967" length="0.093758"/></geometry></visual>
    <collision><origin xyz="0.027689 -0.015583 -0.034469" rpy="-2.921276 0.717434 2.957306"/><geometry><cylinder radius="0.041967" length="0.093758"/></geometry></collision>
    <inertial><origin xyz="0.027689 -0.015583 -0.034469"/><mass value="0.30000"/><inertia ixx="1.0549e-03" ixy="0" ixz="0" iyy="1.0549e-03" iyz="0" izz="1.0549e-03"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.028327 0.001331 0.000133" rpy="-1.563608 -0.860005 -1.529283"/><geometry><box size="0.014372 0.014372 0.056717"/></geometry></visual>
    <collision><origin xyz="0.028327 0.001331 0.000133" rpy="-1.563608 -0.860005 -1.529283"/><geometry><box size="0.014372 0.014372 0.056717"/></geometry></collision>
    <inertial><origin xyz="0.028327 0.001331 0.000133"/><mass value="0.01000"/><inertia ixx="3.2169e-06" ixy="0" ixz="0" iyy="3.2169e-06" iyz="0" izz="3.2169e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.005306 -0.001356 0.007462" rpy="-0.309920 -0.561390 -2.850210"/><geometry><cylinder radius="0.006611" length="0.018513"/></geometry></visual>
    <collision><origin xyz="0.005306 -0.001356 0.007462" rpy="-0.309920 -0.561390 -2.850210"/><geometry><cylinder radius="0.006611" length="0.018513"/></geometry></collision>
    <inertial><origin xyz="0.005306 -0.001356 0.007462"/><mass value="0.01000"/><inertia ixx="1.3709e-06" ixy="0" ixz="0" iyy="1.3709e-06" iyz="0" izz="1.3709e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.004507" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006036" length="0.009015"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004507" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006036" length="0.009015"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004507"/><mass value="0.01000"/><inertia ixx="3.2505e-07" ixy="0" ixz="0" iyy="3.2505e-07" iyz="0" izz="3.2505e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.001975 0.002129 0.000945" rpy="1.201583 -0.540713 2.590108"/><geometry><sphere radius="0.006108"/></geometry></visual>
    <collision><origin xyz="0.001975 0.002129 0.000945" rpy="1.201583 -0.540713 2.590108"/><geometry><sphere radius="0.006108"/></geometry></collision>
    <inertial><origin xyz="0.001975 0.002129 0.000945"/><mass value="0.00400"/><inertia ixx="5.9690e-08" ixy="0" ixz="0" iyy="5.9690e-08" iyz="0" izz="5.9690e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.006837 0.025890 0.006980" rpy="-0.538134 -1.272624 -0.754404"/><geometry><box size="0.013065 0.013065 0.055344"/></geometry></visual>
    <collision><origin xyz="-0.006837 0.025890 0.006980" rpy="-0.538134 -1.272624 -0.754404"/><geometry><box size="0.013065 0.013065 0.055344"/></geometry></collision>
    <inertial><origin xyz="-0.006837 0.025890 0.006980"/><mass value="0.01000"/><inertia ixx="3.0630e-06" ixy="0" ixz="0" iyy="3.0630e-06" iyz="0" izz="3.0630e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.010391" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010391"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010391" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010391"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010391"/><mass value="0.01000"/><inertia ixx="4.3189e-07" ixy="0" ixz="0" iyy="4.3189e-07" iyz="0" izz="4.3189e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.002776" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005553"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002776" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005553"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002776"/><mass value="0.00400"/><inertia ixx="4.9331e-08" ixy="0" ixz="0" iyy="4.9331e-08" iyz="0" izz="4.9331e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.004351 0.017176 0.010469" rpy="-0.834305 0.711566 0.782660"/><geometry><box size="0.013065 0.013065 0.041160"/></geometry></visual>
    <collision><origin xyz="-0.004351 0.017176 0.010469" rpy="-0.834305 0.711566 0.782660"/><geometry><box size="0.013065 0.013065 0.041160"/></geometry></collision>
    <inertial><origin xyz="-0.004351 0.017176 0.010469"/><mass value="0.01000"/><inertia ixx="1.6941e-06" ixy="0" ixz="0" iyy="1.6941e-06" iyz="0" izz="1.6941e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012589" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006010" length="0.025178"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012589" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006010" length="0.025178"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012589"/><mass value="0.01000"/><inertia ixx="2.5358e-06" ixy="0" ixz="0" iyy="2.5358e-06" iyz="0" izz="2.5358e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.017027" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013065 0.013065 0.034054"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017027" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013065 0.013065 0.034054"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017027"/><mass value="0.01000"/><inertia ixx="1.1597e-06" ixy="0" ixz="0" iyy="1.1597e-06" iyz="0" izz="1.1597e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.013514" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012020 0.012020 0.027028"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013514" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012020 0.012020 0.027028"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013514"/><mass value="0.01000"/><inertia ixx="7.3051e-07" ixy="0" ixz="0" iyy="7.3051e-07" iyz="0" izz="7.3051e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.009632" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010975 0.010975 0.019265"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009632" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010975 0.010975 0.019265"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009632"/><mass value="0.01000"/><inertia ixx="3.7112e-07" ixy="0" ixz="0" iyy="3.7112e-07" iyz="0" izz="3.7112e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.028128 -0.043967" rpy="1.745494 -0.325795 -2.468449"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.030046 0.029805 -0.027592" rpy="1.791113 0.717434 2.957306"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.027428 -0.065448 0.015113" rpy="-2.189155 -0.778805 -0.650022"/>
    <axis xyz="-0.027077 0.651871 -0.757846"/>
    <limit lower="-0.98962" upper="0.09253" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.056654 0.002663 0.000266" rpy="0.653258 0.759876 0.698369"/>
    <axis xyz="-0.810833 -0.243185 0.532363"/>
    <limit lower="-0.00919" upper="0.81028" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.010612 -0.002712 0.014925" rpy="-0.309920 -0.561390 -2.850210"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15924" upper="1.12206" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.000000 0.000000 0.009015" rpy="1.153035 -0.703470 2.849216"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.076959 -0.036335 -0.060870" rpy="-2.558136 0.138849 1.576218"/>
    <axis xyz="0.214067 -0.201192 0.955875"/>
    <limit lower="0.07199" upper="1.00558" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.013674 0.051780 0.013961" rpy="-0.538134 -1.272624 -0.754404"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.51011" upper="0.16381" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.020782" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.060355 -0.034185 -0.075180" rpy="-1.355618 0.105176 -2.455700"/>
    <axis xyz="-0.536984 -0.534052 0.653021"/>
    <limit lower="-1.42267" upper="-0.02882" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.008701 0.034351 0.020938" rpy="-0.834305 0.711566 0.782660"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.53825" upper="-0.32683" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.79737" offset="-0.35385"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.025178" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.044385 -0.030186 -0.089817" rpy="-2.901091 0.807469 2.986500"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11556" upper="1.05768" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.034054" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00017" upper="0.94727" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.027028" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03109" upper="1.08235" effort="2" velocity="4"/>
  </joint>
</robot>
