<?xml version="1.0"?>
<robot name="proc_circle_9000266">
  <link name="palm">
    <visual><origin xyz="-0.006288 -0.011251 0.007110" rpy="1.050547 -0.238526 -0.375124"/><geometry><box size="0.109688 0.109688 0.029440"/></geometry></visual>
    <collision><origin xyz="-0.006288 -0.011251 0.007110" rpy="1.050547 -0.238526 -0.375124"/><geometry><box size="0.109688 0.109688 0.029440"/></geometry></collision>
    <inertial><origin xyz="-0.006288 -0.011251 0.007110"/><mass value="0.30000"/><inertia ixx="3.6094e-04" ixy="0" ixz="0" iyy="3.6094e-04" iyz="0" izz="3.6094e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.000472 0.005445 -0.004373" rpy="2.483108 0.660082 -2.385006"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.000472 0.005445 -0.004373" rpy="2.483108 0.660082 -2.385006"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.000472 0.005445 -0.004373"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014528" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009397" length="0.029057"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014528" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009397" length="0.029057"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014528"/><mass value="0.01000"/><inertia ixx="3.3772e-06" ixy="0" ixz="0" iyy="3.3772e-06" iyz="0" izz="3.3772e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004619 -0.005130 0.008335" rpy="0.551841 -0.440804 1.339092"/><geometry><box size="0.017291 0.017291 0.021645"/></geometry></visual>
    <collision><origin xyz="0.004619 -0.005130 0.008335" rpy="0.551841 -0.440804 1.339092"/><geometry><box size="0.017291 0.017291 0.021645"/></geometry></collision>
    <inertial><origin xyz="0.004619 -0.005130 0.008335"/><mass value="0.01000"/><inertia ixx="4.6850e-07" ixy="0" ixz="0" iyy="4.6850e-07" iyz="0" izz="4.6850e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.003777 0.004154 0.001936" rpy="-0.876751 1.036102 -0.116469"/><geometry><cylinder radius="0.007894" length="0.011877"/></geometry></visual>
    <collision><origin xyz="0.003777 0.004154 0.001936" rpy="-0.876751 1.036102 -0.116469"/><geometry><cylinder radius="0.007894" length="0.011877"/></geometry></collision>
    <inertial><origin xyz="0.003777 0.004154 0.001936"/><mass value="0.01000"/><inertia ixx="5.6424e-07" ixy="0" ixz="0" iyy="5.6424e-07" iyz="0" izz="5.6424e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.034879" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009397" length="0.069759"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.034879" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009397" length="0.069759"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.034879"/><mass value="0.01000"/><inertia ixx="1.9465e-05" ixy="0" ixz="0" iyy="1.9465e-05" iyz="0" izz="1.9465e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012928" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008646" length="0.025856"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012928" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008646" length="0.025856"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012928"/><mass value="0.01000"/><inertia ixx="2.6741e-06" ixy="0" ixz="0" iyy="2.6741e-06" iyz="0" izz="2.6741e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.009106 -0.788945 -0.046978"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.005846 -0.008114 0.055890" rpy="0.689169 -0.129510 0.190808"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.15350" upper="0.48188" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.029057" rpy="-0.551718 -0.440963 -1.339074"/>
    <axis xyz="-0.207686 -0.880240 -0.426667"/>
    <limit lower="-1.44703" upper="0.32270" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.02100" offset="-0.21930"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.009238 -0.010260 0.016670" rpy="1.911549 -0.443966 0.174700"/>
    <axis xyz="-0.506125 0.059216 0.860425"/>
    <limit lower="-1.75880" upper="0.31847" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.20906" offset="-0.31415"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.014554 -0.054710 -0.004324" rpy="-0.965303 0.194774 -2.896670"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.069759" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.025856" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
</robot>
