<?xml version="1.0"?>
<robot name="proc_circle_9000111">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.008947 0.017284 0.007477" rpy="1.201612 0.110973 2.621097"/><geometry><box size="0.098974 0.098974 0.041698"/></geometry></visual>
    <collision><origin xyz="0.008947 0.017284 0.007477" rpy="1.201612 0.110973 2.621097"/><geometry><box size="0.098974 0.098974 0.041698"/></geometry></collision>
    <inertial><origin xyz="0.008947 0.017284 0.007477"/><mass value="0.30000"/><inertia ixx="2.9387e-04" ixy="0" ixz="0" iyy="2.9387e-04" iyz="0" izz="2.9387e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007794"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007794"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2148e-07" ixy="0" ixz="0" iyy="1.2148e-07" iyz="0" izz="1.2148e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.014210 -0.022282 -0.025189" rpy="2.406273 -0.375512 0.182504"/><geometry><cylinder radius="0.007794" length="0.073018"/></geometry></visual>
    <collision><origin xyz="0.014210 -0.022282 -0.025189" rpy="2.406273 -0.375512 0.182504"/><geometry><cylinder radius="0.007794" length="0.073018"/></geometry></collision>
    <inertial><origin xyz="0.014210 -0.022282 -0.025189"/><mass value="0.01000"/><inertia ixx="2.1327e-05" ixy="0" ixz="0" iyy="2.1327e-05" iyz="0" izz="2.1327e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.013209" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013209"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013209" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013209"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013209"/><mass value="0.01000"/><inertia ixx="6.9793e-07" ixy="0" ixz="0" iyy="6.9793e-07" iyz="0" izz="6.9793e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003312" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006625"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003312" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006625"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003312"/><mass value="0.00400"/><inertia ixx="7.0215e-08" ixy="0" ixz="0" iyy="7.0215e-08" iyz="0" izz="7.0215e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007794"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007794"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2148e-07" ixy="0" ixz="0" iyy="1.2148e-07" iyz="0" izz="1.2148e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022281" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007794" length="0.044563"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022281" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007794" length="0.044563"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022281"/><mass value="0.01000"/><inertia ixx="7.9433e-06" ixy="0" ixz="0" iyy="7.9433e-06" iyz="0" izz="7.9433e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.021547" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007170" length="0.043093"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021547" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007170" length="0.043093"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021547"/><mass value="0.01000"/><inertia ixx="7.4281e-06" ixy="0" ixz="0" iyy="7.4281e-06" iyz="0" izz="7.4281e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009694" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006547" length="0.019387"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009694" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006547" length="0.019387"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009694"/><mass value="0.01000"/><inertia ixx="1.5034e-06" ixy="0" ixz="0" iyy="1.5034e-06" iyz="0" izz="1.5034e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.001009 0.028100 0.070100" rpy="-0.680918 0.152756 -0.463398"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.006171 0.037308 0.049954" rpy="0.943048 0.310173 2.540466"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.44140" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.417353 -0.399784 -0.116794"/>
    <axis xyz="-0.914870 -0.168846 -0.366749"/>
    <limit lower="-1.55990" upper="0.27328" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.028420 -0.044565 -0.050378" rpy="2.406273 -0.375512 0.182504"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.23121" upper="0.12619" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.000000 -0.000000 0.026418" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.045958 0.041812 -0.008064" rpy="-1.167569 -0.600065 -0.743675"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.44140" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.55990" upper="0.27328" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.044563" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03745" upper="0.00385" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.043093" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14786" upper="0.08288" effort="2" velocity="4"/>
  </joint>
</robot>
