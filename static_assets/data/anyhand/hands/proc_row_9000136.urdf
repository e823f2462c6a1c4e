<?xml version="1.0"?>
<robot name="proc_row_9000136">
  <link name="palm">
    <visual><origin xyz="-0.027503 -0.014606 -0.000766" rpy="-1.596654 0.312629 2.051026"/><geometry><box size="0.098112 0.018417 0.062301"/></geometry></visual>
    <collision><origin xyz="-0.027503 -0.014606 -0.000766" rpy="-1.596654 0.312629 2.051026"/><geometry><box size="0.098112 0.018417 0.062301"/></geometry></collision>
    <inertial><origin xyz="-0.027503 -0.014606 -0.000766"/><mass value="0.30000"/><inertia ixx="2.8878e-04" ixy="0" ixz="0" iyy="2.8878e-04" iyz="0" izz="2.8878e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.668937 0.269655 3.025532"/><geometry><sphere radius="0.010414"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.668937 0.269655 3.025532"/><geometry><sphere radius="0.010414"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1689e-07" ixy="0" ixz="0" iyy="2.1689e-07" iyz="0" izz="2.1689e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.022666 -0.005378 0.001325" rpy="1.470748 0.966244 1.255447"/><geometry><box size="0.020827 0.020827 0.046665"/></geometry></visual>
    <collision><origin xyz="0.022666 -0.005378 0.001325" rpy="1.470748 0.966244 1.255447"/><geometry><box size="0.020827 0.020827 0.046665"/></geometry></collision>
    <inertial><origin xyz="0.022666 -0.005378 0.001325"/><mass value="0.01000"/><inertia ixx="2.1776e-06" ixy="0" ixz="0" iyy="2.1776e-06" iyz="0" izz="2.1776e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.018338 0.008237 0.001146" rpy="1.372289 -1.278038 -1.802726"/><geometry><box size="0.019161 0.019161 0.040271"/></geometry></visual>
    <collision><origin xyz="-0.018338 0.008237 0.001146" rpy="1.372289 -1.278038 -1.802726"/><geometry><box size="0.019161 0.019161 0.040271"/></geometry></collision>
    <inertial><origin xyz="-0.018338 0.008237 0.001146"/><mass value="0.01000"/><inertia ixx="1.6217e-06" ixy="0" ixz="0" iyy="1.6217e-06" iyz="0" izz="1.6217e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.014039" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018934 0.018934 0.028079"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014039" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018934 0.018934 0.028079"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014039"/><mass value="0.01000"/><inertia ixx="7.8842e-07" ixy="0" ixz="0" iyy="7.8842e-07" iyz="0" izz="7.8842e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.007574 -0.004747 0.000500" rpy="1.459277 -1.044678 -0.914425"/><geometry><box size="0.017419 0.017419 0.017906"/></geometry></visual>
    <collision><origin xyz="-0.007574 -0.004747 0.000500" rpy="1.459277 -1.044678 -0.914425"/><geometry><box size="0.017419 0.017419 0.017906"/></geometry></collision>
    <inertial><origin xyz="-0.007574 -0.004747 0.000500"/><mass value="0.01000"/><inertia ixx="3.2063e-07" ixy="0" ixz="0" iyy="3.2063e-07" iyz="0" izz="3.2063e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007672" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007952"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007672" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007952"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007672"/><mass value="0.01000"/><inertia ixx="2.5295e-07" ixy="0" ixz="0" iyy="2.5295e-07" iyz="0" izz="2.5295e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.024573" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018934 0.018934 0.049146"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024573" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018934 0.018934 0.049146"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024573"/><mass value="0.01000"/><inertia ixx="2.4153e-06" ixy="0" ixz="0" iyy="2.4153e-06" iyz="0" izz="2.4153e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.001297 0.006696 0.009808" rpy="-0.029440 -0.607027 -1.327841"/><geometry><box size="0.017419 0.017419 0.023893"/></geometry></visual>
    <collision><origin xyz="-0.001297 0.006696 0.009808" rpy="-0.029440 -0.607027 -1.327841"/><geometry><box size="0.017419 0.017419 0.023893"/></geometry></collision>
    <inertial><origin xyz="-0.001297 0.006696 0.009808"/><mass value="0.01000"/><inertia ixx="5.7085e-07" ixy="0" ixz="0" iyy="5.7085e-07" iyz="0" izz="5.7085e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.004120 -0.043572 0.037468" rpy="-0.619306 -0.633954 1.986061"/>
    <axis xyz="-0.073253 0.798335 0.597742"/>
    <limit lower="0.00000" upper="1.05311" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.665216 -0.634225 -2.131750"/>
    <axis xyz="0.176287 0.540365 -0.822757"/>
    <limit lower="-0.15934" upper="1.28814" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.045332 -0.010755 0.002649" rpy="2.268231 -0.235612 2.596750"/>
    <axis xyz="0.066335 0.280867 -0.957452"/>
    <limit lower="-1.33294" upper="0.18696" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.036675 0.016475 0.002292" rpy="-1.466006 1.202675 1.457017"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.051244 -0.061314 0.009150" rpy="-1.606841 0.311652 2.017858"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89644" upper="0.13578" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.028079" rpy="-1.465780 1.008474 -0.958441"/>
    <axis xyz="-0.306454 0.397833 -0.864763"/>
    <limit lower="-1.15227" upper="0.22146" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.23397" offset="0.00391"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.015149 -0.009494 0.001001" rpy="1.459277 -1.044678 -0.914425"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.02976" upper="0.15008" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.04613" offset="-0.04196"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.015343" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.079770 -0.006676 -0.008447" rpy="-1.590921 0.313037 2.069655"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.049146" rpy="0.599042 0.108813 1.370695"/>
    <axis xyz="0.197593 -0.797226 0.570428"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.002595 0.013392 0.019616" rpy="0.071683 0.087756 -0.479144"/>
  </joint>
</robot>
