<?xml version="1.0"?>
<robot name="proc_row_9000482">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.032099" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.083756 0.032068 0.064198"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032099" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.083756 0.032068 0.064198"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032099"/><mass value="0.30000"/><inertia ixx="2.1045e-04" ixy="0" ixz="0" iyy="2.1045e-04" iyz="0" izz="2.1045e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.020670" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007647" length="0.041340"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020670" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007647" length="0.041340"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020670"/><mass value="0.01000"/><inertia ixx="6.8359e-06" ixy="0" ixz="0" iyy="6.8359e-06" iyz="0" izz="6.8359e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013311" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007035" length="0.026621"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013311" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007035" length="0.026621"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013311"/><mass value="0.01000"/><inertia ixx="2.8347e-06" ixy="0" ixz="0" iyy="2.8347e-06" iyz="0" izz="2.8347e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010560" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010560"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010560" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010560"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010560"/><mass value="0.01000"/><inertia ixx="4.4609e-07" ixy="0" ixz="0" iyy="4.4609e-07" iyz="0" izz="4.4609e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.035914" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013904 0.013904 0.071828"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035914" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013904 0.013904 0.071828"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035914"/><mass value="0.01000"/><inertia ixx="5.1592e-06" ixy="0" ixz="0" iyy="5.1592e-06" iyz="0" izz="5.1592e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012592" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012791 0.012791 0.025184"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012592" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012791 0.012791 0.025184"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012592"/><mass value="0.01000"/><inertia ixx="6.3425e-07" ixy="0" ixz="0" iyy="6.3425e-07" iyz="0" izz="6.3425e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.037058 -0.032642 0.024023" rpy="-1.570796 -0.000000 2.340739"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01557" upper="0.19799" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.041340" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08449" upper="1.12270" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.026621" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84976" upper="0.09741" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.021121" rpy="-1.332339 -0.584592 0.103915"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.008315 0.073150" rpy="0.000000 -0.043464 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11602" upper="1.09158" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.071828" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07974" upper="1.05505" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.025184" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
