<?xml version="1.0"?>
<robot name="proc_opposed_9000077">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014689" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.048937 0.072298 0.029377"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014689" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.048937 0.072298 0.029377"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014689"/><mass value="0.30000"/><inertia ixx="1.5681e-04" ixy="0" ixz="0" iyy="1.5681e-04" iyz="0" izz="1.5681e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009299"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009299"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7295e-07" ixy="0" ixz="0" iyy="1.7295e-07" iyz="0" izz="1.7295e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.007676 0.015272 -0.006075" rpy="-2.384911 -1.092155 0.288814"/><geometry><box size="0.018598 0.018598 0.036279"/></geometry></visual>
    <collision><origin xyz="0.007676 0.015272 -0.006075" rpy="-2.384911 -1.092155 0.288814"/><geometry><box size="0.018598 0.018598 0.036279"/></geometry></collision>
    <inertial><origin xyz="0.007676 0.015272 -0.006075"/><mass value="0.01000"/><inertia ixx="1.3162e-06" ixy="0" ixz="0" iyy="1.3162e-06" iyz="0" izz="1.3162e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.009343 -0.009716 0.002374" rpy="-1.292170 0.888486 -2.157267"/><geometry><box size="0.017110 0.017110 0.027374"/></geometry></visual>
    <collision><origin xyz="0.009343 -0.009716 0.002374" rpy="-1.292170 0.888486 -2.157267"/><geometry><box size="0.017110 0.017110 0.027374"/></geometry></collision>
    <inertial><origin xyz="0.009343 -0.009716 0.002374"/><mass value="0.01000"/><inertia ixx="7.4932e-07" ixy="0" ixz="0" iyy="7.4932e-07" iyz="0" izz="7.4932e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.008797 -0.006116 -0.000024" rpy="-1.585950 -1.422847 2.193309"/><geometry><box size="0.015622 0.015622 0.021428"/></geometry></visual>
    <collision><origin xyz="-0.008797 -0.006116 -0.000024" rpy="-1.585950 -1.422847 2.193309"/><geometry><box size="0.015622 0.015622 0.021428"/></geometry></collision>
    <inertial><origin xyz="-0.008797 -0.006116 -0.000024"/><mass value="0.01000"/><inertia ixx="4.5918e-07" ixy="0" ixz="0" iyy="4.5918e-07" iyz="0" izz="4.5918e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.004261" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007067"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004261" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007067"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004261"/><mass value="0.01000"/><inertia ixx="1.9979e-07" ixy="0" ixz="0" iyy="1.9979e-07" iyz="0" izz="1.9979e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009299"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009299"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7295e-07" ixy="0" ixz="0" iyy="1.7295e-07" iyz="0" izz="1.7295e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.004896 -0.010803 0.013705" rpy="-0.371359 0.624116 -2.584111"/><geometry><cylinder radius="0.009299" length="0.036249"/></geometry></visual>
    <collision><origin xyz="-0.004896 -0.010803 0.013705" rpy="-0.371359 0.624116 -2.584111"/><geometry><cylinder radius="0.009299" length="0.036249"/></geometry></collision>
    <inertial><origin xyz="-0.004896 -0.010803 0.013705"/><mass value="0.01000"/><inertia ixx="5.2561e-06" ixy="0" ixz="0" iyy="5.2561e-06" iyz="0" izz="5.2561e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012889" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017110 0.017110 0.025777"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012889" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017110 0.017110 0.025777"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012889"/><mass value="0.01000"/><inertia ixx="6.6447e-07" ixy="0" ixz="0" iyy="6.6447e-07" iyz="0" izz="6.6447e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000744 0.004629 0.003921" rpy="-0.155230 0.864071 1.208530"/><geometry><cylinder radius="0.007811" length="0.012224"/></geometry></visual>
    <collision><origin xyz="0.000744 0.004629 0.003921" rpy="-0.155230 0.864071 1.208530"/><geometry><cylinder radius="0.007811" length="0.012224"/></geometry></collision>
    <inertial><origin xyz="0.000744 0.004629 0.003921"/><mass value="0.01000"/><inertia ixx="5.9775e-07" ixy="0" ixz="0" iyy="5.9775e-07" iyz="0" izz="5.9775e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.001121 0.004165 -0.002316" rpy="2.084460 0.273578 -2.727341"/><geometry><sphere radius="0.007067"/></geometry></visual>
    <collision><origin xyz="-0.001121 0.004165 -0.002316" rpy="2.084460 0.273578 -2.727341"/><geometry><sphere radius="0.007067"/></geometry></collision>
    <inertial><origin xyz="-0.001121 0.004165 -0.002316"/><mass value="0.01000"/><inertia ixx="1.9979e-07" ixy="0" ixz="0" iyy="1.9979e-07" iyz="0" izz="1.9979e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.598724 -0.837523 2.129741"/><geometry><sphere radius="0.009299"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.598724 -0.837523 2.129741"/><geometry><sphere radius="0.009299"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7295e-07" ixy="0" ixz="0" iyy="1.7295e-07" iyz="0" izz="1.7295e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.023246" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018598 0.018598 0.046491"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023246" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018598 0.018598 0.046491"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023246"/><mass value="0.01000"/><inertia ixx="2.1615e-06" ixy="0" ixz="0" iyy="2.1615e-06" iyz="0" izz="2.1615e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.007654" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008555"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007654" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008555"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007654"/><mass value="0.01000"/><inertia ixx="2.9276e-07" ixy="0" ixz="0" iyy="2.9276e-07" iyz="0" izz="2.9276e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.054447 0.062489 0.015672" rpy="-2.345446 1.155715 1.655671"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.011170 0.022850 0.040676" rpy="-0.073308 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.22079" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.949388 -0.436914 1.061834"/>
    <axis xyz="0.441498 0.131178 0.887621"/>
    <limit lower="-0.21399" upper="0.81937" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.015351 0.030543 -0.012150" rpy="-2.545337 0.835126 0.291508"/>
    <axis xyz="0.348983 0.525216 0.776118"/>
    <limit lower="-0.71197" upper="0.09467" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.018686 -0.019432 0.004748" rpy="-2.351980 -0.269703 2.755276"/>
    <axis xyz="-0.085951 0.119758 0.989075"/>
    <limit lower="0.09598" upper="0.70407" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.017594 -0.012232 -0.000048" rpy="-1.585950 -1.422847 2.193309"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07171" upper="0.89737" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.008523" rpy="2.723539 -0.862637 0.056934"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.011170 0.022850 0.040676" rpy="-0.070128 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.38177" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.667521 0.273511 2.367705"/>
    <axis xyz="0.688614 0.429314 0.584380"/>
    <limit lower="-0.57119" upper="0.36233" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.009791 -0.021606 0.027411" rpy="-0.371359 0.624116 -2.584111"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02804" upper="0.63148" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.025777" rpy="0.868013 -0.122003 -1.336819"/>
    <axis xyz="-0.230125 -0.607202 0.760492"/>
    <limit lower="-0.60157" upper="0.10419" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.001488 0.009258 0.007842" rpy="1.793459 -0.600222 -1.365479"/>
    <axis xyz="-0.881374 -0.387536 -0.270178"/>
    <limit lower="0.02894" upper="0.68888" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.79339" offset="0.16160"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.000000 -0.022850 0.040676" rpy="-1.391449 0.875935 0.983236"/>
    <axis xyz="0.858487 0.512495 0.018690"/>
    <limit lower="0.00000" upper="0.37292" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.598724 -0.837523 2.129741"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91190" upper="0.19640" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.046491" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85298" upper="0.33417" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.98092" offset="0.09152"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.015307" rpy="0.249790 -0.332523 0.347353"/>
  </joint>
</robot>
