<?xml version="1.0"?>
<robot name="proc_row_9000053">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.033680" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070223 0.016255 0.067360"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033680" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070223 0.016255 0.067360"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033680"/><mass value="0.30000"/><inertia ixx="1.4794e-04" ixy="0" ixz="0" iyy="1.4794e-04" iyz="0" izz="1.4794e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.009533 -0.002842 -0.010280" rpy="2.375819 0.078455 -1.199717"/><geometry><cylinder radius="0.007354" length="0.028610"/></geometry></visual>
    <collision><origin xyz="-0.009533 -0.002842 -0.010280" rpy="2.375819 0.078455 -1.199717"/><geometry><cylinder radius="0.007354" length="0.028610"/></geometry></collision>
    <inertial><origin xyz="-0.009533 -0.002842 -0.010280"/><mass value="0.01000"/><inertia ixx="3.2742e-06" ixy="0" ixz="0" iyy="3.2742e-06" iyz="0" izz="3.2742e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.010800 -0.004965 -0.007745" rpy="-2.643378 -0.900204 -1.037835"/><geometry><cylinder radius="0.006766" length="0.028375"/></geometry></visual>
    <collision><origin xyz="0.010800 -0.004965 -0.007745" rpy="-2.643378 -0.900204 -1.037835"/><geometry><cylinder radius="0.006766" length="0.028375"/></geometry></collision>
    <inertial><origin xyz="0.010800 -0.004965 -0.007745"/><mass value="0.01000"/><inertia ixx="3.2206e-06" ixy="0" ixz="0" iyy="3.2206e-06" iyz="0" izz="3.2206e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.009702" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006177" length="0.019404"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009702" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006177" length="0.019404"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009702"/><mass value="0.01000"/><inertia ixx="1.5060e-06" ixy="0" ixz="0" iyy="1.5060e-06" iyz="0" izz="1.5060e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025576" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006686" length="0.051153"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025576" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006686" length="0.051153"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025576"/><mass value="0.01000"/><inertia ixx="1.0466e-05" ixy="0" ixz="0" iyy="1.0466e-05" iyz="0" izz="1.0466e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014831" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006151" length="0.029663"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014831" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006151" length="0.029663"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014831"/><mass value="0.01000"/><inertia ixx="3.5196e-06" ixy="0" ixz="0" iyy="3.5196e-06" iyz="0" izz="3.5196e-06"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.028496 -0.025908 0.022396" rpy="2.717433 -0.710332 1.499206"/>
    <axis xyz="0.361506 -0.929070 -0.078375"/>
    <limit lower="-0.10092" upper="1.17762" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.019066 -0.005684 -0.020560" rpy="-1.084415 1.298509 -1.659513"/>
    <axis xyz="-0.315750 0.535259 -0.783454"/>
    <limit lower="-1.00793" upper="0.14460" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.021601 -0.009931 -0.015490" rpy="-2.643378 -0.900204 -1.037835"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01559" upper="0.93180" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.019404" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.001374 0.076046" rpy="0.000000 -0.093155 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.051153" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
</robot>
