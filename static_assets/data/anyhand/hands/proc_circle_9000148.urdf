<?xml version="1.0"?>
<robot name="proc_circle_9000148">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.037771" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023638" length="0.075542"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037771" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023638" length="0.075542"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037771"/><mass value="0.50000"/><inertia ixx="1.1413e-03" ixy="0" ixz="0" iyy="1.1413e-03" iyz="0" izz="1.1413e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.016356 0.015871 -0.015406" rpy="2.179311 -0.201810 2.202402"/><geometry><box size="0.127143 0.127143 0.055018"/></geometry></visual>
    <collision><origin xyz="0.016356 0.015871 -0.015406" rpy="2.179311 -0.201810 2.202402"/><geometry><box size="0.127143 0.127143 0.055018"/></geometry></collision>
    <inertial><origin xyz="0.016356 0.015871 -0.015406"/><mass value="0.30000"/><inertia ixx="4.8496e-04" ixy="0" ixz="0" iyy="4.8496e-04" iyz="0" izz="4.8496e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.155557 0.313044 2.543812"/><geometry><sphere radius="0.009880"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.155557 0.313044 2.543812"/><geometry><sphere radius="0.009880"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9523e-07" ixy="0" ixz="0" iyy="1.9523e-07" iyz="0" izz="1.9523e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.028346 -0.003136 -0.014121" rpy="2.060176 0.336376 1.634610"/><geometry><box size="0.019760 0.019760 0.063648"/></geometry></visual>
    <collision><origin xyz="0.028346 -0.003136 -0.014121" rpy="2.060176 0.336376 1.634610"/><geometry><box size="0.019760 0.019760 0.063648"/></geometry></collision>
    <inertial><origin xyz="0.028346 -0.003136 -0.014121"/><mass value="0.01000"/><inertia ixx="4.0510e-06" ixy="0" ixz="0" iyy="4.0510e-06" iyz="0" izz="4.0510e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.021743" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018179 0.018179 0.043485"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021743" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018179 0.018179 0.043485"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021743"/><mass value="0.01000"/><inertia ixx="1.8909e-06" ixy="0" ixz="0" iyy="1.8909e-06" iyz="0" izz="1.8909e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-1.462082 -0.735437 0.538986"/><geometry><sphere radius="0.009880"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-1.462082 -0.735437 0.538986"/><geometry><sphere radius="0.009880"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.9523e-07" ixy="0" ixz="0" iyy="1.9523e-07" iyz="0" izz="1.9523e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.018249" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019760 0.019760 0.036497"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.018249" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019760 0.019760 0.036497"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.018249"/><mass value="0.01000"/><inertia ixx="1.3320e-06" ixy="0" ixz="0" iyy="1.3320e-06" iyz="0" izz="1.3320e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.014748 0.002053 -0.001719" rpy="-2.664478 1.441332 0.342258"/><geometry><cylinder radius="0.009090" length="0.029978"/></geometry></visual>
    <collision><origin xyz="-0.014748 0.002053 -0.001719" rpy="-2.664478 1.441332 0.342258"/><geometry><cylinder radius="0.009090" length="0.029978"/></geometry></collision>
    <inertial><origin xyz="-0.014748 0.002053 -0.001719"/><mass value="0.01000"/><inertia ixx="3.5947e-06" ixy="0" ixz="0" iyy="3.5947e-06" iyz="0" izz="3.5947e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007800" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008299" length="0.015600"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007800" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008299" length="0.015600"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007800"/><mass value="0.01000"/><inertia ixx="9.7348e-07" ixy="0" ixz="0" iyy="9.7348e-07" iyz="0" izz="9.7348e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009880"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009880"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9523e-07" ixy="0" ixz="0" iyy="1.9523e-07" iyz="0" izz="1.9523e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.020541 0.023006 0.030618" rpy="-0.644826 -0.491685 0.168281"/><geometry><box size="0.019760 0.019760 0.086917"/></geometry></visual>
    <collision><origin xyz="-0.020541 0.023006 0.030618" rpy="-0.644826 -0.491685 0.168281"/><geometry><box size="0.019760 0.019760 0.086917"/></geometry></collision>
    <inertial><origin xyz="-0.020541 0.023006 0.030618"/><mass value="0.01000"/><inertia ixx="7.5545e-06" ixy="0" ixz="0" iyy="7.5545e-06" iyz="0" izz="7.5545e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004199" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008398"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004199" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008398"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004199"/><mass value="0.00400"/><inertia ixx="1.1284e-07" ixy="0" ixz="0" iyy="1.1284e-07" iyz="0" izz="1.1284e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.800249 0.636711 2.338618"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.063247 0.052410 0.001684" rpy="-2.182398 0.456326 -1.474657"/>
    <axis xyz="0.338675 -0.043164 -0.939913"/>
    <limit lower="0.00000" upper="0.44788" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.365662 -0.909716 -2.487015"/>
    <axis xyz="0.060197 -0.942036 0.330068"/>
    <limit lower="-1.05710" upper="0.46549" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.056692 -0.006273 -0.028243" rpy="2.060176 0.336376 1.634610"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.55436" upper="-0.00184" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.043511 0.003553 -0.069599" rpy="-0.760252 -0.457680 -1.421221"/>
    <axis xyz="-0.572710 0.815800 0.080457"/>
    <limit lower="-0.39479" upper="0.39479" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-1.462082 -0.735437 0.538986"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77031" upper="0.31707" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.036497" rpy="2.267971 1.391210 -0.821875"/>
    <axis xyz="-0.121615 -0.043329 0.991631"/>
    <limit lower="-0.97109" upper="-0.00951" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.029496 0.004105 -0.003438" rpy="-2.664478 1.441332 0.342258"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.96813" upper="0.00599" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="0.90905" offset="-0.03536"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.004341 0.070096 -0.042633" rpy="-3.030555 0.963768 -2.139933"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.45405" upper="0.45405" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.644388 0.492300 0.166329"/>
    <axis xyz="0.869086 0.147647 0.472112"/>
    <limit lower="-0.40381" upper="1.53833" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="-0.041082 0.046011 0.061235" rpy="-0.644826 -0.491685 0.168281"/>
  </joint>
</robot>
