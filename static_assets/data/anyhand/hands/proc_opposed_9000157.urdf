<?xml version="1.0"?>
<robot name="proc_opposed_9000157">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.102275" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016230" length="0.204550"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.102275" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016230" length="0.204550"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.102275"/><mass value="0.50000"/><inertia ixx="8.3681e-03" ixy="0" ixz="0" iyy="8.3681e-03" iyz="0" izz="8.3681e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.006383 0.001893 -0.007485" rpy="-2.980426 0.712123 -0.044482"/><geometry><box size="0.062990 0.073298 0.020035"/></geometry></visual>
    <collision><origin xyz="-0.006383 0.001893 -0.007485" rpy="-2.980426 0.712123 -0.044482"/><geometry><box size="0.062990 0.073298 0.020035"/></geometry></collision>
    <inertial><origin xyz="-0.006383 0.001893 -0.007485"/><mass value="0.30000"/><inertia ixx="1.6118e-04" ixy="0" ixz="0" iyy="1.6118e-04" iyz="0" izz="1.6118e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003049 -0.002391 -0.000994" rpy="1.822050 -0.032675 0.897334"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003049 -0.002391 -0.000994" rpy="1.822050 -0.032675 0.897334"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003049 -0.002391 -0.000994"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019161" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020196 0.020196 0.038321"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019161" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020196 0.020196 0.038321"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019161"/><mass value="0.01000"/><inertia ixx="1.4685e-06" ixy="0" ixz="0" iyy="1.4685e-06" iyz="0" izz="1.4685e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.007432" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018580 0.018580 0.014864"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007432" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018580 0.018580 0.014864"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007432"/><mass value="0.01000"/><inertia ixx="3.4523e-07" ixy="0" ixz="0" iyy="3.4523e-07" iyz="0" izz="3.4523e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.004875" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008482" length="0.009751"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004875" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008482" length="0.009751"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004875"/><mass value="0.01000"/><inertia ixx="3.8030e-07" ixy="0" ixz="0" iyy="3.8030e-07" iyz="0" izz="3.8030e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.002454" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007674" length="0.004909"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002454" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007674" length="0.004909"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002454"/><mass value="0.01000"/><inertia ixx="2.3559e-07" ixy="0" ixz="0" iyy="2.3559e-07" iyz="0" izz="2.3559e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.006330 -0.014355 0.009797" rpy="-0.590676 -0.879253 2.702407"/><geometry><box size="0.020196 0.020196 0.036993"/></geometry></visual>
    <collision><origin xyz="0.006330 -0.014355 0.009797" rpy="-0.590676 -0.879253 2.702407"/><geometry><box size="0.020196 0.020196 0.036993"/></geometry></collision>
    <inertial><origin xyz="0.006330 -0.014355 0.009797"/><mass value="0.01000"/><inertia ixx="1.3685e-06" ixy="0" ixz="0" iyy="1.3685e-06" iyz="0" izz="1.3685e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013325" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013325"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013325" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013325"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013325"/><mass value="0.01000"/><inertia ixx="7.1025e-07" ixy="0" ixz="0" iyy="7.1025e-07" iyz="0" izz="7.1025e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.081759 -0.627902 -2.998980"/>
    <axis xyz="-0.115020 0.411223 -0.904249"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.001175 0.001412 0.000791" rpy="-3.017468 -0.420055 -1.186598"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.805307 -0.862229 0.815078"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.023827 -0.016059 -0.026748" rpy="3.118318 0.712123 -0.044482"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92971" upper="0.31363" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.038321" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66674" upper="0.10372" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.014864" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.59771" upper="0.07312" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.009751" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00215" upper="0.75978" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-0.98031" offset="0.12384"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.004909" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.017123 0.028204 -0.021269" rpy="1.478014 0.810081 -1.414877"/>
    <axis xyz="0.577205 -0.271163 -0.770263"/>
    <limit lower="-1.54648" upper="0.38191" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.012660 -0.028710 0.019594" rpy="-0.590676 -0.879253 2.702407"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07829" upper="1.51526" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.026650" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
