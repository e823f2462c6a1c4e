<?xml version="1.0"?>
<robot name="proc_row_9000428">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.014421 -0.016874 -0.046921" rpy="3.081885 0.438077 2.137972"/><geometry><box size="0.080903 0.026029 0.103812"/></geometry></visual>
    <collision><origin xyz="0.014421 -0.016874 -0.046921" rpy="3.081885 0.438077 2.137972"/><geometry><box size="0.080903 0.026029 0.103812"/></geometry></collision>
    <inertial><origin xyz="0.014421 -0.016874 -0.046921"/><mass value="0.30000"/><inertia ixx="3.2331e-04" ixy="0" ixz="0" iyy="3.2331e-04" iyz="0" izz="3.2331e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010489"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010489"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2003e-07" ixy="0" ixz="0" iyy="2.2003e-07" iyz="0" izz="2.2003e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.011130 0.002869 -0.009986" rpy="2.692323 -0.755263 0.865308"/><geometry><box size="0.020978 0.020978 0.030451"/></geometry></visual>
    <collision><origin xyz="0.011130 0.002869 -0.009986" rpy="2.692323 -0.755263 0.865308"/><geometry><box size="0.020978 0.020978 0.030451"/></geometry></collision>
    <inertial><origin xyz="0.011130 0.002869 -0.009986"/><mass value="0.01000"/><inertia ixx="9.2727e-07" ixy="0" ixz="0" iyy="9.2727e-07" iyz="0" izz="9.2727e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.001571 0.005223 -0.012381" rpy="2.783616 0.214483 -2.332173"/><geometry><box size="0.019299 0.019299 0.027058"/></geometry></visual>
    <collision><origin xyz="-0.001571 0.005223 -0.012381" rpy="2.783616 0.214483 -2.332173"/><geometry><box size="0.019299 0.019299 0.027058"/></geometry></collision>
    <inertial><origin xyz="-0.001571 0.005223 -0.012381"/><mass value="0.01000"/><inertia ixx="7.3212e-07" ixy="0" ixz="0" iyy="7.3212e-07" iyz="0" izz="7.3212e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008700" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008811"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008700" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008811"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008700"/><mass value="0.01000"/><inertia ixx="3.1051e-07" ixy="0" ixz="0" iyy="3.1051e-07" iyz="0" izz="3.1051e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.053640" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019071 0.019071 0.107279"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.053640" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019071 0.019071 0.107279"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.053640"/><mass value="0.01000"/><inertia ixx="1.1509e-05" ixy="0" ixz="0" iyy="1.1509e-05" iyz="0" izz="1.1509e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000721 0.000646 -0.003935" rpy="2.927075 -0.111133 1.830048"/><geometry><sphere radius="0.008105"/></geometry></visual>
    <collision><origin xyz="0.000721 0.000646 -0.003935" rpy="2.927075 -0.111133 1.830048"/><geometry><sphere radius="0.008105"/></geometry></collision>
    <inertial><origin xyz="0.000721 0.000646 -0.003935"/><mass value="0.00400"/><inertia ixx="1.0511e-07" ixy="0" ixz="0" iyy="1.0511e-07" iyz="0" izz="1.0511e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.031409 0.029764 0.021453" rpy="1.305541 -0.546709 2.276075"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.000429 -0.057947 -0.024264" rpy="1.375036 -0.398724 -0.391400"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.96374" upper="0.96374" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.861777 -0.819784 0.806759"/>
    <axis xyz="0.472099 0.554293 0.685480"/>
    <limit lower="-0.01388" upper="1.08163" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.022260 0.005739 -0.019971" rpy="-0.774810 0.664429 2.890202"/>
    <axis xyz="-0.674110 -0.707300 -0.212843"/>
    <limit lower="-0.01097" upper="0.84401" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.003141 0.010445 -0.024762" rpy="2.783616 0.214483 -2.332173"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82778" upper="0.15682" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.017400" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.029018 -0.039536 -0.104466" rpy="3.084326 0.335856 2.144433"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05425" upper="-0.07835" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.107279" rpy="2.978978 -0.178936 1.832690"/>
  </joint>
</robot>
