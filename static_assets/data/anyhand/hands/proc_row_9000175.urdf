<?xml version="1.0"?>
<robot name="proc_row_9000175">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.030048 -0.013465 0.010352" rpy="-1.259632 0.202284 -1.927556"/><geometry><box size="0.063437 0.034825 0.069031"/></geometry></visual>
    <collision><origin xyz="0.030048 -0.013465 0.010352" rpy="-1.259632 0.202284 -1.927556"/><geometry><box size="0.063437 0.034825 0.069031"/></geometry></collision>
    <inertial><origin xyz="0.030048 -0.013465 0.010352"/><mass value="0.30000"/><inertia ixx="1.4296e-04" ixy="0" ixz="0" iyy="1.4296e-04" iyz="0" izz="1.4296e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.009187 0.017141 -0.001455" rpy="1.698398 -0.944250 -2.753137"/><geometry><box size="0.020001 0.020001 0.039004"/></geometry></visual>
    <collision><origin xyz="-0.009187 0.017141 -0.001455" rpy="1.698398 -0.944250 -2.753137"/><geometry><box size="0.020001 0.020001 0.039004"/></geometry></collision>
    <inertial><origin xyz="-0.009187 0.017141 -0.001455"/><mass value="0.01000"/><inertia ixx="1.5213e-06" ixy="0" ixz="0" iyy="1.5213e-06" iyz="0" izz="1.5213e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.005360 -0.006644 0.016121" rpy="-0.462706 0.157742 2.767799"/><geometry><cylinder radius="0.009200" length="0.036483"/></geometry></visual>
    <collision><origin xyz="-0.005360 -0.006644 0.016121" rpy="-0.462706 0.157742 2.767799"/><geometry><cylinder radius="0.009200" length="0.036483"/></geometry></collision>
    <inertial><origin xyz="-0.005360 -0.006644 0.016121"/><mass value="0.01000"/><inertia ixx="5.3241e-06" ixy="0" ixz="0" iyy="5.3241e-06" iyz="0" izz="5.3241e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.002747" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008400"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002747" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008400"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002747"/><mass value="0.01000"/><inertia ixx="2.8226e-07" ixy="0" ixz="0" iyy="2.8226e-07" iyz="0" izz="2.8226e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.035534" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018182 0.018182 0.071067"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.035534" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018182 0.018182 0.071067"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.035534"/><mass value="0.01000"/><inertia ixx="5.0505e-06" ixy="0" ixz="0" iyy="5.0505e-06" iyz="0" izz="5.0505e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009099" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009099"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009099" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009099"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009099"/><mass value="0.01000"/><inertia ixx="3.3114e-07" ixy="0" ixz="0" iyy="3.3114e-07" iyz="0" izz="3.3114e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.030003 0.054161 0.095683" rpy="2.542924 1.373829 -2.655855"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.007082 0.013428 0.045055" rpy="2.071782 0.571868 -2.718974"/>
    <axis xyz="-0.542665 -0.222086 0.810057"/>
    <limit lower="0.00934" upper="0.76662" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.018374 0.034282 -0.002910" rpy="-2.760591 1.065234 -0.346481"/>
    <axis xyz="0.919390 -0.360617 0.157089"/>
    <limit lower="-0.77933" upper="-0.04853" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.010721 -0.013288 0.032242" rpy="-0.462706 0.157742 2.767799"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75955" upper="0.18326" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.005494" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.067665 -0.031683 0.029530" rpy="-1.254643 0.194229 -1.902228"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.071067" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.018197" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
