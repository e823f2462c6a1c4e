<?xml version="1.0"?>
<robot name="proc_opposed_9000233">
  <link name="post">
    <visual><origin xyz="0.034017 0.082644 0.051159" rpy="-0.994777 -0.422475 -0.650736"/><geometry><cylinder radius="0.021706" length="0.205956"/></geometry></visual>
    <collision><origin xyz="0.034017 0.082644 0.051159" rpy="-0.994777 -0.422475 -0.650736"/><geometry><cylinder radius="0.021706" length="0.205956"/></geometry></collision>
    <inertial><origin xyz="0.034017 0.082644 0.051159"/><mass value="0.50000"/><inertia ixx="8.4836e-03" ixy="0" ixz="0" iyy="8.4836e-03" iyz="0" izz="8.4836e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.020200 -0.007492 -0.008781" rpy="2.290663 -0.961259 -1.838920"/><geometry><box size="0.044047 0.092292 0.046530"/></geometry></visual>
    <collision><origin xyz="-0.020200 -0.007492 -0.008781" rpy="2.290663 -0.961259 -1.838920"/><geometry><box size="0.044047 0.092292 0.046530"/></geometry></collision>
    <inertial><origin xyz="-0.020200 -0.007492 -0.008781"/><mass value="0.30000"/><inertia ixx="2.5553e-04" ixy="0" ixz="0" iyy="2.5553e-04" iyz="0" izz="2.5553e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.390269 1.147889 3.045479"/><geometry><sphere radius="0.007309"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.390269 1.147889 3.045479"/><geometry><sphere radius="0.007309"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0683e-07" ixy="0" ixz="0" iyy="1.0683e-07" iyz="0" izz="1.0683e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.023983" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014617 0.014617 0.047967"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023983" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014617 0.014617 0.047967"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023983"/><mass value="0.01000"/><inertia ixx="2.3008e-06" ixy="0" ixz="0" iyy="2.3008e-06" iyz="0" izz="2.3008e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.022734" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006724" length="0.045467"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022734" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006724" length="0.045467"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022734"/><mass value="0.01000"/><inertia ixx="8.2691e-06" ixy="0" ixz="0" iyy="8.2691e-06" iyz="0" izz="8.2691e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007309"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007309"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.0683e-07" ixy="0" ixz="0" iyy="1.0683e-07" iyz="0" izz="1.0683e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.027515" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007309" length="0.055030"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.027515" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007309" length="0.055030"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.027515"/><mass value="0.01000"/><inertia ixx="1.2113e-05" ixy="0" ixz="0" iyy="1.2113e-05" iyz="0" izz="1.2113e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.022583" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006724" length="0.045167"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022583" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006724" length="0.045167"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022583"/><mass value="0.01000"/><inertia ixx="8.1601e-06" ixy="0" ixz="0" iyy="8.1601e-06" iyz="0" izz="8.1601e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003106" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006212"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003106" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006212"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003106"/><mass value="0.00400"/><inertia ixx="6.1749e-08" ixy="0" ixz="0" iyy="6.1749e-08" iyz="0" izz="6.1749e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007309"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007309"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0683e-07" ixy="0" ixz="0" iyy="1.0683e-07" iyz="0" izz="1.0683e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.001921 0.024433 -0.021423" rpy="3.102341 -0.851811 1.544473"/><geometry><cylinder radius="0.007309" length="0.065103"/></geometry></visual>
    <collision><origin xyz="0.001921 0.024433 -0.021423" rpy="3.102341 -0.851811 1.544473"/><geometry><cylinder radius="0.007309" length="0.065103"/></geometry></collision>
    <inertial><origin xyz="0.001921 0.024433 -0.021423"/><mass value="0.01000"/><inertia ixx="1.6954e-05" ixy="0" ixz="0" iyy="1.6954e-05" iyz="0" izz="1.6954e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.198005 -0.349227 1.335671"/>
    <axis xyz="-0.205725 0.903680 0.375553"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.563310 -0.384993 1.794634"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="0.706383 -1.051631 0.310653"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.139383 0.444992 -1.019988"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.034837 0.010715 -0.055839" rpy="-1.596241 0.039567 0.421182"/>
    <axis xyz="0.068568 -0.994921 -0.073689"/>
    <limit lower="-0.35734" upper="0.35734" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.390269 1.147889 3.045479"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.047967" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.034837 -0.010715 -0.055839" rpy="2.940430 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.35734" upper="0.35734" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.31853" upper="1.09281" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.055030" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09195" upper="1.32810" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.80502" offset="0.39837"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.045167" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.034837 0.000000 -0.055839" rpy="3.063342 -0.000000 1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.35734" upper="0.35734" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.290635 -0.059052 1.553430"/>
    <axis xyz="-0.017335 -0.658393 -0.752475"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.003842 0.048867 -0.042845" rpy="3.102341 -0.851811 1.544473"/>
  </joint>
</robot>
