<?xml version="1.0"?>
<robot name="proc_opposed_9000021">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015553" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081258 0.090184 0.031106"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015553" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081258 0.090184 0.031106"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015553"/><mass value="0.30000"/><inertia ixx="2.4399e-04" ixy="0" ixz="0" iyy="2.4399e-04" iyz="0" izz="2.4399e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009912"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009912"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9649e-07" ixy="0" ixz="0" iyy="1.9649e-07" iyz="0" izz="1.9649e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019312" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019824 0.019824 0.038624"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019312" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019824 0.019824 0.038624"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019312"/><mass value="0.01000"/><inertia ixx="1.4918e-06" ixy="0" ixz="0" iyy="1.4918e-06" iyz="0" izz="1.4918e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.008641 -0.011339 0.005600" rpy="-1.120989 -0.571840 2.234843"/><geometry><cylinder radius="0.009119" length="0.030633"/></geometry></visual>
    <collision><origin xyz="-0.008641 -0.011339 0.005600" rpy="-1.120989 -0.571840 2.234843"/><geometry><cylinder radius="0.009119" length="0.030633"/></geometry></collision>
    <inertial><origin xyz="-0.008641 -0.011339 0.005600"/><mass value="0.01000"/><inertia ixx="3.7535e-06" ixy="0" ixz="0" iyy="3.7535e-06" iyz="0" izz="3.7535e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.013369" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016652 0.016652 0.026738"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013369" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016652 0.016652 0.026738"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013369"/><mass value="0.01000"/><inertia ixx="7.1492e-07" ixy="0" ixz="0" iyy="7.1492e-07" iyz="0" izz="7.1492e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.006063" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007533"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006063" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007533"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006063"/><mass value="0.01000"/><inertia ixx="2.2699e-07" ixy="0" ixz="0" iyy="2.2699e-07" iyz="0" izz="2.2699e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009912"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009912"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9649e-07" ixy="0" ixz="0" iyy="1.9649e-07" iyz="0" izz="1.9649e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.002283 0.001140 0.031830" rpy="0.066185 -0.044995 2.630235"/><geometry><cylinder radius="0.009912" length="0.063864"/></geometry></visual>
    <collision><origin xyz="0.002283 0.001140 0.031830" rpy="0.066185 -0.044995 2.630235"/><geometry><cylinder radius="0.009912" length="0.063864"/></geometry></collision>
    <inertial><origin xyz="0.002283 0.001140 0.031830"/><mass value="0.01000"/><inertia ixx="1.6315e-05" ixy="0" ixz="0" iyy="1.6315e-05" iyz="0" izz="1.6315e-05"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009912"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009912"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9649e-07" ixy="0" ixz="0" iyy="1.9649e-07" iyz="0" izz="1.9649e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.008966 -0.009354 -0.007793" rpy="2.115533 0.103517 -0.701713"/><geometry><box size="0.019824 0.019824 0.030240"/></geometry></visual>
    <collision><origin xyz="-0.008966 -0.009354 -0.007793" rpy="2.115533 0.103517 -0.701713"/><geometry><box size="0.019824 0.019824 0.030240"/></geometry></collision>
    <inertial><origin xyz="-0.008966 -0.009354 -0.007793"/><mass value="0.01000"/><inertia ixx="9.1445e-07" ixy="0" ixz="0" iyy="9.1445e-07" iyz="0" izz="9.1445e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.003342 0.009551 0.004649" rpy="0.757472 -0.958719 -2.091615"/><geometry><box size="0.018238 0.018238 0.022271"/></geometry></visual>
    <collision><origin xyz="-0.003342 0.009551 0.004649" rpy="0.757472 -0.958719 -2.091615"/><geometry><box size="0.018238 0.018238 0.022271"/></geometry></collision>
    <inertial><origin xyz="-0.003342 0.009551 0.004649"/><mass value="0.01000"/><inertia ixx="4.9600e-07" ixy="0" ixz="0" iyy="4.9600e-07" iyz="0" izz="4.9600e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.009437 -0.001982 -0.002137" rpy="2.558993 -1.308687 -2.335886"/><geometry><box size="0.016652 0.016652 0.019753"/></geometry></visual>
    <collision><origin xyz="-0.009437 -0.001982 -0.002137" rpy="2.558993 -1.308687 -2.335886"/><geometry><box size="0.016652 0.016652 0.019753"/></geometry></collision>
    <inertial><origin xyz="-0.009437 -0.001982 -0.002137"/><mass value="0.01000"/><inertia ixx="3.9020e-07" ixy="0" ixz="0" iyy="3.9020e-07" iyz="0" izz="3.9020e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.262592 0.464395 2.040971"/><geometry><sphere radius="0.009912"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.262592 0.464395 2.040971"/><geometry><sphere radius="0.009912"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9649e-07" ixy="0" ixz="0" iyy="1.9649e-07" iyz="0" izz="1.9649e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.022542" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019824 0.019824 0.045084"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022542" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019824 0.019824 0.045084"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022542"/><mass value="0.01000"/><inertia ixx="2.0325e-06" ixy="0" ixz="0" iyy="2.0325e-06" iyz="0" izz="2.0325e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.001798 0.006927 0.019275" rpy="-0.207467 -0.290808 -1.191447"/><geometry><box size="0.018238 0.018238 0.041121"/></geometry></visual>
    <collision><origin xyz="0.001798 0.006927 0.019275" rpy="-0.207467 -0.290808 -1.191447"/><geometry><box size="0.018238 0.018238 0.041121"/></geometry></collision>
    <inertial><origin xyz="0.001798 0.006927 0.019275"/><mass value="0.01000"/><inertia ixx="1.6909e-06" ixy="0" ixz="0" iyy="1.6909e-06" iyz="0" izz="1.6909e-06"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.026717 0.031180 0.043017" rpy="-0.247664 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.47028" upper="0.47028" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40188" upper="0.84230" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.038624" rpy="-1.112060 0.599409 -2.249369"/>
    <axis xyz="-0.518258 0.662218 0.541181"/>
    <limit lower="-0.18570" upper="0.87618" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.017282 -0.022678 0.011200" rpy="-1.120989 -0.571840 2.234843"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05156" upper="0.65156" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.026738" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68393" upper="-0.08393" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.012126" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.026717 0.031180 0.043017" rpy="-0.213832 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.47028" upper="0.47028" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.035813 -0.071566 -2.633007"/>
    <axis xyz="0.871199 -0.488866 -0.044980"/>
    <limit lower="-0.84230" upper="0.40188" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.026717 -0.031180 0.043017" rpy="-0.238216 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.47028" upper="0.47028" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.265432 0.634769 -0.338004"/>
    <axis xyz="0.759649 -0.642072 -0.103333"/>
    <limit lower="-0.32928" upper="0.94400" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.017932 -0.018707 -0.015586" rpy="-1.444039 -1.281300 -2.990825"/>
    <axis xyz="0.285900 0.498388 -0.818456"/>
    <limit lower="-1.00724" upper="0.49354" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.10013" offset="0.08129"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.006683 0.019102 0.009297" rpy="0.186690 0.692218 -1.407933"/>
    <axis xyz="-0.179466 -0.186907 0.965846"/>
    <limit lower="0.02600" upper="1.34042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.95378" offset="0.39006"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.018874 -0.003964 -0.004274" rpy="2.558993 -1.308687 -2.335886"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.026717 -0.031180 0.043017" rpy="0.584157 -0.161448 1.147905"/>
    <axis xyz="-0.035463 -0.503197 -0.863444"/>
    <limit lower="-0.47028" upper="0.47028" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.262592 0.464395 2.040971"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84230" upper="0.40188" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.045084" rpy="0.345008 -0.087547 1.206672"/>
    <axis xyz="-0.354767 0.889903 -0.286727"/>
    <limit lower="-1.56784" upper="-0.05641" effort="2" velocity="4"/>
  </joint>
</robot>
