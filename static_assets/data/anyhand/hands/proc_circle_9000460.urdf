<?xml version="1.0"?>
<robot name="proc_circle_9000460">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.021621" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.047657" length="0.043242"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021621" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.047657" length="0.043242"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021621"/><mass value="0.30000"/><inertia ixx="2.7254e-04" ixy="0" ixz="0" iyy="2.7254e-04" iyz="0" izz="2.7254e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.007604 -0.023265 -0.010143" rpy="-2.739083 -1.141663 -1.692785"/><geometry><box size="0.020895 0.020895 0.052988"/></geometry></visual>
    <collision><origin xyz="0.007604 -0.023265 -0.010143" rpy="-2.739083 -1.141663 -1.692785"/><geometry><box size="0.020895 0.020895 0.052988"/></geometry></collision>
    <inertial><origin xyz="0.007604 -0.023265 -0.010143"/><mass value="0.01000"/><inertia ixx="2.8078e-06" ixy="0" ixz="0" iyy="2.8078e-06" iyz="0" izz="2.8078e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.025939" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.019223 0.019223 0.051879"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025939" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.019223 0.019223 0.051879"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025939"/><mass value="0.01000"/><inertia ixx="2.6914e-06" ixy="0" ixz="0" iyy="2.6914e-06" iyz="0" izz="2.6914e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.043656" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.020895 0.020895 0.087312"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.043656" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.020895 0.020895 0.087312"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.043656"/><mass value="0.01000"/><inertia ixx="7.6234e-06" ixy="0" ixz="0" iyy="7.6234e-06" iyz="0" izz="7.6234e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019995" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.020895 0.020895 0.039990"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019995" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.020895 0.020895 0.039990"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019995"/><mass value="0.01000"/><inertia ixx="1.5992e-06" ixy="0" ixz="0" iyy="1.5992e-06" iyz="0" izz="1.5992e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014891" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009612" length="0.029783"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014891" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009612" length="0.029783"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014891"/><mass value="0.01000"/><inertia ixx="3.5480e-06" ixy="0" ixz="0" iyy="3.5480e-06" iyz="0" izz="3.5480e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.011966 0.075277 0.059945" rpy="-2.856989 0.730211 -1.071889"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.029947 -0.008788 0.055690" rpy="-1.972792 -0.447283 2.799966"/>
    <axis xyz="-0.050632 -0.412991 0.909327"/>
    <limit lower="-0.31388" upper="1.27948" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.015208 -0.046529 -0.020285" rpy="-2.739083 -1.141663 -1.692785"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="0.08934" upper="1.37302" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.007883 0.030197 0.055690" rpy="-0.204845 -0.000000 0.255351"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.20359" upper="1.03908" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.087312" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.016236 -0.026654 0.055690" rpy="-0.141717 0.000000 2.594490"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.039990" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.029783" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
