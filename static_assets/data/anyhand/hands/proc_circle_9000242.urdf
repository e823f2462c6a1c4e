<?xml version="1.0"?>
<robot name="proc_circle_9000242">
  <link name="palm">
    <visual><origin xyz="-0.003878 0.009104 0.002679" rpy="-1.233884 0.659278 0.614019"/><geometry><cylinder radius="0.053297" length="0.020502"/></geometry></visual>
    <collision><origin xyz="-0.003878 0.009104 0.002679" rpy="-1.233884 0.659278 0.614019"/><geometry><cylinder radius="0.053297" length="0.020502"/></geometry></collision>
    <inertial><origin xyz="-0.003878 0.009104 0.002679"/><mass value="0.30000"/><inertia ixx="3.4087e-04" ixy="0" ixz="0" iyy="3.4087e-04" iyz="0" izz="3.4087e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.005564 -0.003532 -0.002360" rpy="1.915844 -0.082151 -1.034649"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.005564 -0.003532 -0.002360" rpy="1.915844 -0.082151 -1.034649"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.005564 -0.003532 -0.002360"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.008672 0.024575 0.043423" rpy="0.280837 -0.468162 -2.478825"/><geometry><box size="0.020203 0.020203 0.101285"/></geometry></visual>
    <collision><origin xyz="0.008672 0.024575 0.043423" rpy="0.280837 -0.468162 -2.478825"/><geometry><box size="0.020203 0.020203 0.101285"/></geometry></collision>
    <inertial><origin xyz="0.008672 0.024575 0.043423"/><mass value="0.01000"/><inertia ixx="1.0259e-05" ixy="0" ixz="0" iyy="1.0259e-05" iyz="0" izz="1.0259e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004293" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008586"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004293" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008586"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004293"/><mass value="0.00400"/><inertia ixx="1.1796e-07" ixy="0" ixz="0" iyy="1.1796e-07" iyz="0" izz="1.1796e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017003" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010101" length="0.034007"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017003" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010101" length="0.034007"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017003"/><mass value="0.01000"/><inertia ixx="4.6259e-06" ixy="0" ixz="0" iyy="4.6259e-06" iyz="0" izz="4.6259e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014617" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018587 0.018587 0.029234"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014617" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018587 0.018587 0.029234"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014617"/><mass value="0.01000"/><inertia ixx="8.5465e-07" ixy="0" ixz="0" iyy="8.5465e-07" iyz="0" izz="8.5465e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021423" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010101" length="0.042846"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021423" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010101" length="0.042846"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021423"/><mass value="0.01000"/><inertia ixx="7.3431e-06" ixy="0" ixz="0" iyy="7.3431e-06" iyz="0" izz="7.3431e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.011965" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011965"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011965" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011965"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011965"/><mass value="0.01000"/><inertia ixx="5.7265e-07" ixy="0" ixz="0" iyy="5.7265e-07" iyz="0" izz="5.7265e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.042595 -0.007096 -0.025826" rpy="2.143685 -0.327338 1.201233"/><geometry><cylinder radius="0.010101" length="0.100632"/></geometry></visual>
    <collision><origin xyz="0.042595 -0.007096 -0.025826" rpy="2.143685 -0.327338 1.201233"/><geometry><cylinder radius="0.010101" length="0.100632"/></geometry></collision>
    <inertial><origin xyz="0.042595 -0.007096 -0.025826"/><mass value="0.01000"/><inertia ixx="4.0507e-05" ixy="0" ixz="0" iyy="4.0507e-05" iyz="0" izz="4.0507e-05"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.048364" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010101" length="0.096728"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.048364" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010101" length="0.096728"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.048364"/><mass value="0.01000"/><inertia ixx="3.7425e-05" ixy="0" ixz="0" iyy="3.7425e-05" iyz="0" izz="3.7425e-05"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.669196 -0.395424 1.296223"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.005165 0.047183 0.013913" rpy="1.750931 -0.868638 2.322710"/>
    <axis xyz="-0.703472 -0.549094 0.451247"/>
    <limit lower="-0.26597" upper="1.66162" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="0.017344 0.049149 0.086846" rpy="0.280837 -0.468162 -2.478825"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.008460 0.022360 0.043301" rpy="1.190520 0.371527 1.996466"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.26597" upper="1.66162" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.034007" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.18839" upper="1.28464" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.039742 -0.014940 0.025375" rpy="0.624624 -1.032096 2.778801"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.042846" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.047405 -0.000639 -0.014101" rpy="2.034645 -0.032887 -0.190577"/>
    <axis xyz="0.342029 0.882972 0.321523"/>
    <limit lower="-0.26597" upper="1.66162" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="finger_mount"/><child link="f4_l1"/>
    <origin xyz="0.033017 0.028328 -0.023535" rpy="-1.468466 0.158097 -0.948048"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.66162" upper="0.26597" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_tip"/>
    <origin xyz="-0.000000 -0.000000 0.096728" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
