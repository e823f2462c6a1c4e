<?xml version="1.0"?>
<robot name="proc_circle_9000298">
  <link name="palm">
    <visual><origin xyz="-0.012276 -0.001197 -0.005662" rpy="2.433826 0.989588 -0.699921"/><geometry><box size="0.101626 0.101626 0.027144"/></geometry></visual>
    <collision><origin xyz="-0.012276 -0.001197 -0.005662" rpy="2.433826 0.989588 -0.699921"/><geometry><box size="0.101626 0.101626 0.027144"/></geometry></collision>
    <inertial><origin xyz="-0.012276 -0.001197 -0.005662"/><mass value="0.30000"/><inertia ixx="3.0984e-04" ixy="0" ixz="0" iyy="3.0984e-04" iyz="0" izz="3.0984e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.053128" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.020086 0.020086 0.106256"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.053128" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.020086 0.020086 0.106256"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.053128"/><mass value="0.01000"/><inertia ixx="1.1290e-05" ixy="0" ixz="0" iyy="1.1290e-05" iyz="0" izz="1.1290e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.028699" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.020086 0.020086 0.057398"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.028699" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.020086 0.020086 0.057398"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.028699"/><mass value="0.01000"/><inertia ixx="3.2945e-06" ixy="0" ixz="0" iyy="3.2945e-06" iyz="0" izz="3.2945e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.021723" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.018479 0.018479 0.043446"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021723" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.018479 0.018479 0.043446"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021723"/><mass value="0.01000"/><inertia ixx="1.8875e-06" ixy="0" ixz="0" iyy="1.8875e-06" iyz="0" izz="1.8875e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.011292 -0.031968 0.037504" rpy="-0.695479 -0.260622 -3.101522"/><geometry><box size="0.020086 0.020086 0.101114"/></geometry></visual>
    <collision><origin xyz="0.011292 -0.031968 0.037504" rpy="-0.695479 -0.260622 -3.101522"/><geometry><box size="0.020086 0.020086 0.101114"/></geometry></collision>
    <inertial><origin xyz="0.011292 -0.031968 0.037504"/><mass value="0.01000"/><inertia ixx="1.0224e-05" ixy="0" ixz="0" iyy="1.0224e-05" iyz="0" izz="1.0224e-05"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.004268" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008537"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004268" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008537"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004268"/><mass value="0.00400"/><inertia ixx="1.1660e-07" ixy="0" ixz="0" iyy="1.1660e-07" iyz="0" izz="1.1660e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.028141" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.020086 0.020086 0.056283"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.028141" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.020086 0.020086 0.056283"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.028141"/><mass value="0.01000"/><inertia ixx="3.1678e-06" ixy="0" ixz="0" iyy="3.1678e-06" iyz="0" izz="3.1678e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.018943" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.018479 0.018479 0.037886"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018943" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.018479 0.018479 0.037886"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018943"/><mass value="0.01000"/><inertia ixx="1.4353e-06" ixy="0" ixz="0" iyy="1.4353e-06" iyz="0" izz="1.4353e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.040966 -0.032606 0.001786" rpy="2.000027 0.839506 -0.936559"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.15964" upper="0.24671" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.106256" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.047764 0.020878 0.005217" rpy="2.031753 -0.726579 -1.893800"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.057398" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.043446" rpy="-0.131508 -0.331262 0.232944"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.025782 0.018099 -0.041860" rpy="1.503998 0.610919 -1.490398"/>
    <axis xyz="-0.965454 -0.038707 0.257681"/>
    <limit lower="-0.31145" upper="1.42565" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_pad"/>
    <origin xyz="0.022583 -0.063936 0.075009" rpy="-0.695479 -0.260622 -3.101522"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.022028 -0.023812 -0.041138" rpy="-2.385471 0.598730 1.349479"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.29578" upper="0.40539" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.056283" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11073" upper="1.60200" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.037886" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
