<?xml version="1.0"?>
<robot name="proc_opposed_9000332">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014217" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081035 0.081058 0.028434"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014217" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081035 0.081058 0.028434"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014217"/><mass value="0.30000"/><inertia ixx="1.9711e-04" ixy="0" ixz="0" iyy="1.9711e-04" iyz="0" izz="1.9711e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.002068 0.000361 0.006678" rpy="-0.243852 -0.184340 0.762855"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.002068 0.000361 0.006678" rpy="-0.243852 -0.184340 0.762855"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.002068 0.000361 0.006678"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.004885 0.008605 -0.019097" rpy="-2.823199 -0.362895 0.306075"/><geometry><box size="0.019180 0.019180 0.043016"/></geometry></visual>
    <collision><origin xyz="0.004885 0.008605 -0.019097" rpy="-2.823199 -0.362895 0.306075"/><geometry><box size="0.019180 0.019180 0.043016"/></geometry></collision>
    <inertial><origin xyz="0.004885 0.008605 -0.019097"/><mass value="0.01000"/><inertia ixx="1.8504e-06" ixy="0" ixz="0" iyy="1.8504e-06" iyz="0" izz="1.8504e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014078" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017646 0.017646 0.028157"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014078" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017646 0.017646 0.028157"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014078"/><mass value="0.01000"/><inertia ixx="7.9281e-07" ixy="0" ixz="0" iyy="7.9281e-07" iyz="0" izz="7.9281e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.013817" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013817"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013817" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013817"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013817"/><mass value="0.01000"/><inertia ixx="7.6362e-07" ixy="0" ixz="0" iyy="7.6362e-07" iyz="0" izz="7.6362e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.025835" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009590" length="0.051670"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.025835" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009590" length="0.051670"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.025835"/><mass value="0.01000"/><inertia ixx="1.0679e-05" ixy="0" ixz="0" iyy="1.0679e-05" iyz="0" izz="1.0679e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013495" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008823" length="0.026990"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013495" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008823" length="0.026990"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013495"/><mass value="0.01000"/><inertia ixx="2.9139e-06" ixy="0" ixz="0" iyy="2.9139e-06" iyz="0" izz="2.9139e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.087534 -0.299889 -0.838762"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.007320 -0.020365 -0.043120" rpy="-0.160851 0.075307 -1.205503"/>
    <axis xyz="-0.891423 -0.281695 -0.354982"/>
    <limit lower="-0.92324" upper="0.15322" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.009771 0.017210 -0.038193" rpy="-2.823199 -0.362895 0.306075"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75006" upper="-0.06458" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.028157" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.34006" upper="1.11621" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-0.98639" offset="0.32635"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.027634" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.030967 0.016233 -0.033244" rpy="2.796108 0.239639 2.288078"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.20490" upper="1.29395" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.051670" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09211" upper="1.11142" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.026990" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
