<?xml version="1.0"?>
<robot name="proc_row_9000209">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.039063" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018005" length="0.078127"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039063" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018005" length="0.078127"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039063"/><mass value="0.50000"/><inertia ixx="1.2208e-03" ixy="0" ixz="0" iyy="1.2208e-03" iyz="0" izz="1.2208e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.009002 0.039635 -0.009065" rpy="1.826138 0.531803 3.049869"/><geometry><cylinder radius="0.044310" length="0.083287"/></geometry></visual>
    <collision><origin xyz="0.009002 0.039635 -0.009065" rpy="1.826138 0.531803 3.049869"/><geometry><cylinder radius="0.044310" length="0.083287"/></geometry></collision>
    <inertial><origin xyz="0.009002 0.039635 -0.009065"/><mass value="0.30000"/><inertia ixx="8.3240e-04" ixy="0" ixz="0" iyy="8.3240e-04" iyz="0" izz="8.3240e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008555"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008555"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4636e-07" ixy="0" ixz="0" iyy="1.4636e-07" iyz="0" izz="1.4636e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.024879" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008555" length="0.049759"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024879" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008555" length="0.049759"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024879"/><mass value="0.01000"/><inertia ixx="9.9037e-06" ixy="0" ixz="0" iyy="9.9037e-06" iyz="0" izz="9.9037e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.018332" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007870" length="0.036663"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018332" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007870" length="0.036663"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018332"/><mass value="0.01000"/><inertia ixx="5.3768e-06" ixy="0" ixz="0" iyy="5.3768e-06" iyz="0" izz="5.3768e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.013712" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015554 0.015554 0.027423"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013712" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015554 0.015554 0.027423"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013712"/><mass value="0.01000"/><inertia ixx="7.5204e-07" ixy="0" ixz="0" iyy="7.5204e-07" iyz="0" izz="7.5204e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008367" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014309 0.014309 0.016734"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008367" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014309 0.014309 0.016734"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008367"/><mass value="0.01000"/><inertia ixx="2.8002e-07" ixy="0" ixz="0" iyy="2.8002e-07" iyz="0" izz="2.8002e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.007076 -0.004070 0.000224" rpy="-1.541641 -0.347668 -2.102666"/><geometry><cylinder radius="0.006533" length="0.016332"/></geometry></visual>
    <collision><origin xyz="0.007076 -0.004070 0.000224" rpy="-1.541641 -0.347668 -2.102666"/><geometry><cylinder radius="0.006533" length="0.016332"/></geometry></collision>
    <inertial><origin xyz="0.007076 -0.004070 0.000224"/><mass value="0.01000"/><inertia ixx="1.0669e-06" ixy="0" ixz="0" iyy="1.0669e-06" iyz="0" izz="1.0669e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.002354" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005910" length="0.004708"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002354" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005910" length="0.004708"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002354"/><mass value="0.01000"/><inertia ixx="1.3973e-07" ixy="0" ixz="0" iyy="1.3973e-07" iyz="0" izz="1.3973e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.001941 -0.013436 0.011599" rpy="0.854698 -0.144755 -0.018611"/><geometry><box size="0.015554 0.015554 0.035711"/></geometry></visual>
    <collision><origin xyz="-0.001941 -0.013436 0.011599" rpy="0.854698 -0.144755 -0.018611"/><geometry><box size="0.015554 0.015554 0.035711"/></geometry></collision>
    <inertial><origin xyz="-0.001941 -0.013436 0.011599"/><mass value="0.01000"/><inertia ixx="1.2753e-06" ixy="0" ixz="0" iyy="1.2753e-06" iyz="0" izz="1.2753e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.010027 0.004240 -0.010183" rpy="-2.410439 -0.408623 1.587732"/><geometry><cylinder radius="0.007155" length="0.029814"/></geometry></visual>
    <collision><origin xyz="-0.010027 0.004240 -0.010183" rpy="-2.410439 -0.408623 1.587732"/><geometry><cylinder radius="0.007155" length="0.029814"/></geometry></collision>
    <inertial><origin xyz="-0.010027 0.004240 -0.010183"/><mass value="0.01000"/><inertia ixx="3.5556e-06" ixy="0" ixz="0" iyy="3.5556e-06" iyz="0" izz="3.5556e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.006413 0.019080 0.003662" rpy="-1.053515 -1.200412 -0.811918"/><geometry><cylinder radius="0.007777" length="0.040919"/></geometry></visual>
    <collision><origin xyz="0.006413 0.019080 0.003662" rpy="-1.053515 -1.200412 -0.811918"/><geometry><cylinder radius="0.007777" length="0.040919"/></geometry></collision>
    <inertial><origin xyz="0.006413 0.019080 0.003662"/><mass value="0.01000"/><inertia ixx="6.6975e-06" ixy="0" ixz="0" iyy="6.6975e-06" iyz="0" izz="6.6975e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.001122 0.003944 0.013063" rpy="0.303182 0.024618 -2.943082"/><geometry><box size="0.014309 0.014309 0.027384"/></geometry></visual>
    <collision><origin xyz="-0.001122 0.003944 0.013063" rpy="0.303182 0.024618 -2.943082"/><geometry><box size="0.014309 0.014309 0.027384"/></geometry></collision>
    <inertial><origin xyz="-0.001122 0.003944 0.013063"/><mass value="0.01000"/><inertia ixx="7.4986e-07" ixy="0" ixz="0" iyy="7.4986e-07" iyz="0" izz="7.4986e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.033775" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007777" length="0.067551"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.033775" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007777" length="0.067551"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.033775"/><mass value="0.01000"/><inertia ixx="1.8252e-05" ixy="0" ixz="0" iyy="1.8252e-05" iyz="0" izz="1.8252e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000891 -0.004597 -0.017864" rpy="2.973723 0.194665 0.659955"/><geometry><cylinder radius="0.007155" length="0.036934"/></geometry></visual>
    <collision><origin xyz="-0.000891 -0.004597 -0.017864" rpy="2.973723 0.194665 0.659955"/><geometry><cylinder radius="0.007155" length="0.036934"/></geometry></collision>
    <inertial><origin xyz="-0.000891 -0.004597 -0.017864"/><mass value="0.01000"/><inertia ixx="5.4565e-06" ixy="0" ixz="0" iyy="5.4565e-06" iyz="0" izz="5.4565e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.931927 -0.673958 -2.771829"/>
    <axis xyz="-0.728548 -0.672062 0.132479"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.596100 -0.073355 -2.986536"/>
    <axis xyz="0.190227 0.972262 -0.136091"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.028954 0.014214 -0.041575" rpy="0.833196 0.971769 -2.705982"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.066759 0.002174 -0.039986" rpy="2.740165 -0.979854 0.115564"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.78356" upper="0.78356" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.21763" upper="0.18415" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.049759" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.32776" upper="0.00169" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.87706" offset="-0.20982"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.036663" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.039854 0.086656 -0.009055" rpy="1.850254 0.520425 3.097883"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01105" upper="0.75113" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.027423" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80705" upper="0.16577" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.016734" rpy="-1.515858 -1.048210 -2.841406"/>
    <axis xyz="-0.476803 -0.810295 0.340706"/>
    <limit lower="0.02203" upper="0.62203" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.014152 -0.008139 0.000448" rpy="-1.541641 -0.347668 -2.102666"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04833" upper="0.73854" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.004708" rpy="2.360111 -0.883786 3.024844"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.028104 0.087039 -0.019046" rpy="0.996701 0.624240 3.084206"/>
    <axis xyz="0.989370 -0.018415 0.144250"/>
    <limit lower="-0.16868" upper="1.10800" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.003882 -0.026872 0.023197" rpy="2.585416 -0.113316 1.584587"/>
    <axis xyz="-0.015541 0.917537 0.397346"/>
    <limit lower="0.19011" upper="1.47763" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.93017" offset="0.39700"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.020054 0.008480 -0.020367" rpy="-2.410439 -0.408623 1.587732"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.016022 0.087634 -0.028444" rpy="-2.866020 -0.620531 2.294143"/>
    <axis xyz="-0.249077 0.262651 -0.932188"/>
    <limit lower="-1.34715" upper="0.08168" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.012827 0.038160 0.007325" rpy="1.250513 1.398626 2.222540"/>
    <axis xyz="0.980064 0.197150 0.024616"/>
    <limit lower="-1.42382" upper="-0.18830" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.79472" offset="-0.30321"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.002243 0.007888 0.026127" rpy="0.569050 -0.696289 2.953244"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.003893 0.088258 -0.037759" rpy="1.827217 0.531323 3.051997"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14997" upper="1.31647" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.067551" rpy="-2.889723 0.048255 0.682494"/>
    <axis xyz="-0.775099 -0.601501 0.193438"/>
    <limit lower="-1.14888" upper="0.14915" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.001782 -0.009194 -0.035727" rpy="2.973723 0.194665 0.659955"/>
  </joint>
</robot>
