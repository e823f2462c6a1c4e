<?xml version="1.0"?>
<robot name="proc_opposed_9000226">
  <link name="palm">
    <visual><origin xyz="0.008500 -0.006883 -0.011075" rpy="2.918768 0.753149 2.140984"/><geometry><box size="0.075519 0.074406 0.031132"/></geometry></visual>
    <collision><origin xyz="0.008500 -0.006883 -0.011075" rpy="2.918768 0.753149 2.140984"/><geometry><box size="0.075519 0.074406 0.031132"/></geometry></collision>
    <inertial><origin xyz="0.008500 -0.006883 -0.011075"/><mass value="0.30000"/><inertia ixx="1.7109e-04" ixy="0" ixz="0" iyy="1.7109e-04" iyz="0" izz="1.7109e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.030308" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009024" length="0.060617"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030308" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009024" length="0.060617"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030308"/><mass value="0.01000"/><inertia ixx="1.4698e-05" ixy="0" ixz="0" iyy="1.4698e-05" iyz="0" izz="1.4698e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011829" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016605 0.016605 0.023658"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011829" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016605 0.016605 0.023658"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011829"/><mass value="0.01000"/><inertia ixx="5.5971e-07" ixy="0" ixz="0" iyy="5.5971e-07" iyz="0" izz="5.5971e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019986" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018049 0.018049 0.039971"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019986" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018049 0.018049 0.039971"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019986"/><mass value="0.01000"/><inertia ixx="1.5977e-06" ixy="0" ixz="0" iyy="1.5977e-06" iyz="0" izz="1.5977e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.015293" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016605 0.016605 0.030585"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015293" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016605 0.016605 0.030585"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015293"/><mass value="0.01000"/><inertia ixx="9.3544e-07" ixy="0" ixz="0" iyy="9.3544e-07" iyz="0" izz="9.3544e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.040898 -0.002837 -0.026096" rpy="2.810021 0.753149 2.140984"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.31721" upper="1.39137" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.060617" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29970" upper="1.95005" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.25821" offset="0.14942"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.023658" rpy="-1.645743 -0.928418 -0.850986"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.005143 -0.034447 -0.033892" rpy="3.133386 -0.753149 -1.000609"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.039971" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
</robot>
