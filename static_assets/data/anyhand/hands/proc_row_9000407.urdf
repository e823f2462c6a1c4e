<?xml version="1.0"?>
<robot name="proc_row_9000407">
  <link name="post">
    <visual><origin xyz="0.033611 0.017013 -0.001898" rpy="1.818775 1.364312 2.282295"/><geometry><cylinder radius="0.020586" length="0.075438"/></geometry></visual>
    <collision><origin xyz="0.033611 0.017013 -0.001898" rpy="1.818775 1.364312 2.282295"/><geometry><cylinder radius="0.020586" length="0.075438"/></geometry></collision>
    <inertial><origin xyz="0.033611 0.017013 -0.001898"/><mass value="0.50000"/><inertia ixx="1.1382e-03" ixy="0" ixz="0" iyy="1.1382e-03" iyz="0" izz="1.1382e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.002171 0.011228 -0.035599" rpy="2.850932 0.111731 -2.593790"/><geometry><box size="0.094073 0.020396 0.074781"/></geometry></visual>
    <collision><origin xyz="-0.002171 0.011228 -0.035599" rpy="2.850932 0.111731 -2.593790"/><geometry><box size="0.094073 0.020396 0.074781"/></geometry></collision>
    <inertial><origin xyz="-0.002171 0.011228 -0.035599"/><mass value="0.30000"/><inertia ixx="2.6549e-04" ixy="0" ixz="0" iyy="2.6549e-04" iyz="0" izz="2.6549e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009457"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009457"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7887e-07" ixy="0" ixz="0" iyy="1.7887e-07" iyz="0" izz="1.7887e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021484" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009457" length="0.042967"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021484" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009457" length="0.042967"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021484"/><mass value="0.01000"/><inertia ixx="7.3847e-06" ixy="0" ixz="0" iyy="7.3847e-06" iyz="0" izz="7.3847e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000178 -0.006158 -0.010179" rpy="-2.633461 -0.204220 -2.763386"/><geometry><box size="0.017401 0.017401 0.023797"/></geometry></visual>
    <collision><origin xyz="0.000178 -0.006158 -0.010179" rpy="-2.633461 -0.204220 -2.763386"/><geometry><box size="0.017401 0.017401 0.023797"/></geometry></collision>
    <inertial><origin xyz="0.000178 -0.006158 -0.010179"/><mass value="0.01000"/><inertia ixx="5.6628e-07" ixy="0" ixz="0" iyy="5.6628e-07" iyz="0" izz="5.6628e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008597"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008597"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4782e-07" ixy="0" ixz="0" iyy="1.4782e-07" iyz="0" izz="1.4782e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.015129 0.008862 -0.010895" rpy="-2.127037 -0.029600 1.059303"/><geometry><cylinder radius="0.008597" length="0.041286"/></geometry></visual>
    <collision><origin xyz="-0.015129 0.008862 -0.010895" rpy="-2.127037 -0.029600 1.059303"/><geometry><cylinder radius="0.008597" length="0.041286"/></geometry></collision>
    <inertial><origin xyz="-0.015129 0.008862 -0.010895"/><mass value="0.01000"/><inertia ixx="6.8182e-06" ixy="0" ixz="0" iyy="6.8182e-06" iyz="0" izz="6.8182e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.017648" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015819 0.015819 0.035295"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017648" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015819 0.015819 0.035295"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017648"/><mass value="0.01000"/><inertia ixx="1.2458e-06" ixy="0" ixz="0" iyy="1.2458e-06" iyz="0" izz="1.2458e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.249903 -0.593470 1.961986"/><geometry><sphere radius="0.008597"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.249903 -0.593470 1.961986"/><geometry><sphere radius="0.008597"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4782e-07" ixy="0" ixz="0" iyy="1.4782e-07" iyz="0" izz="1.4782e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.011584 -0.000238 -0.003992" rpy="1.909956 0.204812 1.621882"/><geometry><cylinder radius="0.008597" length="0.024510"/></geometry></visual>
    <collision><origin xyz="0.011584 -0.000238 -0.003992" rpy="1.909956 0.204812 1.621882"/><geometry><cylinder radius="0.008597" length="0.024510"/></geometry></collision>
    <inertial><origin xyz="0.011584 -0.000238 -0.003992"/><mass value="0.01000"/><inertia ixx="2.4030e-06" ixy="0" ixz="0" iyy="2.4030e-06" iyz="0" izz="2.4030e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009778" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007909" length="0.019557"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009778" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007909" length="0.019557"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009778"/><mass value="0.01000"/><inertia ixx="1.5298e-06" ixy="0" ixz="0" iyy="1.5298e-06" iyz="0" izz="1.5298e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.005065 0.000847 -0.006969" rpy="-2.583453 -0.320576 -0.937729"/><geometry><cylinder radius="0.007222" length="0.017313"/></geometry></visual>
    <collision><origin xyz="0.005065 0.000847 -0.006969" rpy="-2.583453 -0.320576 -0.937729"/><geometry><cylinder radius="0.007222" length="0.017313"/></geometry></collision>
    <inertial><origin xyz="0.005065 0.000847 -0.006969"/><mass value="0.01000"/><inertia ixx="1.1990e-06" ixy="0" ixz="0" iyy="1.1990e-06" iyz="0" izz="1.1990e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.020598 0.014215 0.005073" rpy="0.961022 -1.051864 -2.445391"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.049242 -0.000089 -0.015215" rpy="1.768798 -0.241193 1.063180"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.04043" upper="1.04043" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.10054" upper="-0.09605" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.042967" rpy="-2.597498 -0.015001 -2.714368"/>
    <axis xyz="0.910017 0.361581 -0.202803"/>
    <limit lower="-1.46166" upper="-0.07766" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000357 -0.012317 -0.020358" rpy="-2.633461 -0.204220 -2.763386"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.020426 0.043067 -0.077338" rpy="2.845525 0.218915 -2.626597"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.46648" upper="0.46648" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.458699 0.822583 0.768204"/>
    <axis xyz="-0.489266 -0.871632 -0.029596"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.030259 0.017725 -0.021790" rpy="-2.127037 -0.029600 1.059303"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.030473 0.008408 -0.085165" rpy="2.973099 0.652272 -0.494038"/>
    <axis xyz="-0.843005 -0.497302 0.205021"/>
    <limit lower="-0.23913" upper="0.23913" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.884311 -0.923033 -1.310369"/>
    <axis xyz="-0.049996 0.977822 -0.203383"/>
    <limit lower="-0.07726" upper="0.76747" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.023168 -0.000476 -0.007984" rpy="1.909956 0.204812 1.621882"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.70226" upper="0.07891" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.019557" rpy="3.020659 -0.625022 -0.806023"/>
    <axis xyz="-0.561480 0.765143 -0.315113"/>
    <limit lower="-0.73985" upper="0.14844" effort="2" velocity="4"/>
  </joint>
</robot>
