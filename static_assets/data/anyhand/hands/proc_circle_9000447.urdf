<?xml version="1.0"?>
<robot name="proc_circle_9000447">
  <link name="palm">
    <visual><origin xyz="-0.014863 0.003313 0.007236" rpy="-0.490803 -1.062584 0.329706"/><geometry><box size="0.119477 0.119477 0.033719"/></geometry></visual>
    <collision><origin xyz="-0.014863 0.003313 0.007236" rpy="-0.490803 -1.062584 0.329706"/><geometry><box size="0.119477 0.119477 0.033719"/></geometry></collision>
    <inertial><origin xyz="-0.014863 0.003313 0.007236"/><mass value="0.30000"/><inertia ixx="4.2824e-04" ixy="0" ixz="0" iyy="4.2824e-04" iyz="0" izz="4.2824e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010283"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010283"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1149e-07" ixy="0" ixz="0" iyy="2.1149e-07" iyz="0" izz="2.1149e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.007037 -0.002858 -0.025020" rpy="2.958717 0.232418 2.079219"/><geometry><box size="0.020567 0.020567 0.052295"/></geometry></visual>
    <collision><origin xyz="0.007037 -0.002858 -0.025020" rpy="2.958717 0.232418 2.079219"/><geometry><box size="0.020567 0.020567 0.052295"/></geometry></collision>
    <inertial><origin xyz="0.007037 -0.002858 -0.025020"/><mass value="0.01000"/><inertia ixx="2.7347e-06" ixy="0" ixz="0" iyy="2.7347e-06" iyz="0" izz="2.7347e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012651" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018921 0.018921 0.025301"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012651" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018921 0.018921 0.025301"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012651"/><mass value="0.01000"/><inertia ixx="6.4014e-07" ixy="0" ixz="0" iyy="6.4014e-07" iyz="0" izz="6.4014e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.002130 -0.003569 -0.001353" rpy="-2.078621 -0.880969 3.008962"/><geometry><sphere radius="0.008741"/></geometry></visual>
    <collision><origin xyz="-0.002130 -0.003569 -0.001353" rpy="-2.078621 -0.880969 3.008962"/><geometry><sphere radius="0.008741"/></geometry></collision>
    <inertial><origin xyz="-0.002130 -0.003569 -0.001353"/><mass value="0.00400"/><inertia ixx="1.2224e-07" ixy="0" ixz="0" iyy="1.2224e-07" iyz="0" izz="1.2224e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010283"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010283"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1149e-07" ixy="0" ixz="0" iyy="2.1149e-07" iyz="0" izz="2.1149e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.035459" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.020567 0.020567 0.070918"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035459" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.020567 0.020567 0.070918"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035459"/><mass value="0.01000"/><inertia ixx="5.0294e-06" ixy="0" ixz="0" iyy="5.0294e-06" iyz="0" izz="5.0294e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.034239 -0.023641 0.047680" rpy="0.796157 0.687282 -2.190722"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.26206" upper="0.26206" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.027846 -0.272470 2.085017"/>
    <axis xyz="-0.473711 0.850026 -0.230331"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.014073 -0.005717 -0.050040" rpy="2.958717 0.232418 2.079219"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.025301" rpy="-1.933075 0.509055 -2.378082"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.050325 0.036185 -0.012753" rpy="-1.075433 -0.531184 1.068582"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.28364" upper="0.28364" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08665" upper="0.46820" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.070918" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
</robot>
