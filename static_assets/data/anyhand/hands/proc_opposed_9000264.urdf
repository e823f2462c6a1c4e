<?xml version="1.0"?>
<robot name="proc_opposed_9000264">
  <link name="post">
    <visual><origin xyz="-0.018312 0.019936 -0.085627" rpy="2.944018 0.235468 -1.537017"/><geometry><cylinder radius="0.018307" length="0.179608"/></geometry></visual>
    <collision><origin xyz="-0.018312 0.019936 -0.085627" rpy="2.944018 0.235468 -1.537017"/><geometry><cylinder radius="0.018307" length="0.179608"/></geometry></collision>
    <inertial><origin xyz="-0.018312 0.019936 -0.085627"/><mass value="0.50000"/><inertia ixx="6.4518e-03" ixy="0" ixz="0" iyy="6.4518e-03" iyz="0" izz="6.4518e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.002590 -0.019616 -0.011792" rpy="2.354590 -0.759498 -0.470249"/><geometry><box size="0.078171 0.074430 0.046068"/></geometry></visual>
    <collision><origin xyz="0.002590 -0.019616 -0.011792" rpy="2.354590 -0.759498 -0.470249"/><geometry><box size="0.078171 0.074430 0.046068"/></geometry></collision>
    <inertial><origin xyz="0.002590 -0.019616 -0.011792"/><mass value="0.30000"/><inertia ixx="1.8332e-04" ixy="0" ixz="0" iyy="1.8332e-04" iyz="0" izz="1.8332e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.048747" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009387" length="0.097495"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.048747" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009387" length="0.097495"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.048747"/><mass value="0.01000"/><inertia ixx="3.8021e-05" ixy="0" ixz="0" iyy="3.8021e-05" iyz="0" izz="3.8021e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.015882" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018774 0.018774 0.031764"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015882" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018774 0.018774 0.031764"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015882"/><mass value="0.01000"/><inertia ixx="1.0089e-06" ixy="0" ixz="0" iyy="1.0089e-06" iyz="0" izz="1.0089e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.011864" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017272 0.017272 0.023729"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011864" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017272 0.017272 0.023729"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011864"/><mass value="0.01000"/><inertia ixx="5.6304e-07" ixy="0" ixz="0" iyy="5.6304e-07" iyz="0" izz="5.6304e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.008817" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015770 0.015770 0.017634"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008817" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015770 0.015770 0.017634"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008817"/><mass value="0.01000"/><inertia ixx="3.1095e-07" ixy="0" ixz="0" iyy="3.1095e-07" iyz="0" izz="3.1095e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.020050" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009387" length="0.040100"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020050" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009387" length="0.040100"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020050"/><mass value="0.01000"/><inertia ixx="6.4319e-06" ixy="0" ixz="0" iyy="6.4319e-06" iyz="0" izz="6.4319e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.019218" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017272 0.017272 0.038436"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019218" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017272 0.017272 0.038436"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019218"/><mass value="0.01000"/><inertia ixx="1.4773e-06" ixy="0" ixz="0" iyy="1.4773e-06" iyz="0" izz="1.4773e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.014472" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.014472"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014472" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.014472"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014472"/><mass value="0.01000"/><inertia ixx="8.3772e-07" ixy="0" ixz="0" iyy="8.3772e-07" iyz="0" izz="8.3772e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.012948 -0.004895 -0.013036" rpy="2.426702 -0.432629 -1.659278"/><geometry><cylinder radius="0.009387" length="0.038028"/></geometry></visual>
    <collision><origin xyz="-0.012948 -0.004895 -0.013036" rpy="2.426702 -0.432629 -1.659278"/><geometry><cylinder radius="0.009387" length="0.038028"/></geometry></collision>
    <inertial><origin xyz="-0.012948 -0.004895 -0.013036"/><mass value="0.01000"/><inertia ixx="5.7846e-06" ixy="0" ixz="0" iyy="5.7846e-06" iyz="0" izz="5.7846e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.005394 0.001031 -0.012870" rpy="-2.835394 -0.266707 -0.686939"/><geometry><cylinder radius="0.008636" length="0.027985"/></geometry></visual>
    <collision><origin xyz="0.005394 0.001031 -0.012870" rpy="-2.835394 -0.266707 -0.686939"/><geometry><cylinder radius="0.008636" length="0.027985"/></geometry></collision>
    <inertial><origin xyz="0.005394 0.001031 -0.012870"/><mass value="0.01000"/><inertia ixx="3.1327e-06" ixy="0" ixz="0" iyy="3.1327e-06" iyz="0" izz="3.1327e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.010128" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015770 0.015770 0.020256"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010128" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015770 0.015770 0.020256"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010128"/><mass value="0.01000"/><inertia ixx="4.1033e-07" ixy="0" ixz="0" iyy="4.1033e-07" iyz="0" izz="4.1033e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 0.000000 0.006789" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007134"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006789" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007134"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006789"/><mass value="0.01000"/><inertia ixx="2.0358e-07" ixy="0" ixz="0" iyy="2.0358e-07" iyz="0" izz="2.0358e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000408 -0.000444 0.001907" rpy="-2.105109 0.193449 -0.804924"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.028135 -0.050216 -0.034871" rpy="2.168099 -0.759498 -0.470249"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.07881" upper="0.24105" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.097495" rpy="1.378193 0.391274 -3.037315"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.005092 -0.067105 0.000519" rpy="2.267152 -0.759498 -0.470249"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24105" upper="1.07881" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.031764" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09224" upper="0.68064" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.023729" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.27045" upper="1.02538" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="0.84739" offset="0.39861"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.017634" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.007827 -0.030754 -0.059348" rpy="-2.548016 0.759498 2.671344"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65061" upper="0.29691" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.040100" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.16266" upper="0.06029" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.18515" offset="-0.34159"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.038436" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.12152" upper="0.88611" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.70141" offset="0.37977"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.041054 -0.047643 -0.023958" rpy="1.749567 -0.862189 3.025911"/>
    <axis xyz="0.080225 0.904315 -0.419259"/>
    <limit lower="-0.71310" upper="0.37805" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.025895 -0.009790 -0.026072" rpy="-0.938760 0.278457 -1.494666"/>
    <axis xyz="-0.745854 0.611751 -0.263556"/>
    <limit lower="-0.60922" upper="0.46040" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.88863" offset="0.07446"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.010787 0.002063 -0.025740" rpy="-2.835394 -0.266707 -0.686939"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.25515" upper="0.82174" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.89530" offset="0.13331"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.020256" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92814" upper="0.22990" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.96966" offset="-0.18667"/>
  </joint>
</robot>
