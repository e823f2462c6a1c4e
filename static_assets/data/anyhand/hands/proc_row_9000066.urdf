<?xml version="1.0"?>
<robot name="proc_row_9000066">
  <link name="post">
    <visual><origin xyz="0.054831 -0.016898 0.021732" rpy="-1.208228 0.051262 -1.850310"/><geometry><cylinder radius="0.014263" length="0.122708"/></geometry></visual>
    <collision><origin xyz="0.054831 -0.016898 0.021732" rpy="-1.208228 0.051262 -1.850310"/><geometry><cylinder radius="0.014263" length="0.122708"/></geometry></collision>
    <inertial><origin xyz="0.054831 -0.016898 0.021732"/><mass value="0.50000"/><inertia ixx="3.0114e-03" ixy="0" ixz="0" iyy="3.0114e-03" iyz="0" izz="3.0114e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.051987" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.039149" length="0.103974"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051987" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.039149" length="0.103974"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051987"/><mass value="0.30000"/><inertia ixx="1.2973e-03" ixy="0" ixz="0" iyy="1.2973e-03" iyz="0" izz="1.2973e-03"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023471" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014069 0.014069 0.046942"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023471" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014069 0.014069 0.046942"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023471"/><mass value="0.01000"/><inertia ixx="2.2035e-06" ixy="0" ixz="0" iyy="2.2035e-06" iyz="0" izz="2.2035e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014089" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012943 0.012943 0.028178"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014089" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012943 0.012943 0.028178"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014089"/><mass value="0.01000"/><inertia ixx="7.9402e-07" ixy="0" ixz="0" iyy="7.9402e-07" iyz="0" izz="7.9402e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.603095 0.531036 1.063780"/><geometry><sphere radius="0.006395"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.603095 0.531036 1.063780"/><geometry><sphere radius="0.006395"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.1788e-08" ixy="0" ixz="0" iyy="8.1788e-08" iyz="0" izz="8.1788e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.035408 -0.016015 0.021801" rpy="-1.057299 0.089539 -1.945179"/><geometry><cylinder radius="0.006395" length="0.089118"/></geometry></visual>
    <collision><origin xyz="0.035408 -0.016015 0.021801" rpy="-1.057299 0.089539 -1.945179"/><geometry><cylinder radius="0.006395" length="0.089118"/></geometry></collision>
    <inertial><origin xyz="0.035408 -0.016015 0.021801"/><mass value="0.01000"/><inertia ixx="3.1768e-05" ixy="0" ixz="0" iyy="3.1768e-05" iyz="0" izz="3.1768e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.208228 0.051262 -1.850310"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.031192 -0.041149" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.034447 -0.055020 0.023890" rpy="-1.570796 -0.000000 2.323571"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.046942" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.028178" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.002306 0.112369" rpy="-3.089469 0.650525 0.902073"/>
    <axis xyz="-0.624369 0.643899 0.442219"/>
    <limit lower="-0.23719" upper="0.23719" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.485739 0.666899 -2.065818"/>
    <axis xyz="0.364233 0.927005 0.089419"/>
    <limit lower="-1.67221" upper="0.09442" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.070816 -0.032030 0.043602" rpy="0.907796 -0.426845 2.885478"/>
  </joint>
</robot>
