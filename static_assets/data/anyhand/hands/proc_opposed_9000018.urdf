<?xml version="1.0"?>
<robot name="proc_opposed_9000018">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014410" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.041770 0.071043 0.028821"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014410" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.041770 0.071043 0.028821"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014410"/><mass value="0.30000"/><inertia ixx="1.5141e-04" ixy="0" ixz="0" iyy="1.5141e-04" iyz="0" izz="1.5141e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.013573 -0.012676 0.022585" rpy="0.490302 -0.504204 1.555173"/><geometry><box size="0.018603 0.018603 0.058480"/></geometry></visual>
    <collision><origin xyz="0.013573 -0.012676 0.022585" rpy="0.490302 -0.504204 1.555173"/><geometry><box size="0.018603 0.018603 0.058480"/></geometry></collision>
    <inertial><origin xyz="0.013573 -0.012676 0.022585"/><mass value="0.01000"/><inertia ixx="3.4199e-06" ixy="0" ixz="0" iyy="3.4199e-06" iyz="0" izz="3.4199e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.025114" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008557" length="0.050229"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.025114" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008557" length="0.050229"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.025114"/><mass value="0.01000"/><inertia ixx="1.0092e-05" ixy="0" ixz="0" iyy="1.0092e-05" iyz="0" izz="1.0092e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.036574" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018603 0.018603 0.073147"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036574" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018603 0.018603 0.073147"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036574"/><mass value="0.01000"/><inertia ixx="5.3505e-06" ixy="0" ixz="0" iyy="5.3505e-06" iyz="0" izz="5.3505e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003953" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007906"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003953" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007906"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003953"/><mass value="0.00400"/><inertia ixx="1.0002e-07" ixy="0" ixz="0" iyy="1.0002e-07" iyz="0" izz="1.0002e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.013784" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018603 0.018603 0.027567"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013784" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018603 0.018603 0.027567"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013784"/><mass value="0.01000"/><inertia ixx="7.5994e-07" ixy="0" ixz="0" iyy="7.5994e-07" iyz="0" izz="7.5994e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.013657" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017115 0.017115 0.027314"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013657" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017115 0.017115 0.027314"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013657"/><mass value="0.01000"/><inertia ixx="7.4607e-07" ixy="0" ixz="0" iyy="7.4607e-07" iyz="0" izz="7.4607e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.004018 0.003026 0.009743" rpy="0.173615 0.446112 2.882138"/><geometry><cylinder radius="0.007813" length="0.021929"/></geometry></visual>
    <collision><origin xyz="-0.004018 0.003026 0.009743" rpy="0.173615 0.446112 2.882138"/><geometry><cylinder radius="0.007813" length="0.021929"/></geometry></collision>
    <inertial><origin xyz="-0.004018 0.003026 0.009743"/><mass value="0.01000"/><inertia ixx="1.9236e-06" ixy="0" ixz="0" iyy="1.9236e-06" iyz="0" izz="1.9236e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.007583 0.022220 0.040122" rpy="-0.514641 -0.649310 -1.553622"/>
    <axis xyz="0.013679 0.875452 0.483111"/>
    <limit lower="-0.19418" upper="1.48290" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.027145 -0.025351 0.045171" rpy="0.490302 -0.504204 1.555173"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04950" upper="-0.04628" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.050229" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.007583 0.022220 0.040122" rpy="-0.119380 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.57953" upper="0.28244" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.073147" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.022220 0.040122" rpy="-0.014831 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16350" upper="0.90823" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.027567" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.00431" upper="0.04283" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.027314" rpy="0.301154 0.375173 -2.785078"/>
    <axis xyz="0.871937 -0.231445 0.431461"/>
    <limit lower="-1.00103" upper="-0.07715" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.008036 0.006052 0.019486" rpy="0.173615 0.446112 2.882138"/>
  </joint>
</robot>
