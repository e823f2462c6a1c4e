<?xml version="1.0"?>
<robot name="proc_circle_9000042">
  <link name="palm">
    <visual><origin xyz="-0.004369 0.017664 -0.018783" rpy="2.452740 0.375333 -2.480284"/><geometry><cylinder radius="0.052210" length="0.052303"/></geometry></visual>
    <collision><origin xyz="-0.004369 0.017664 -0.018783" rpy="2.452740 0.375333 -2.480284"/><geometry><cylinder radius="0.052210" length="0.052303"/></geometry></collision>
    <inertial><origin xyz="-0.004369 0.017664 -0.018783"/><mass value="0.30000"/><inertia ixx="3.2827e-04" ixy="0" ixz="0" iyy="3.2827e-04" iyz="0" izz="3.2827e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.001260 -0.002316 -0.003008" rpy="2.532598 0.410736 0.021799"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.001260 -0.002316 -0.003008" rpy="2.532598 0.410736 0.021799"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.001260 -0.002316 -0.003008"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021874" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009741" length="0.043748"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021874" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009741" length="0.043748"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021874"/><mass value="0.01000"/><inertia ixx="7.6556e-06" ixy="0" ixz="0" iyy="7.6556e-06" iyz="0" izz="7.6556e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.005735 -0.004456 0.010800" rpy="-0.371437 -0.472265 1.368692"/><geometry><cylinder radius="0.008962" length="0.026029"/></geometry></visual>
    <collision><origin xyz="-0.005735 -0.004456 0.010800" rpy="-0.371437 -0.472265 1.368692"/><geometry><cylinder radius="0.008962" length="0.026029"/></geometry></collision>
    <inertial><origin xyz="-0.005735 -0.004456 0.010800"/><mass value="0.01000"/><inertia ixx="2.7101e-06" ixy="0" ixz="0" iyy="2.7101e-06" iyz="0" izz="2.7101e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007614" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008183" length="0.015228"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007614" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008183" length="0.015228"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007614"/><mass value="0.01000"/><inertia ixx="9.2754e-07" ixy="0" ixz="0" iyy="9.2754e-07" iyz="0" izz="9.2754e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.054938" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019483 0.019483 0.109876"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054938" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019483 0.019483 0.109876"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054938"/><mass value="0.01000"/><inertia ixx="1.2073e-05" ixy="0" ixz="0" iyy="1.2073e-05" iyz="0" izz="1.2073e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.020429" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009741" length="0.040857"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.020429" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009741" length="0.040857"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.020429"/><mass value="0.01000"/><inertia ixx="6.6772e-06" ixy="0" ixz="0" iyy="6.6772e-06" iyz="0" izz="6.6772e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016890" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008962" length="0.033781"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016890" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008962" length="0.033781"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016890"/><mass value="0.01000"/><inertia ixx="4.5645e-06" ixy="0" ixz="0" iyy="4.5645e-06" iyz="0" izz="4.5645e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011433" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008183" length="0.022866"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011433" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008183" length="0.022866"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011433"/><mass value="0.01000"/><inertia ixx="2.0914e-06" ixy="0" ixz="0" iyy="2.0914e-06" iyz="0" izz="2.0914e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.004140" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008280"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004140" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008280"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004140"/><mass value="0.00400"/><inertia ixx="1.0970e-07" ixy="0" ixz="0" iyy="1.0970e-07" iyz="0" izz="1.0970e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.022024 0.013966 -0.014879" rpy="2.225486 0.620099 2.555539"/><geometry><box size="0.019483 0.019483 0.060050"/></geometry></visual>
    <collision><origin xyz="0.022024 0.013966 -0.014879" rpy="2.225486 0.620099 2.555539"/><geometry><box size="0.019483 0.019483 0.060050"/></geometry></collision>
    <inertial><origin xyz="0.022024 0.013966 -0.014879"/><mass value="0.01000"/><inertia ixx="3.6060e-06" ixy="0" ixz="0" iyy="3.6060e-06" iyz="0" izz="3.6060e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.021371" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017924 0.017924 0.042743"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.021371" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017924 0.017924 0.042743"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.021371"/><mass value="0.01000"/><inertia ixx="1.8269e-06" ixy="0" ixz="0" iyy="1.8269e-06" iyz="0" izz="1.8269e-06"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.723379 0.745081 -0.100604"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.471928 0.632795 -0.616337"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.020878 0.029900 -0.064045" rpy="3.098916 0.000000 2.532028"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.44873" upper="0.60778" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.043748" rpy="-0.391341 0.456327 -1.370321"/>
    <axis xyz="-0.178759 -0.872414 -0.454905"/>
    <limit lower="-0.90416" upper="0.15294" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.011470 -0.008912 0.021600" rpy="-0.371437 -0.472265 1.368692"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84437" upper="-0.09279" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.033206 -0.015076 -0.064045" rpy="3.118811 -0.000000 1.144610"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.37809" upper="1.61548" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.109876" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="-0.025512 -0.026059 -0.064045" rpy="2.955699 -0.000000 -0.774807"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.34746" upper="0.76454" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.040857" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19879" upper="0.90665" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.033781" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68529" upper="0.02786" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="-0.000000 -0.000000 0.022866" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="-0.033061 0.015391 -0.064045" rpy="-0.463948 0.816182 1.278083"/>
    <axis xyz="-0.678018 0.450106 -0.581116"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.044048 0.027933 -0.029757" rpy="2.225486 0.620099 2.555539"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
</robot>
