<?xml version="1.0"?>
<robot name="proc_row_9000512">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.042808" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.082074 0.022973 0.085616"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042808" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.082074 0.022973 0.085616"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042808"/><mass value="0.30000"/><inertia ixx="2.1990e-04" ixy="0" ixz="0" iyy="2.1990e-04" iyz="0" izz="2.1990e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010426"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010426"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1739e-07" ixy="0" ixz="0" iyy="2.1739e-07" iyz="0" izz="2.1739e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.020541" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020852 0.020852 0.041082"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020541" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020852 0.020852 0.041082"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020541"/><mass value="0.01000"/><inertia ixx="1.6877e-06" ixy="0" ixz="0" iyy="1.6877e-06" iyz="0" izz="1.6877e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.004828 0.016741 0.010342" rpy="-0.116490 1.031068 1.715997"/><geometry><cylinder radius="0.009592" length="0.040524"/></geometry></visual>
    <collision><origin xyz="-0.004828 0.016741 0.010342" rpy="-0.116490 1.031068 1.715997"/><geometry><cylinder radius="0.009592" length="0.040524"/></geometry></collision>
    <inertial><origin xyz="-0.004828 0.016741 0.010342"/><mass value="0.01000"/><inertia ixx="6.5687e-06" ixy="0" ixz="0" iyy="6.5687e-06" iyz="0" izz="6.5687e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019358" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018956 0.018956 0.038717"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019358" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018956 0.018956 0.038717"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019358"/><mass value="0.01000"/><inertia ixx="1.4990e-06" ixy="0" ixz="0" iyy="1.4990e-06" iyz="0" izz="1.4990e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.009976 -0.004046 0.011406" rpy="0.209575 0.732514 -2.448359"/><geometry><cylinder radius="0.008720" length="0.031367"/></geometry></visual>
    <collision><origin xyz="-0.009976 -0.004046 0.011406" rpy="0.209575 0.732514 -2.448359"/><geometry><cylinder radius="0.008720" length="0.031367"/></geometry></collision>
    <inertial><origin xyz="-0.009976 -0.004046 0.011406"/><mass value="0.01000"/><inertia ixx="3.9357e-06" ixy="0" ixz="0" iyy="3.9357e-06" iyz="0" izz="3.9357e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007589" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015923 0.015923 0.015178"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007589" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015923 0.015923 0.015178"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007589"/><mass value="0.01000"/><inertia ixx="2.5354e-07" ixy="0" ixz="0" iyy="2.5354e-07" iyz="0" izz="2.5354e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.004732" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007203"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004732" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007203"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004732"/><mass value="0.01000"/><inertia ixx="2.0755e-07" ixy="0" ixz="0" iyy="2.0755e-07" iyz="0" izz="2.0755e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.012458" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018956 0.018956 0.024916"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012458" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018956 0.018956 0.024916"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012458"/><mass value="0.01000"/><inertia ixx="6.2079e-07" ixy="0" ixz="0" iyy="6.2079e-07" iyz="0" izz="6.2079e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.005346 0.001187 -0.010472" rpy="2.678269 0.137257 2.056684"/><geometry><box size="0.017439 0.017439 0.023634"/></geometry></visual>
    <collision><origin xyz="0.005346 0.001187 -0.010472" rpy="2.678269 0.137257 2.056684"/><geometry><box size="0.017439 0.017439 0.023634"/></geometry></collision>
    <inertial><origin xyz="0.005346 0.001187 -0.010472"/><mass value="0.01000"/><inertia ixx="5.5858e-07" ixy="0" ixz="0" iyy="5.5858e-07" iyz="0" izz="5.5858e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.010088" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007961" length="0.020175"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010088" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007961" length="0.020175"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010088"/><mass value="0.01000"/><inertia ixx="1.6282e-06" ixy="0" ixz="0" iyy="1.6282e-06" iyz="0" izz="1.6282e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.033900 -0.032650 0.022790" rpy="-1.570796 -0.000000 2.633759"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.63072" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23101" upper="0.16063" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.041082" rpy="1.017425 0.240601 -1.647434"/>
    <axis xyz="-0.074357 0.508495 -0.857849"/>
    <limit lower="-0.11305" upper="1.02550" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.024803 -0.002222 0.097094" rpy="0.000000 -0.052782 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06285" upper="0.79972" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.038717" rpy="-0.340883 0.689401 2.405565"/>
    <axis xyz="-0.571885 -0.475115 -0.668741"/>
    <limit lower="-0.06527" upper="0.84065" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.019952 -0.008092 0.022811" rpy="0.209575 0.732514 -2.448359"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82572" upper="-0.08923" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.015178" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04670" upper="0.85456" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.009464" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.024803 0.000090 0.097094" rpy="0.000000 -0.063604 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08217" upper="1.09028" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.024916" rpy="3.028691 -0.469407 2.116134"/>
    <axis xyz="-0.462602 0.875944 -0.136827"/>
    <limit lower="-0.09859" upper="1.05135" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.010691 0.002375 -0.020944" rpy="2.678269 0.137257 2.056684"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12043" upper="0.97909" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.020175" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
