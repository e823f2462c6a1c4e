<?xml version="1.0"?>
<robot name="proc_circle_9000373">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.014474 0.008849 -0.000915" rpy="1.630735 0.454191 2.145856"/><geometry><cylinder radius="0.052854" length="0.033978"/></geometry></visual>
    <collision><origin xyz="0.014474 0.008849 -0.000915" rpy="1.630735 0.454191 2.145856"/><geometry><cylinder radius="0.052854" length="0.033978"/></geometry></collision>
    <inertial><origin xyz="0.014474 0.008849 -0.000915"/><mass value="0.30000"/><inertia ixx="3.3523e-04" ixy="0" ixz="0" iyy="3.3523e-04" iyz="0" izz="3.3523e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.015744" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.019918 0.019918 0.031487"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015744" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.019918 0.019918 0.031487"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015744"/><mass value="0.01000"/><inertia ixx="9.9145e-07" ixy="0" ixz="0" iyy="9.9145e-07" iyz="0" izz="9.9145e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015043" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009162" length="0.030086"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015043" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009162" length="0.030086"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015043"/><mass value="0.01000"/><inertia ixx="3.6206e-06" ixy="0" ixz="0" iyy="3.6206e-06" iyz="0" izz="3.6206e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.009950" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008366" length="0.019899"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009950" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008366" length="0.019899"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009950"/><mass value="0.01000"/><inertia ixx="1.5839e-06" ixy="0" ixz="0" iyy="1.5839e-06" iyz="0" izz="1.5839e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.011720 -0.009288 -0.012468" rpy="2.348025 -0.419905 0.519233"/><geometry><box size="0.019918 0.019918 0.038939"/></geometry></visual>
    <collision><origin xyz="0.011720 -0.009288 -0.012468" rpy="2.348025 -0.419905 0.519233"/><geometry><box size="0.019918 0.019918 0.038939"/></geometry></collision>
    <inertial><origin xyz="0.011720 -0.009288 -0.012468"/><mass value="0.01000"/><inertia ixx="1.5162e-06" ixy="0" ixz="0" iyy="1.5162e-06" iyz="0" izz="1.5162e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011165" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018325 0.018325 0.022330"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011165" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018325 0.018325 0.022330"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011165"/><mass value="0.01000"/><inertia ixx="4.9864e-07" ixy="0" ixz="0" iyy="4.9864e-07" iyz="0" izz="4.9864e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.011103" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016731 0.016731 0.022207"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011103" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016731 0.016731 0.022207"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011103"/><mass value="0.01000"/><inertia ixx="4.9314e-07" ixy="0" ixz="0" iyy="4.9314e-07" iyz="0" izz="4.9314e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.003422 0.000345 0.010254" rpy="0.308307 -0.100131 1.975320"/><geometry><sphere radius="0.010815"/></geometry></visual>
    <collision><origin xyz="0.003422 0.000345 0.010254" rpy="0.308307 -0.100131 1.975320"/><geometry><sphere radius="0.010815"/></geometry></collision>
    <inertial><origin xyz="0.003422 0.000345 0.010254"/><mass value="0.01000"/><inertia ixx="4.6789e-07" ixy="0" ixz="0" iyy="4.6789e-07" iyz="0" izz="4.6789e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.033008" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009959" length="0.066016"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033008" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009959" length="0.066016"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033008"/><mass value="0.01000"/><inertia ixx="1.7433e-05" ixy="0" ixz="0" iyy="1.7433e-05" iyz="0" izz="1.7433e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.005654 -0.003516 0.013252" rpy="0.394872 -0.253385 1.556027"/><geometry><sphere radius="0.014831"/></geometry></visual>
    <collision><origin xyz="0.005654 -0.003516 0.013252" rpy="0.394872 -0.253385 1.556027"/><geometry><sphere radius="0.014831"/></geometry></collision>
    <inertial><origin xyz="0.005654 -0.003516 0.013252"/><mass value="0.01000"/><inertia ixx="8.7979e-07" ixy="0" ixz="0" iyy="8.7979e-07" iyz="0" izz="8.7979e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004233" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008465"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004233" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008465"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004233"/><mass value="0.00400"/><inertia ixx="1.1466e-07" ixy="0" ixz="0" iyy="1.1466e-07" iyz="0" izz="1.1466e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.010843 -0.023933 -0.006667" rpy="-2.679712 0.167403 0.095581"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.028149 0.044827 0.025876" rpy="1.417856 0.691542 2.164180"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.94358" upper="0.43989" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.031487" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08417" upper="0.68417" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.030086" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02665" upper="1.04072" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.058080 -0.005988 0.007895" rpy="0.355286 -0.929071 0.514887"/>
    <axis xyz="-0.792778 -0.453107 -0.407674"/>
    <limit lower="-0.60377" upper="0.44768" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.023439 -0.018575 -0.024936" rpy="2.348025 -0.419905 0.519233"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.68853" upper="0.14986" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.022330" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06249" upper="0.59446" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.022207" rpy="0.033600 -0.321978 -1.996349"/>
    <axis xyz="-0.391610 0.914685 0.099964"/>
    <limit lower="0.06393" upper="0.66393" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.006845 0.000689 0.020508" rpy="0.308307 -0.100131 1.975320"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.032229 0.031562 -0.037902" rpy="-1.886877 0.277376 -1.037409"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.066016" rpy="-0.259308 -0.391128 -1.555331"/>
    <axis xyz="0.014297 0.967964 0.250682"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.011308 -0.007031 0.026505" rpy="0.394872 -0.253385 1.556027"/>
  </joint>
</robot>
