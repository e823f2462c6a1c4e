<?xml version="1.0"?>
<robot name="proc_circle_9000421">
  <link name="palm">
    <visual><origin xyz="-0.023441 -0.001198 0.000375" rpy="-1.545888 -0.873665 1.602779"/><geometry><box size="0.127834 0.127834 0.046950"/></geometry></visual>
    <collision><origin xyz="-0.023441 -0.001198 0.000375" rpy="-1.545888 -0.873665 1.602779"/><geometry><box size="0.127834 0.127834 0.046950"/></geometry></collision>
    <inertial><origin xyz="-0.023441 -0.001198 0.000375"/><mass value="0.30000"/><inertia ixx="4.9025e-04" ixy="0" ixz="0" iyy="4.9025e-04" iyz="0" izz="4.9025e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007760 -0.000975 0.007577" rpy="-0.737738 -0.347450 1.337369"/><geometry><box size="0.021292 0.021292 0.021779"/></geometry></visual>
    <collision><origin xyz="-0.007760 -0.000975 0.007577" rpy="-0.737738 -0.347450 1.337369"/><geometry><box size="0.021292 0.021292 0.021779"/></geometry></collision>
    <inertial><origin xyz="-0.007760 -0.000975 0.007577"/><mass value="0.01000"/><inertia ixx="4.7433e-07" ixy="0" ixz="0" iyy="4.7433e-07" iyz="0" izz="4.7433e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.010726 -0.001292 0.001225" rpy="1.273454 -1.176151 -1.175220"/><geometry><cylinder radius="0.009794" length="0.021746"/></geometry></visual>
    <collision><origin xyz="-0.010726 -0.001292 0.001225" rpy="1.273454 -1.176151 -1.175220"/><geometry><cylinder radius="0.009794" length="0.021746"/></geometry></collision>
    <inertial><origin xyz="-0.010726 -0.001292 0.001225"/><mass value="0.01000"/><inertia ixx="1.8916e-06" ixy="0" ixz="0" iyy="1.8916e-06" iyz="0" izz="1.8916e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010633" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008943" length="0.021267"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010633" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008943" length="0.021267"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010633"/><mass value="0.01000"/><inertia ixx="1.8091e-06" ixy="0" ixz="0" iyy="1.8091e-06" iyz="0" izz="1.8091e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.009531" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.016182 0.016182 0.019063"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.009531" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.016182 0.016182 0.019063"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.009531"/><mass value="0.01000"/><inertia ixx="3.6339e-07" ixy="0" ixz="0" iyy="3.6339e-07" iyz="0" izz="3.6339e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019522" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010646" length="0.039043"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019522" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010646" length="0.039043"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019522"/><mass value="0.01000"/><inertia ixx="6.0976e-06" ixy="0" ixz="0" iyy="6.0976e-06" iyz="0" izz="6.0976e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012639" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009794" length="0.025277"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012639" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009794" length="0.025277"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012639"/><mass value="0.01000"/><inertia ixx="2.5558e-06" ixy="0" ixz="0" iyy="2.5558e-06" iyz="0" izz="2.5558e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.009754 -0.005254 0.004575" rpy="0.092113 -1.177431 2.547856"/><geometry><box size="0.017886 0.017886 0.023973"/></geometry></visual>
    <collision><origin xyz="0.009754 -0.005254 0.004575" rpy="0.092113 -1.177431 2.547856"/><geometry><box size="0.017886 0.017886 0.023973"/></geometry></collision>
    <inertial><origin xyz="0.009754 -0.005254 0.004575"/><mass value="0.01000"/><inertia ixx="5.7469e-07" ixy="0" ixz="0" iyy="5.7469e-07" iyz="0" izz="5.7469e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.010399" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016182 0.016182 0.020797"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010399" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016182 0.016182 0.020797"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010399"/><mass value="0.01000"/><inertia ixx="4.3253e-07" ixy="0" ixz="0" iyy="4.3253e-07" iyz="0" izz="4.3253e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.057431 -0.048131 -0.013093" rpy="-1.717804 -0.000226 0.923156"/>
    <axis xyz="0.217491 0.914744 0.340501"/>
    <limit lower="-0.17105" upper="0.62551" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.015521 -0.001950 0.015153" rpy="-1.370699 0.633312 0.246106"/>
    <axis xyz="0.148156 -0.354789 0.923133"/>
    <limit lower="0.01869" upper="0.62279" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.021453 -0.002585 0.002450" rpy="1.273454 -1.176151 -1.175220"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17998" upper="0.69255" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.021267" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03143" upper="0.86005" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 -0.000000 0.019063" rpy="3.141453 -1.307807 -1.422291"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.061521 0.041331 0.017123" rpy="1.349637 -1.221277 -1.475824"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81606" upper="0.16097" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.039043" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72305" upper="0.11868" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.025277" rpy="-0.854348 -0.950605 -2.149137"/>
    <axis xyz="-0.317700 0.214441 0.923624"/>
    <limit lower="-0.16831" upper="0.59848" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.019508 -0.010507 0.009150" rpy="0.092113 -1.177431 2.547856"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.60933" upper="0.19280" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.020797" rpy="0.896517 0.079845 -1.786592"/>
  </joint>
</robot>
