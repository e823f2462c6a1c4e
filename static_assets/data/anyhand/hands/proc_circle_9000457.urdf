<?xml version="1.0"?>
<robot name="proc_circle_9000457">
  <link name="palm">
    <visual><origin xyz="0.007749 0.018783 -0.016127" rpy="-2.878656 -0.871347 0.841265"/><geometry><cylinder radius="0.064421" length="0.051882"/></geometry></visual>
    <collision><origin xyz="0.007749 0.018783 -0.016127" rpy="-2.878656 -0.871347 0.841265"/><geometry><cylinder radius="0.064421" length="0.051882"/></geometry></collision>
    <inertial><origin xyz="0.007749 0.018783 -0.016127"/><mass value="0.30000"/><inertia ixx="4.9800e-04" ixy="0" ixz="0" iyy="4.9800e-04" iyz="0" izz="4.9800e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.197248 0.261253 0.737734"/><geometry><sphere radius="0.007866"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.197248 0.261253 0.737734"/><geometry><sphere radius="0.007866"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2375e-07" ixy="0" ixz="0" iyy="1.2375e-07" iyz="0" izz="1.2375e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.039498" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007866" length="0.078997"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.039498" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007866" length="0.078997"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.039498"/><mass value="0.01000"/><inertia ixx="2.4962e-05" ixy="0" ixz="0" iyy="2.4962e-05" iyz="0" izz="2.4962e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.671690 -0.952376 -1.280190"/><geometry><sphere radius="0.007866"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.671690 -0.952376 -1.280190"/><geometry><sphere radius="0.007866"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2375e-07" ixy="0" ixz="0" iyy="1.2375e-07" iyz="0" izz="1.2375e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000584 0.004921 0.017635" rpy="0.003100 -0.273938 -1.700464"/><geometry><box size="0.015732 0.015732 0.036637"/></geometry></visual>
    <collision><origin xyz="0.000584 0.004921 0.017635" rpy="0.003100 -0.273938 -1.700464"/><geometry><box size="0.015732 0.015732 0.036637"/></geometry></collision>
    <inertial><origin xyz="0.000584 0.004921 0.017635"/><mass value="0.01000"/><inertia ixx="1.3423e-06" ixy="0" ixz="0" iyy="1.3423e-06" iyz="0" izz="1.3423e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.004394 0.011635 0.009770" rpy="-0.061010 0.903436 1.132051"/><geometry><cylinder radius="0.007237" length="0.031631"/></geometry></visual>
    <collision><origin xyz="0.004394 0.011635 0.009770" rpy="-0.061010 0.903436 1.132051"/><geometry><cylinder radius="0.007237" length="0.031631"/></geometry></collision>
    <inertial><origin xyz="0.004394 0.011635 0.009770"/><mass value="0.01000"/><inertia ixx="4.0021e-06" ixy="0" ixz="0" iyy="4.0021e-06" iyz="0" izz="4.0021e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007866"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007866"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.2375e-07" ixy="0" ixz="0" iyy="1.2375e-07" iyz="0" izz="1.2375e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.019187" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015732 0.015732 0.038373"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019187" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015732 0.015732 0.038373"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019187"/><mass value="0.01000"/><inertia ixx="1.4725e-06" ixy="0" ixz="0" iyy="1.4725e-06" iyz="0" izz="1.4725e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.015561" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014474 0.014474 0.031122"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015561" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014474 0.014474 0.031122"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015561"/><mass value="0.01000"/><inertia ixx="9.6858e-07" ixy="0" ixz="0" iyy="9.6858e-07" iyz="0" izz="9.6858e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.012591" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013215 0.013215 0.025183"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012591" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013215 0.013215 0.025183"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012591"/><mass value="0.01000"/><inertia ixx="6.3417e-07" ixy="0" ixz="0" iyy="6.3417e-07" iyz="0" izz="6.3417e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.258205 -0.892669 -3.002066"/><geometry><sphere radius="0.007866"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.258205 -0.892669 -3.002066"/><geometry><sphere radius="0.007866"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2375e-07" ixy="0" ixz="0" iyy="1.2375e-07" iyz="0" izz="1.2375e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.019192" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015732 0.015732 0.038384"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019192" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015732 0.015732 0.038384"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019192"/><mass value="0.01000"/><inertia ixx="1.4734e-06" ixy="0" ixz="0" iyy="1.4734e-06" iyz="0" izz="1.4734e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.009538 -0.012234 0.009166" rpy="-0.962235 0.473911 2.787295"/><geometry><cylinder radius="0.007237" length="0.036037"/></geometry></visual>
    <collision><origin xyz="-0.009538 -0.012234 0.009166" rpy="-0.962235 0.473911 2.787295"/><geometry><cylinder radius="0.007237" length="0.036037"/></geometry></collision>
    <inertial><origin xyz="-0.009538 -0.012234 0.009166"/><mass value="0.01000"/><inertia ixx="5.1945e-06" ixy="0" ixz="0" iyy="5.1945e-06" iyz="0" izz="5.1945e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.003343" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006686"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003343" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006686"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003343"/><mass value="0.00400"/><inertia ixx="7.1527e-08" ixy="0" ixz="0" iyy="7.1527e-08" iyz="0" izz="7.1527e-08"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.888521 -0.168125 2.615188"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.028738 -0.041592 -0.061748" rpy="-2.289912 -0.419422 1.276395"/>
    <axis xyz="0.556479 -0.752361 -0.352539"/>
    <limit lower="-0.47899" upper="0.47899" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.197248 0.261253 0.737734"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23044" upper="0.49721" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.078997" rpy="-2.934980 0.451521 2.398616"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.037572 -0.033825 -0.061748" rpy="0.971521 0.005596 0.566076"/>
    <axis xyz="-0.225652 -0.825763 -0.516911"/>
    <limit lower="-0.23103" upper="0.23103" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.853836 -0.142898 2.999700"/>
    <axis xyz="-0.124483 -0.954631 0.270524"/>
    <limit lower="-0.15713" upper="1.62256" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.001169 0.009843 0.035271" rpy="1.153059 -0.342513 -3.080356"/>
    <axis xyz="-0.262918 -0.560294 0.785458"/>
    <limit lower="-1.46432" upper="0.19106" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.87397" offset="0.00374"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.008789 0.023269 0.019540" rpy="-0.061010 0.903436 1.132051"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.027277 0.042564 -0.061748" rpy="2.964289 0.000000 -2.571681"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.39053" upper="0.39053" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.43145" upper="0.77732" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.038373" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85620" upper="0.37516" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.93596" offset="-0.07866"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.031122" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04098" upper="0.58545" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.26279" offset="-0.00939"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.025183" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.035418 0.036074 -0.061748" rpy="1.885237 0.480506 -1.570827"/>
    <axis xyz="0.369492 -0.908987 0.192922"/>
    <limit lower="-0.42975" upper="0.42975" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.258205 -0.892669 -3.002066"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.038384" rpy="-0.927829 0.557827 2.960447"/>
    <axis xyz="0.834526 -0.308696 0.456370"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="-0.019076 -0.024469 0.018331" rpy="-0.962235 0.473911 2.787295"/>
  </joint>
</robot>
