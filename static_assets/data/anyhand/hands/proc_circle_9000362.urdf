<?xml version="1.0"?>
<robot name="proc_circle_9000362">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.029017" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.057198" length="0.058034"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029017" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.057198" length="0.058034"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029017"/><mass value="0.30000"/><inertia ixx="4.0415e-04" ixy="0" ixz="0" iyy="4.0415e-04" iyz="0" izz="4.0415e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.036950" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016041 0.016041 0.073899"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.036950" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016041 0.016041 0.073899"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.036950"/><mass value="0.01000"/><inertia ixx="5.4611e-06" ixy="0" ixz="0" iyy="5.4611e-06" iyz="0" izz="5.4611e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.034517" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008020" length="0.069035"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034517" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008020" length="0.069035"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034517"/><mass value="0.01000"/><inertia ixx="1.9063e-05" ixy="0" ixz="0" iyy="1.9063e-05" iyz="0" izz="1.9063e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.021350" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008020" length="0.042699"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.021350" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008020" length="0.042699"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.021350"/><mass value="0.01000"/><inertia ixx="7.2929e-06" ixy="0" ixz="0" iyy="7.2929e-06" iyz="0" izz="7.2929e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011985" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.011985"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011985" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.011985"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011985"/><mass value="0.01000"/><inertia ixx="5.7454e-07" ixy="0" ixz="0" iyy="5.7454e-07" iyz="0" izz="5.7454e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.001923 0.009922 -0.051119" rpy="-2.953278 -0.051668 0.073242"/><geometry><box size="0.016041 0.016041 0.104216"/></geometry></visual>
    <collision><origin xyz="0.001923 0.009922 -0.051119" rpy="-2.953278 -0.051668 0.073242"/><geometry><box size="0.016041 0.016041 0.104216"/></geometry></collision>
    <inertial><origin xyz="0.001923 0.009922 -0.051119"/><mass value="0.01000"/><inertia ixx="1.0861e-05" ixy="0" ixz="0" iyy="1.0861e-05" iyz="0" izz="1.0861e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003409" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006817"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003409" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006817"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003409"/><mass value="0.00400"/><inertia ixx="7.4363e-08" ixy="0" ixz="0" iyy="7.4363e-08" iyz="0" izz="7.4363e-08"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.013367 -0.041057 0.068055" rpy="-0.244542 -0.000000 2.826833"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.41026" upper="1.62531" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.073899" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.038552 -0.019445 0.068055" rpy="-0.159963 -0.000000 -2.037939"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17828" upper="1.67904" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.069035" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.021727 0.037313 0.068055" rpy="-0.113251 -0.000000 -0.527302"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01133" upper="0.48419" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.042699" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.56543" upper="0.02442" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.023970" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.041437 0.012137 0.068055" rpy="2.651279 -0.011192 1.374772"/>
    <axis xyz="0.995988 0.073079 0.051645"/>
    <limit lower="-0.20286" upper="1.11252" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="0.003845 0.019844 -0.102237" rpy="-2.953278 -0.051668 0.073242"/>
  </joint>
</robot>
