<?xml version="1.0"?>
<robot name="proc_row_9000086">
  <link name="post">
    <visual><origin xyz="-0.001652 -0.045578 -0.020881" rpy="-2.038575 0.394436 2.913607"/><geometry><cylinder radius="0.022490" length="0.100321"/></geometry></visual>
    <collision><origin xyz="-0.001652 -0.045578 -0.020881" rpy="-2.038575 0.394436 2.913607"/><geometry><cylinder radius="0.022490" length="0.100321"/></geometry></collision>
    <inertial><origin xyz="-0.001652 -0.045578 -0.020881"/><mass value="0.50000"/><inertia ixx="2.0129e-03" ixy="0" ixz="0" iyy="2.0129e-03" iyz="0" izz="2.0129e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.054973" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074731 0.026429 0.109946"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054973" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.074731 0.026429 0.109946"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054973"/><mass value="0.30000"/><inertia ixx="3.6264e-04" ixy="0" ixz="0" iyy="3.6264e-04" iyz="0" izz="3.6264e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019618" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013903 0.013903 0.039236"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019618" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013903 0.013903 0.039236"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019618"/><mass value="0.01000"/><inertia ixx="1.5394e-06" ixy="0" ixz="0" iyy="1.5394e-06" iyz="0" izz="1.5394e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012326" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012791 0.012791 0.024651"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012326" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012791 0.012791 0.024651"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012326"/><mass value="0.01000"/><inertia ixx="6.0769e-07" ixy="0" ixz="0" iyy="6.0769e-07" iyz="0" izz="6.0769e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006320"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006320"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="7.9872e-08" ixy="0" ixz="0" iyy="7.9872e-08" iyz="0" izz="7.9872e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.029955" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012639 0.012639 0.059909"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029955" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012639 0.012639 0.059909"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029955"/><mass value="0.01000"/><inertia ixx="3.5891e-06" ixy="0" ixz="0" iyy="3.5891e-06" iyz="0" izz="3.5891e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.005897" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005897"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005897" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005897"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005897"/><mass value="0.01000"/><inertia ixx="1.3908e-07" ixy="0" ixz="0" iyy="1.3908e-07" iyz="0" izz="1.3908e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.014883 0.025755 -0.020846" rpy="-0.467778 0.394436 2.913607"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.030233 -0.030901 0.037654" rpy="-1.570796 -0.000000 2.633216"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01520" upper="1.06931" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.039236" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92908" upper="-0.03666" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.73067" offset="-0.09777"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.024651" rpy="0.898677 0.950880 1.767742"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.000060 0.118266" rpy="0.000000 -0.084437 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.30199" upper="0.30199" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16612" upper="1.41598" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.059909" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.17901" upper="1.40693" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.71293" offset="0.34744"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.011793" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
