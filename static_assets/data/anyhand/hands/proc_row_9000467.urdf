<?xml version="1.0"?>
<robot name="proc_row_9000467">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.002742 0.041833 -0.030838" rpy="2.422996 -0.664562 2.461976"/><geometry><box size="0.078559 0.029192 0.104086"/></geometry></visual>
    <collision><origin xyz="0.002742 0.041833 -0.030838" rpy="2.422996 -0.664562 2.461976"/><geometry><box size="0.078559 0.029192 0.104086"/></geometry></collision>
    <inertial><origin xyz="0.002742 0.041833 -0.030838"/><mass value="0.30000"/><inertia ixx="3.2502e-04" ixy="0" ixz="0" iyy="3.2502e-04" iyz="0" izz="3.2502e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.024524" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008710" length="0.049048"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024524" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008710" length="0.049048"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024524"/><mass value="0.01000"/><inertia ixx="9.6230e-06" ixy="0" ixz="0" iyy="9.6230e-06" iyz="0" izz="9.6230e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.008974" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016026 0.016026 0.017947"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008974" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016026 0.016026 0.017947"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008974"/><mass value="0.01000"/><inertia ixx="3.2210e-07" ixy="0" ixz="0" iyy="3.2210e-07" iyz="0" izz="3.2210e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.003702" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007403"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003702" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007403"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003702"/><mass value="0.00400"/><inertia ixx="8.7696e-08" ixy="0" ixz="0" iyy="8.7696e-08" iyz="0" izz="8.7696e-08"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007918"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007918"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2539e-07" ixy="0" ixz="0" iyy="1.2539e-07" iyz="0" izz="1.2539e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019249" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007918" length="0.038497"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019249" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007918" length="0.038497"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019249"/><mass value="0.01000"/><inertia ixx="5.9281e-06" ixy="0" ixz="0" iyy="5.9281e-06" iyz="0" izz="5.9281e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013520" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007285" length="0.027040"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013520" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007285" length="0.027040"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013520"/><mass value="0.01000"/><inertia ixx="2.9246e-06" ixy="0" ixz="0" iyy="2.9246e-06" iyz="0" izz="2.9246e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012411" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006651" length="0.024822"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012411" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006651" length="0.024822"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012411"/><mass value="0.01000"/><inertia ixx="2.4646e-06" ixy="0" ixz="0" iyy="2.4646e-06" iyz="0" izz="2.4646e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003365" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006730"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003365" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006730"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003365"/><mass value="0.00400"/><inertia ixx="7.2476e-08" ixy="0" ixz="0" iyy="7.2476e-08" iyz="0" izz="7.2476e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007918"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007918"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.2539e-07" ixy="0" ixz="0" iyy="1.2539e-07" iyz="0" izz="1.2539e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.022663 0.006242 -0.010837" rpy="2.193743 0.770489 2.303484"/><geometry><cylinder radius="0.007918" length="0.051769"/></geometry></visual>
    <collision><origin xyz="0.022663 0.006242 -0.010837" rpy="2.193743 0.770489 2.303484"/><geometry><cylinder radius="0.007918" length="0.051769"/></geometry></collision>
    <inertial><origin xyz="0.022663 0.006242 -0.010837"/><mass value="0.01000"/><inertia ixx="1.0720e-05" ixy="0" ixz="0" iyy="1.0720e-05" iyz="0" izz="1.0720e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.002483 0.005630 0.000149" rpy="1.542984 -0.520360 -2.712433"/><geometry><box size="0.014569 0.014569 0.012310"/></geometry></visual>
    <collision><origin xyz="-0.002483 0.005630 0.000149" rpy="1.542984 -0.520360 -2.712433"/><geometry><box size="0.014569 0.014569 0.012310"/></geometry></collision>
    <inertial><origin xyz="-0.002483 0.005630 0.000149"/><mass value="0.01000"/><inertia ixx="2.1226e-07" ixy="0" ixz="0" iyy="2.1226e-07" iyz="0" izz="2.1226e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.072316 -0.058321 -0.045712" rpy="-1.007083 -0.047648 2.222856"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.006434 -0.009811 -0.050027" rpy="2.466326 0.324211 -0.315239"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03564" upper="1.17906" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.049048" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04596" upper="1.12371" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="0.000000 0.000000 0.017947" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.020980 0.079412 -0.082806" rpy="2.410124 -0.682762 2.482607"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.25429" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11581" upper="0.73090" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.038497" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08567" upper="0.77852" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.027040" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18331" upper="0.60396" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.79528" offset="-0.06518"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.024822" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.013591 0.101929 -0.055334" rpy="2.381329 -0.719671 2.527227"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.31901" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="2.618981 -1.066555 3.026764"/>
    <axis xyz="0.479961 -0.533427 0.696486"/>
    <limit lower="-1.55214" upper="-0.02763" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.045326 0.012485 -0.021673" rpy="-0.170798 -1.418951 -1.225786"/>
    <axis xyz="-0.788959 -0.361031 0.497193"/>
    <limit lower="0.06658" upper="1.51726" effort="2" velocity="4"/>
  </joint>
</robot>
