<?xml version="1.0"?>
<robot name="proc_circle_9000323">
  <link name="post">
    <visual><origin xyz="0.054748 0.024994 -0.028405" rpy="2.090092 -0.535399 1.715291"/><geometry><cylinder radius="0.022864" length="0.133100"/></geometry></visual>
    <collision><origin xyz="0.054748 0.024994 -0.028405" rpy="2.090092 -0.535399 1.715291"/><geometry><cylinder radius="0.022864" length="0.133100"/></geometry></collision>
    <inertial><origin xyz="0.054748 0.024994 -0.028405"/><mass value="0.50000"/><inertia ixx="3.5431e-03" ixy="0" ixz="0" iyy="3.5431e-03" iyz="0" izz="3.5431e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020569" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.090662 0.090662 0.041138"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020569" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.090662 0.090662 0.041138"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020569"/><mass value="0.30000"/><inertia ixx="2.4659e-04" ixy="0" ixz="0" iyy="2.4659e-04" iyz="0" izz="2.4659e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007912"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007912"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2521e-07" ixy="0" ixz="0" iyy="1.2521e-07" iyz="0" izz="1.2521e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.018162 -0.018960 0.011688" rpy="1.046193 -0.623282 1.089677"/><geometry><box size="0.015825 0.015825 0.057478"/></geometry></visual>
    <collision><origin xyz="0.018162 -0.018960 0.011688" rpy="1.046193 -0.623282 1.089677"/><geometry><box size="0.015825 0.015825 0.057478"/></geometry></collision>
    <inertial><origin xyz="0.018162 -0.018960 0.011688"/><mass value="0.01000"/><inertia ixx="3.3038e-06" ixy="0" ixz="0" iyy="3.3038e-06" iyz="0" izz="3.3038e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.017444 0.019465 0.001182" rpy="1.479271 -1.053617 2.490501"/><geometry><cylinder radius="0.007279" length="0.052329"/></geometry></visual>
    <collision><origin xyz="0.017444 0.019465 0.001182" rpy="1.479271 -1.053617 2.490501"/><geometry><cylinder radius="0.007279" length="0.052329"/></geometry></collision>
    <inertial><origin xyz="0.017444 0.019465 0.001182"/><mass value="0.01000"/><inertia ixx="1.0953e-05" ixy="0" ixz="0" iyy="1.0953e-05" iyz="0" izz="1.0953e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007912"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007912"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.2521e-07" ixy="0" ixz="0" iyy="1.2521e-07" iyz="0" izz="1.2521e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.036443" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007912" length="0.072887"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036443" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007912" length="0.072887"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036443"/><mass value="0.01000"/><inertia ixx="2.1250e-05" ixy="0" ixz="0" iyy="2.1250e-05" iyz="0" izz="2.1250e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001645 -0.000751 0.000854" rpy="-0.874129 0.843059 2.557425"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.021870 0.022557 0.051050" rpy="-0.150160 -0.000000 0.769917"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.33302" upper="0.33302" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.018356 -0.684094 -1.064604"/>
    <axis xyz="-0.375755 -0.719791 -0.583703"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.036325 -0.037919 0.023376" rpy="0.066094 -0.508101 -1.749805"/>
    <axis xyz="-0.393281 0.299652 0.869217"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.034888 0.038930 0.002365" rpy="1.479271 -1.053617 2.490501"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.012723 -0.028727 0.051050" rpy="-0.181321 0.000000 -2.724651"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.47304" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.25007" upper="0.18568" effort="2" velocity="4"/>
  </joint>
</robot>
