<?xml version="1.0"?>
<robot name="proc_opposed_9000092">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010927" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.087384 0.076861 0.021854"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010927" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.087384 0.076861 0.021854"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010927"/><mass value="0.30000"/><inertia ixx="2.2908e-04" ixy="0" ixz="0" iyy="2.2908e-04" iyz="0" izz="2.2908e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009963"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009963"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9854e-07" ixy="0" ixz="0" iyy="1.9854e-07" iyz="0" izz="1.9854e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.024841" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009963" length="0.049683"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.024841" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009963" length="0.049683"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.024841"/><mass value="0.01000"/><inertia ixx="9.8736e-06" ixy="0" ixz="0" iyy="9.8736e-06" iyz="0" izz="9.8736e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017659" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018333 0.018333 0.035319"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017659" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018333 0.018333 0.035319"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017659"/><mass value="0.01000"/><inertia ixx="1.2474e-06" ixy="0" ixz="0" iyy="1.2474e-06" iyz="0" izz="1.2474e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.335175 -0.163838 1.795155"/><geometry><sphere radius="0.009963"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.335175 -0.163838 1.795155"/><geometry><sphere radius="0.009963"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9854e-07" ixy="0" ixz="0" iyy="1.9854e-07" iyz="0" izz="1.9854e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019499" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019927 0.019927 0.038998"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019499" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019927 0.019927 0.038998"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019499"/><mass value="0.01000"/><inertia ixx="1.5208e-06" ixy="0" ixz="0" iyy="1.5208e-06" iyz="0" izz="1.5208e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.019066" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009166" length="0.038131"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019066" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009166" length="0.038131"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019066"/><mass value="0.01000"/><inertia ixx="5.8159e-06" ixy="0" ixz="0" iyy="5.8159e-06" iyz="0" izz="5.8159e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008787" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008787"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008787" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008787"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008787"/><mass value="0.01000"/><inertia ixx="3.0883e-07" ixy="0" ixz="0" iyy="3.0883e-07" iyz="0" izz="3.0883e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.024467 0.033818" rpy="-0.153371 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.30447" upper="0.30447" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.61554" upper="0.25747" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.049683" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16613" upper="1.09018" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.035319" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.024467 0.033818" rpy="-0.629109 1.102655 1.062770"/>
    <axis xyz="0.939528 0.253456 -0.230321"/>
    <limit lower="-0.22163" upper="0.22163" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.335175 -0.163838 1.795155"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77871" upper="0.19240" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.038998" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02391" upper="0.93818" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.038131" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00654" upper="0.93442" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.017574" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
