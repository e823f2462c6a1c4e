<?xml version="1.0"?>
<robot name="proc_circle_9000127">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.117873" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017534" length="0.235746"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.117873" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017534" length="0.235746"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.117873"/><mass value="0.50000"/><inertia ixx="1.1115e-02" ixy="0" ixz="0" iyy="1.1115e-02" iyz="0" izz="1.1115e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.001244 -0.001742 -0.014152" rpy="2.994943 -0.032136 0.405816"/><geometry><box size="0.086786 0.086786 0.028626"/></geometry></visual>
    <collision><origin xyz="0.001244 -0.001742 -0.014152" rpy="2.994943 -0.032136 0.405816"/><geometry><box size="0.086786 0.086786 0.028626"/></geometry></collision>
    <inertial><origin xyz="0.001244 -0.001742 -0.014152"/><mass value="0.30000"/><inertia ixx="2.2595e-04" ixy="0" ixz="0" iyy="2.2595e-04" iyz="0" izz="2.2595e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005230 -0.001373 0.011888" rpy="0.404422 -0.140559 1.630454"/><geometry><cylinder radius="0.007764" length="0.026120"/></geometry></visual>
    <collision><origin xyz="0.005230 -0.001373 0.011888" rpy="0.404422 -0.140559 1.630454"/><geometry><cylinder radius="0.007764" length="0.026120"/></geometry></collision>
    <inertial><origin xyz="0.005230 -0.001373 0.011888"/><mass value="0.01000"/><inertia ixx="2.7291e-06" ixy="0" ixz="0" iyy="2.7291e-06" iyz="0" izz="2.7291e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012349" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007143" length="0.024699"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012349" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007143" length="0.024699"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012349"/><mass value="0.01000"/><inertia ixx="2.4401e-06" ixy="0" ixz="0" iyy="2.4401e-06" iyz="0" izz="2.4401e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.004940" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006522" length="0.009881"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004940" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006522" length="0.009881"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004940"/><mass value="0.01000"/><inertia ixx="3.9052e-07" ixy="0" ixz="0" iyy="3.9052e-07" iyz="0" izz="3.9052e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.041493" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015529 0.015529 0.082986"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.041493" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015529 0.015529 0.082986"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.041493"/><mass value="0.01000"/><inertia ixx="6.8867e-06" ixy="0" ixz="0" iyy="6.8867e-06" iyz="0" izz="6.8867e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.031185" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015529 0.015529 0.062370"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.031185" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.015529 0.015529 0.062370"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.031185"/><mass value="0.01000"/><inertia ixx="3.8900e-06" ixy="0" ixz="0" iyy="3.8900e-06" iyz="0" izz="3.8900e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.022345" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007143" length="0.044689"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.022345" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007143" length="0.044689"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.022345"/><mass value="0.01000"/><inertia ixx="7.9886e-06" ixy="0" ixz="0" iyy="7.9886e-06" iyz="0" izz="7.9886e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.675563 0.281113 -0.818213"/>
    <axis xyz="0.656696 0.688182 -0.308473"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.662982 0.313587 0.808806"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="0.122476 0.086999 -1.968914"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.025776 -0.000130 -0.041077" rpy="2.908328 0.327731 -0.139724"/>
    <axis xyz="-0.059034 0.988376 0.140096"/>
    <limit lower="-0.44637" upper="0.97329" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.010460 -0.002745 0.023776" rpy="0.404422 -0.140559 1.630454"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.45813" upper="0.27218" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.14838" offset="-0.29042"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.024699" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.29613" upper="0.48715" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.18570" offset="-0.09211"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.021646 0.018587 -0.039213" rpy="2.903768 0.143924 2.480818"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.33953" upper="0.33473" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.007682 -0.033712 -0.034003" rpy="2.738752 -0.067361 0.157646"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.32943" upper="0.19056" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.062370" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.13735" upper="1.64570" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.92655" offset="0.36391"/>
  </joint>
</robot>
