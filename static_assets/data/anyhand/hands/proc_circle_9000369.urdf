<?xml version="1.0"?>
<robot name="proc_circle_9000369">
  <link name="palm">
    <visual><origin xyz="0.018498 -0.005649 -0.001733" rpy="1.660622 0.099114 1.283303"/><geometry><box size="0.080171 0.080171 0.038838"/></geometry></visual>
    <collision><origin xyz="0.018498 -0.005649 -0.001733" rpy="1.660622 0.099114 1.283303"/><geometry><box size="0.080171 0.080171 0.038838"/></geometry></collision>
    <inertial><origin xyz="0.018498 -0.005649 -0.001733"/><mass value="0.30000"/><inertia ixx="1.9282e-04" ixy="0" ixz="0" iyy="1.9282e-04" iyz="0" izz="1.9282e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.015661" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008424" length="0.031321"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.015661" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008424" length="0.031321"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.015661"/><mass value="0.01000"/><inertia ixx="3.9241e-06" ixy="0" ixz="0" iyy="3.9241e-06" iyz="0" izz="3.9241e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.008533 0.008799 -0.000730" rpy="1.664059 -0.878741 -2.443455"/><geometry><cylinder radius="0.007750" length="0.024558"/></geometry></visual>
    <collision><origin xyz="-0.008533 0.008799 -0.000730" rpy="1.664059 -0.878741 -2.443455"/><geometry><cylinder radius="0.007750" length="0.024558"/></geometry></collision>
    <inertial><origin xyz="-0.008533 0.008799 -0.000730"/><mass value="0.01000"/><inertia ixx="2.4123e-06" ixy="0" ixz="0" iyy="2.4123e-06" iyz="0" izz="2.4123e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008683" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014152 0.014152 0.017366"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008683" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014152 0.014152 0.017366"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008683"/><mass value="0.01000"/><inertia ixx="3.0159e-07" ixy="0" ixz="0" iyy="3.0159e-07" iyz="0" izz="3.0159e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.008159" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008159"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.008159" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008159"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.008159"/><mass value="0.01000"/><inertia ixx="2.6626e-07" ixy="0" ixz="0" iyy="2.6626e-07" iyz="0" izz="2.6626e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.040378 -0.007255 -0.030890" rpy="-2.335179 0.517370 1.305753"/><geometry><cylinder radius="0.008424" length="0.102708"/></geometry></visual>
    <collision><origin xyz="-0.040378 -0.007255 -0.030890" rpy="-2.335179 0.517370 1.305753"/><geometry><cylinder radius="0.008424" length="0.102708"/></geometry></collision>
    <inertial><origin xyz="-0.040378 -0.007255 -0.030890"/><mass value="0.01000"/><inertia ixx="4.2195e-05" ixy="0" ixz="0" iyy="4.2195e-05" iyz="0" izz="4.2195e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.041463 -0.036059 0.008116" rpy="1.507265 -1.052131 1.116724"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.45278" upper="0.72956" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.031321" rpy="1.653533 0.768317 2.318276"/>
    <axis xyz="-0.488826 -0.410179 0.769936"/>
    <limit lower="-0.38068" upper="1.23027" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.27792" offset="0.24794"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.017066 0.017599 -0.001459" rpy="1.664059 -0.878741 -2.443455"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87082" upper="0.66898" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.21775" offset="0.06761"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 -0.000000 0.017366" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92345" upper="0.00038" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.69678" offset="-0.36511"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.016318" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.052458 0.007538 -0.016631" rpy="-0.526984 0.366636 2.492190"/>
    <axis xyz="-0.227667 -0.838774 0.494596"/>
    <limit lower="-1.30206" upper="0.15281" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.080756 -0.014510 -0.061780" rpy="2.804497 0.179740 -2.373305"/>
  </joint>
</robot>
