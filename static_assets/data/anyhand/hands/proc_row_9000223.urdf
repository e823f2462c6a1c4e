<?xml version="1.0"?>
<robot name="proc_row_9000223">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.049574" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.082503 0.028754 0.099148"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.049574" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.082503 0.028754 0.099148"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.049574"/><mass value="0.30000"/><inertia ixx="2.9491e-04" ixy="0" ixz="0" iyy="2.9491e-04" iyz="0" izz="2.9491e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.020172 0.013576 -0.006746" rpy="1.841438 0.011359 -2.160011"/><geometry><box size="0.020470 0.020470 0.050467"/></geometry></visual>
    <collision><origin xyz="-0.020172 0.013576 -0.006746" rpy="1.841438 0.011359 -2.160011"/><geometry><box size="0.020470 0.020470 0.050467"/></geometry></collision>
    <inertial><origin xyz="-0.020172 0.013576 -0.006746"/><mass value="0.01000"/><inertia ixx="2.5469e-06" ixy="0" ixz="0" iyy="2.5469e-06" iyz="0" izz="2.5469e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.011129" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011129"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011129" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011129"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011129"/><mass value="0.01000"/><inertia ixx="4.9545e-07" ixy="0" ixz="0" iyy="4.9545e-07" iyz="0" izz="4.9545e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.921900 0.331429 2.488729"/><geometry><sphere radius="0.009304"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.921900 0.331429 2.488729"/><geometry><sphere radius="0.009304"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7314e-07" ixy="0" ixz="0" iyy="1.7314e-07" iyz="0" izz="1.7314e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.034198 -0.025889 0.019416" rpy="0.793965 -0.941874 1.594443"/><geometry><box size="0.018609 0.018609 0.094164"/></geometry></visual>
    <collision><origin xyz="0.034198 -0.025889 0.019416" rpy="0.793965 -0.941874 1.594443"/><geometry><box size="0.018609 0.018609 0.094164"/></geometry></collision>
    <inertial><origin xyz="0.034198 -0.025889 0.019416"/><mass value="0.01000"/><inertia ixx="8.8669e-06" ixy="0" ixz="0" iyy="8.8669e-06" iyz="0" izz="8.8669e-06"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.035088 -0.034732 0.029384" rpy="-2.997844 -0.230384 0.340158"/>
    <axis xyz="-0.555672 -0.831324 -0.011359"/>
    <limit lower="0.03991" upper="1.00074" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.040344 0.027151 -0.013491" rpy="1.841438 0.011359 -2.160011"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.17919" upper="1.42954" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.19724" offset="0.18141"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.006676 0.110452" rpy="0.934976 -0.316826 -2.494273"/>
    <axis xyz="-0.573036 -0.322540 0.753391"/>
    <limit lower="-0.30113" upper="0.30113" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-1.276592 0.098309 0.869192"/>
    <axis xyz="0.013909 -0.588109 -0.808662"/>
    <limit lower="-1.12162" upper="0.17874" effort="2" velocity="4"/>
  </joint>
</robot>
