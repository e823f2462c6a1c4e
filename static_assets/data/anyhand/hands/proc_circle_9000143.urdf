<?xml version="1.0"?>
<robot name="proc_circle_9000143">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.101688" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022155" length="0.203376"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.101688" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022155" length="0.203376"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.101688"/><mass value="0.50000"/><inertia ixx="8.2724e-03" ixy="0" ixz="0" iyy="8.2724e-03" iyz="0" izz="8.2724e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.027422" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045957" length="0.054844"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027422" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045957" length="0.054844"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027422"/><mass value="0.30000"/><inertia ixx="3.6094e-04" ixy="0" ixz="0" iyy="3.6094e-04" iyz="0" izz="3.6094e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.024815" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018563 0.018563 0.049631"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024815" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018563 0.018563 0.049631"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024815"/><mass value="0.01000"/><inertia ixx="2.4632e-06" ixy="0" ixz="0" iyy="2.4632e-06" iyz="0" izz="2.4632e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.008948 -0.004730 -0.005198" rpy="-2.056503 0.206873 -2.165076"/><geometry><cylinder radius="0.008539" length="0.022755"/></geometry></visual>
    <collision><origin xyz="0.008948 -0.004730 -0.005198" rpy="-2.056503 0.206873 -2.165076"/><geometry><cylinder radius="0.008539" length="0.022755"/></geometry></collision>
    <inertial><origin xyz="0.008948 -0.004730 -0.005198"/><mass value="0.01000"/><inertia ixx="2.0712e-06" ixy="0" ixz="0" iyy="2.0712e-06" iyz="0" izz="2.0712e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.010133" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007797" length="0.020266"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010133" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007797" length="0.020266"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010133"/><mass value="0.01000"/><inertia ixx="1.6429e-06" ixy="0" ixz="0" iyy="1.6429e-06" iyz="0" izz="1.6429e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.004811 0.002336 0.003389" rpy="0.312198 0.973425 3.061733"/><geometry><sphere radius="0.007054"/></geometry></visual>
    <collision><origin xyz="-0.004811 0.002336 0.003389" rpy="0.312198 0.973425 3.061733"/><geometry><sphere radius="0.007054"/></geometry></collision>
    <inertial><origin xyz="-0.004811 0.002336 0.003389"/><mass value="0.01000"/><inertia ixx="1.9904e-07" ixy="0" ixz="0" iyy="1.9904e-07" iyz="0" izz="1.9904e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.040615" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009282" length="0.081230"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.040615" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009282" length="0.081230"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.040615"/><mass value="0.01000"/><inertia ixx="2.6393e-05" ixy="0" ixz="0" iyy="2.6393e-05" iyz="0" izz="2.6393e-05"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.026357" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018563 0.018563 0.052715"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026357" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.018563 0.018563 0.052715"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026357"/><mass value="0.01000"/><inertia ixx="2.7789e-06" ixy="0" ixz="0" iyy="2.7789e-06" iyz="0" izz="2.7789e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.008735 0.019040 -0.015844" rpy="-2.457801 0.679055 -1.086730"/><geometry><cylinder radius="0.008539" length="0.052531"/></geometry></visual>
    <collision><origin xyz="0.008735 0.019040 -0.015844" rpy="-2.457801 0.679055 -1.086730"/><geometry><cylinder radius="0.008539" length="0.052531"/></geometry></collision>
    <inertial><origin xyz="0.008735 0.019040 -0.015844"/><mass value="0.01000"/><inertia ixx="1.1038e-05" ixy="0" ixz="0" iyy="1.1038e-05" iyz="0" izz="1.1038e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.028118 0.012262 0.066125" rpy="-0.109540 -0.000000 -1.159559"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65479" upper="0.39229" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.049631" rpy="-2.403344 -0.904983 -2.661866"/>
    <axis xyz="-0.547974 -0.810886 -0.205400"/>
    <limit lower="-0.15109" upper="0.96726" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.017895 -0.009460 -0.010397" rpy="-2.056503 0.206873 -2.165076"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91529" upper="-0.03117" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 -0.000000 0.020266" rpy="0.603475 0.863065 -2.610855"/>
    <axis xyz="-0.560678 0.044871 -0.826817"/>
    <limit lower="0.35646" upper="1.36161" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-1.02379" offset="0.37454"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.016821 0.025653 0.066125" rpy="-0.101175 0.000000 0.580385"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.46051" upper="1.66503" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.009076 -0.029303 0.066125" rpy="-0.040285 0.000000 2.841243"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.03301" upper="0.45862" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.052715" rpy="2.264817 -0.339039 -1.176667"/>
    <axis xyz="0.362145 -0.688763 -0.628058"/>
    <limit lower="-0.52612" upper="0.99023" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.94954" offset="-0.04065"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.017471 0.038081 -0.031688" rpy="-2.038937 -0.055810 2.209196"/>
  </joint>
</robot>
