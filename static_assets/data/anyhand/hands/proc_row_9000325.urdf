<?xml version="1.0"?>
<robot name="proc_row_9000325">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.040563" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.088284 0.018156 0.081127"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.040563" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.088284 0.018156 0.081127"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.040563"/><mass value="0.30000"/><inertia ixx="2.3382e-04" ixy="0" ixz="0" iyy="2.3382e-04" iyz="0" izz="2.3382e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010158"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010158"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.0636e-07" ixy="0" ixz="0" iyy="2.0636e-07" iyz="0" izz="2.0636e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.004799 0.002981 -0.017261" rpy="3.043357 -0.301152 2.906611"/><geometry><cylinder radius="0.010158" length="0.036324"/></geometry></visual>
    <collision><origin xyz="-0.004799 0.002981 -0.017261" rpy="3.043357 -0.301152 2.906611"/><geometry><cylinder radius="0.010158" length="0.036324"/></geometry></collision>
    <inertial><origin xyz="-0.004799 0.002981 -0.017261"/><mass value="0.01000"/><inertia ixx="5.2776e-06" ixy="0" ixz="0" iyy="5.2776e-06" iyz="0" izz="5.2776e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.016244" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009345" length="0.032488"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016244" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009345" length="0.032488"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016244"/><mass value="0.01000"/><inertia ixx="4.2218e-06" ixy="0" ixz="0" iyy="4.2218e-06" iyz="0" izz="4.2218e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.003947 -0.003797 0.002923" rpy="-0.572572 -0.976295 1.427209"/><geometry><cylinder radius="0.008532" length="0.012416"/></geometry></visual>
    <collision><origin xyz="-0.003947 -0.003797 0.002923" rpy="-0.572572 -0.976295 1.427209"/><geometry><cylinder radius="0.008532" length="0.012416"/></geometry></collision>
    <inertial><origin xyz="-0.003947 -0.003797 0.002923"/><mass value="0.01000"/><inertia ixx="6.1664e-07" ixy="0" ixz="0" iyy="6.1664e-07" iyz="0" izz="6.1664e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009234"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009234"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7054e-07" ixy="0" ixz="0" iyy="1.7054e-07" iyz="0" izz="1.7054e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.032086" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009234" length="0.064172"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032086" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009234" length="0.064172"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032086"/><mass value="0.01000"/><inertia ixx="1.6472e-05" ixy="0" ixz="0" iyy="1.6472e-05" iyz="0" izz="1.6472e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.017178" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016991 0.016991 0.034357"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017178" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016991 0.016991 0.034357"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017178"/><mass value="0.01000"/><inertia ixx="1.1804e-06" ixy="0" ixz="0" iyy="1.1804e-06" iyz="0" izz="1.1804e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.001793 0.001758 0.003016" rpy="-0.000870 -0.694275 -2.364558"/><geometry><sphere radius="0.007849"/></geometry></visual>
    <collision><origin xyz="0.001793 0.001758 0.003016" rpy="-0.000870 -0.694275 -2.364558"/><geometry><sphere radius="0.007849"/></geometry></collision>
    <inertial><origin xyz="0.001793 0.001758 0.003016"/><mass value="0.00400"/><inertia ixx="9.8573e-08" ixy="0" ixz="0" iyy="9.8573e-08" iyz="0" izz="9.8573e-08"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.041655 -0.024318 0.017338" rpy="-1.570796 -0.000000 1.884159"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.23816" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="2.970602 0.267419 2.868638"/>
    <axis xyz="0.928751 -0.222347 -0.296621"/>
    <limit lower="-0.75082" upper="0.13943" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.009598 0.005961 -0.034522" rpy="3.043357 -0.301152 2.906611"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06823" upper="0.87602" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.032488" rpy="-0.914795 0.689119 -1.466766"/>
    <axis xyz="0.080147 0.554332 0.828428"/>
    <limit lower="0.00627" upper="0.61175" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.007895 -0.007594 0.005845" rpy="-0.572572 -0.976295 1.427209"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.002296 0.092361" rpy="0.000000 0.059854 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.42645" upper="0.42645" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17789" upper="1.28228" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.064172" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02861" upper="1.34075" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.034357" rpy="0.527788 -0.474400 2.234418"/>
  </joint>
</robot>
