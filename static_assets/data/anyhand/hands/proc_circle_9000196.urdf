<?xml version="1.0"?>
<robot name="proc_circle_9000196">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.064575" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015010" length="0.129151"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.064575" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015010" length="0.129151"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.064575"/><mass value="0.50000"/><inertia ixx="3.3360e-03" ixy="0" ixz="0" iyy="3.3360e-03" iyz="0" izz="3.3360e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015199" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.043381" length="0.030397"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015199" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.043381" length="0.030397"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015199"/><mass value="0.30000"/><inertia ixx="2.2583e-04" ixy="0" ixz="0" iyy="2.2583e-04" iyz="0" izz="2.2583e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003243 0.002338 -0.000131" rpy="1.697733 1.308482 2.318052"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003243 0.002338 -0.000131" rpy="1.697733 1.308482 2.318052"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003243 0.002338 -0.000131"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008666"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008666"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5021e-07" ixy="0" ixz="0" iyy="1.5021e-07" iyz="0" izz="1.5021e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007706 -0.002215 0.031010" rpy="-0.251118 -0.031349 1.729149"/><geometry><cylinder radius="0.008666" length="0.064060"/></geometry></visual>
    <collision><origin xyz="-0.007706 -0.002215 0.031010" rpy="-0.251118 -0.031349 1.729149"/><geometry><cylinder radius="0.008666" length="0.064060"/></geometry></collision>
    <inertial><origin xyz="-0.007706 -0.002215 0.031010"/><mass value="0.01000"/><inertia ixx="1.6415e-05" ixy="0" ixz="0" iyy="1.6415e-05" iyz="0" izz="1.6415e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.020488" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007973" length="0.040977"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020488" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007973" length="0.040977"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020488"/><mass value="0.01000"/><inertia ixx="6.7163e-06" ixy="0" ixz="0" iyy="6.7163e-06" iyz="0" izz="6.7163e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008666"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008666"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5021e-07" ixy="0" ixz="0" iyy="1.5021e-07" iyz="0" izz="1.5021e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019960" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017333 0.017333 0.039921"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019960" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017333 0.017333 0.039921"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019960"/><mass value="0.01000"/><inertia ixx="1.5937e-06" ixy="0" ixz="0" iyy="1.5937e-06" iyz="0" izz="1.5937e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.013856" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007973" length="0.027712"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013856" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007973" length="0.027712"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013856"/><mass value="0.01000"/><inertia ixx="3.0719e-06" ixy="0" ixz="0" iyy="3.0719e-06" iyz="0" izz="3.0719e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.009866 0.005785 -0.001041" rpy="1.665761 -0.296734 2.073264"/><geometry><box size="0.014559 0.014559 0.022967"/></geometry></visual>
    <collision><origin xyz="0.009866 0.005785 -0.001041" rpy="1.665761 -0.296734 2.073264"/><geometry><box size="0.014559 0.014559 0.022967"/></geometry></collision>
    <inertial><origin xyz="0.009866 0.005785 -0.001041"/><mass value="0.01000"/><inertia ixx="5.2750e-07" ixy="0" ixz="0" iyy="5.2750e-07" iyz="0" izz="5.2750e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.006406 0.001700 0.001676" rpy="1.223500 -0.766372 2.076222"/><geometry><sphere radius="0.006836"/></geometry></visual>
    <collision><origin xyz="0.006406 0.001700 0.001676" rpy="1.223500 -0.766372 2.076222"/><geometry><sphere radius="0.006836"/></geometry></collision>
    <inertial><origin xyz="0.006406 0.001700 0.001676"/><mass value="0.01000"/><inertia ixx="1.8693e-07" ixy="0" ixz="0" iyy="1.8693e-07" iyz="0" izz="1.8693e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.003437 -0.001243 0.000453" rpy="1.415985 -0.647861 1.317641"/><geometry><sphere radius="0.007366"/></geometry></visual>
    <collision><origin xyz="0.003437 -0.001243 0.000453" rpy="1.415985 -0.647861 1.317641"/><geometry><sphere radius="0.007366"/></geometry></collision>
    <inertial><origin xyz="0.003437 -0.001243 0.000453"/><mass value="0.00400"/><inertia ixx="8.6821e-08" ixy="0" ixz="0" iyy="8.6821e-08" iyz="0" izz="8.6821e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.699264 -0.953600 1.818543"/><geometry><sphere radius="0.008666"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.699264 -0.953600 1.818543"/><geometry><sphere radius="0.008666"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5021e-07" ixy="0" ixz="0" iyy="1.5021e-07" iyz="0" izz="1.5021e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.023493 0.013578 0.001673" rpy="1.490562 -0.695477 2.146330"/><geometry><cylinder radius="0.008666" length="0.054373"/></geometry></visual>
    <collision><origin xyz="0.023493 0.013578 0.001673" rpy="1.490562 -0.695477 2.146330"/><geometry><cylinder radius="0.008666" length="0.054373"/></geometry></collision>
    <inertial><origin xyz="0.023493 0.013578 0.001673"/><mass value="0.01000"/><inertia ixx="1.1826e-05" ixy="0" ixz="0" iyy="1.1826e-05" iyz="0" izz="1.1826e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.011660" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.011660"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011660" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.011660"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011660"/><mass value="0.01000"/><inertia ixx="5.4387e-07" ixy="0" ixz="0" iyy="5.4387e-07" iyz="0" izz="5.4387e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-2.100848 0.257841 2.066309"/><geometry><sphere radius="0.008666"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-2.100848 0.257841 2.066309"/><geometry><sphere radius="0.008666"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.5021e-07" ixy="0" ixz="0" iyy="1.5021e-07" iyz="0" izz="1.5021e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.011494 -0.000489 0.001117" rpy="1.298539 1.203228 1.273388"/><geometry><box size="0.017333 0.017333 0.023116"/></geometry></visual>
    <collision><origin xyz="0.011494 -0.000489 0.001117" rpy="1.298539 1.203228 1.273388"/><geometry><box size="0.017333 0.017333 0.023116"/></geometry></collision>
    <inertial><origin xyz="0.011494 -0.000489 0.001117"/><mass value="0.01000"/><inertia ixx="5.3436e-07" ixy="0" ixz="0" iyy="5.3436e-07" iyz="0" izz="5.3436e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009276" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015946 0.015946 0.018551"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009276" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.015946 0.015946 0.018551"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009276"/><mass value="0.01000"/><inertia ixx="3.4415e-07" ixy="0" ixz="0" iyy="3.4415e-07" iyz="0" izz="3.4415e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.008463 0.001192 -0.000564" rpy="-1.643962 -0.448821 1.462611"/><geometry><cylinder radius="0.007280" length="0.017130"/></geometry></visual>
    <collision><origin xyz="-0.008463 0.001192 -0.000564" rpy="-1.643962 -0.448821 1.462611"/><geometry><cylinder radius="0.007280" length="0.017130"/></geometry></collision>
    <inertial><origin xyz="-0.008463 0.001192 -0.000564"/><mass value="0.01000"/><inertia ixx="1.1737e-06" ixy="0" ixz="0" iyy="1.1737e-06" iyz="0" izz="1.1737e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.006708" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.013173 0.013173 0.013416"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.006708" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.013173 0.013173 0.013416"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.006708"/><mass value="0.01000"/><inertia ixx="1.8000e-07" ixy="0" ixz="0" iyy="1.8000e-07" iyz="0" izz="1.8000e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.140154 0.212322 1.392420"/>
    <axis xyz="-0.173448 0.969260 -0.174503"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000421 -0.000273 -0.001936" rpy="-2.963230 0.181563 -2.931977"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.514688 0.945432 0.305804"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.026825 0.010245 -0.041063" rpy="2.889539 -0.000000 1.935615"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.33879" upper="0.33879" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.071319 0.242974 -1.733902"/>
    <axis xyz="0.157614 -0.987003 -0.031344"/>
    <limit lower="-1.04661" upper="0.15619" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.015412 -0.004431 0.062020" rpy="-0.251118 -0.031349 1.729149"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.14720" upper="1.58375" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.007723 -0.027657 -0.041063" rpy="2.956409 -0.000000 0.272310"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.33879" upper="0.33879" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04661" upper="0.15619" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.039921" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67635" upper="-0.05729" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.027712" rpy="1.748905 -1.033499 2.690158"/>
    <axis xyz="-0.460543 0.838095 0.292398"/>
    <limit lower="-0.00951" upper="0.69412" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.019731 0.011569 -0.002083" rpy="-0.577883 0.170708 0.179449"/>
    <axis xyz="-0.348819 0.630355 0.693526"/>
    <limit lower="-0.13264" upper="0.82985" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="1.22577" offset="-0.07099"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.012811 0.003401 0.003352" rpy="0.089059 -0.165808 0.625686"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.026963 -0.009876 -0.041063" rpy="1.701521 -1.265282 0.842477"/>
    <axis xyz="-0.987099 -0.141911 -0.074147"/>
    <limit lower="-0.33879" upper="0.33879" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.475184 0.601391 -2.985195"/>
    <axis xyz="0.417872 -0.644065 -0.640752"/>
    <limit lower="-1.04661" upper="0.15619" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.046987 0.027157 0.003346" rpy="1.490562 -0.695477 2.146330"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18226" upper="1.51503" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.023321" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="-0.004701 0.028327 -0.041063" rpy="1.093593 -0.946723 0.829637"/>
    <axis xyz="0.697711 0.523651 0.488865"/>
    <limit lower="-0.33879" upper="0.33879" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-1.685667 0.544793 -2.613613"/>
    <axis xyz="-0.105305 -0.343572 0.933204"/>
    <limit lower="-1.04661" upper="0.15619" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.022987 -0.000978 0.002234" rpy="1.298539 1.203228 1.273388"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66774" upper="0.09635" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.018551" rpy="2.012672 1.416169 0.887123"/>
    <axis xyz="-0.097281 -0.895692 -0.433904"/>
    <limit lower="-0.53238" upper="0.12362" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.016926 0.002385 -0.001128" rpy="-1.643962 -0.448821 1.462611"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.11512" upper="0.63797" effort="2" velocity="4"/>
  </joint>
</robot>
