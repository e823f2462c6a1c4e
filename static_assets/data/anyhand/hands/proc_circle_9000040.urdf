<?xml version="1.0"?>
<robot name="proc_circle_9000040">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.054781" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024495" length="0.109562"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054781" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024495" length="0.109562"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054781"/><mass value="0.50000"/><inertia ixx="2.4008e-03" ixy="0" ixz="0" iyy="2.4008e-03" iyz="0" izz="2.4008e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.023764 0.012645 0.010232" rpy="1.052332 -0.771343 2.438314"/><geometry><box size="0.114771 0.114771 0.057596"/></geometry></visual>
    <collision><origin xyz="0.023764 0.012645 0.010232" rpy="1.052332 -0.771343 2.438314"/><geometry><box size="0.114771 0.114771 0.057596"/></geometry></collision>
    <inertial><origin xyz="0.023764 0.012645 0.010232"/><mass value="0.30000"/><inertia ixx="3.9517e-04" ixy="0" ixz="0" iyy="3.9517e-04" iyz="0" izz="3.9517e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.014597 -0.017324 0.008485" rpy="-1.105676 0.672935 2.744578"/><geometry><box size="0.015983 0.015983 0.048380"/></geometry></visual>
    <collision><origin xyz="-0.014597 -0.017324 0.008485" rpy="-1.105676 0.672935 2.744578"/><geometry><box size="0.015983 0.015983 0.048380"/></geometry></collision>
    <inertial><origin xyz="-0.014597 -0.017324 0.008485"/><mass value="0.01000"/><inertia ixx="2.3407e-06" ixy="0" ixz="0" iyy="2.3407e-06" iyz="0" izz="2.3407e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.021982" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.014705 0.014705 0.043963"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.021982" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.014705 0.014705 0.043963"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.021982"/><mass value="0.01000"/><inertia ixx="1.9327e-06" ixy="0" ixz="0" iyy="1.9327e-06" iyz="0" izz="1.9327e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019311" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007992" length="0.038622"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019311" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007992" length="0.038622"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019311"/><mass value="0.01000"/><inertia ixx="5.9666e-06" ixy="0" ixz="0" iyy="5.9666e-06" iyz="0" izz="5.9666e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010852" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014705 0.014705 0.021704"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010852" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014705 0.014705 0.021704"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010852"/><mass value="0.01000"/><inertia ixx="4.7108e-07" ixy="0" ixz="0" iyy="4.7108e-07" iyz="0" izz="4.7108e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.007963" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006713" length="0.015926"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.007963" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006713" length="0.015926"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.007963"/><mass value="0.01000"/><inertia ixx="1.0146e-06" ixy="0" ixz="0" iyy="1.0146e-06" iyz="0" izz="1.0146e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.372946 -1.215491 -2.452041"/>
    <axis xyz="-0.268398 0.045512 -0.962232"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.001875 -0.000484 0.000500" rpy="-0.837509 -0.412818 2.780001"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.052470 0.060475 -0.006376" rpy="0.154397 -0.071050 2.890643"/>
    <axis xyz="-0.721171 0.302372 -0.623284"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.029193 -0.034648 0.016969" rpy="-1.105676 0.672935 2.744578"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 -0.000000 0.043963" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.056490 0.001579 0.057074" rpy="1.055159 -0.572308 2.307165"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78972" upper="0.23490" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.038622" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.34003" upper="0.77648" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.99209" offset="-0.05699"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.021704" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92645" upper="0.07268" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.87752" offset="-0.18345"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.015926" rpy="2.373174 1.102897 -0.692967"/>
  </joint>
</robot>
