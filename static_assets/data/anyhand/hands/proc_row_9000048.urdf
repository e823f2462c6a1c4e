<?xml version="1.0"?>
<robot name="proc_row_9000048">
  <link name="post">
    <visual><origin xyz="0.000909 0.006365 0.035860" rpy="0.159494 -0.078039 -2.832199"/><geometry><cylinder radius="0.014693" length="0.072864"/></geometry></visual>
    <collision><origin xyz="0.000909 0.006365 0.035860" rpy="0.159494 -0.078039 -2.832199"/><geometry><cylinder radius="0.014693" length="0.072864"/></geometry></collision>
    <inertial><origin xyz="0.000909 0.006365 0.035860"/><mass value="0.50000"/><inertia ixx="1.0618e-03" ixy="0" ixz="0" iyy="1.0618e-03" iyz="0" izz="1.0618e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.052347" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.069762 0.031529 0.104694"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052347" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.069762 0.031529 0.104694"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052347"/><mass value="0.30000"/><inertia ixx="3.2882e-04" ixy="0" ixz="0" iyy="3.2882e-04" iyz="0" izz="3.2882e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009698"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009698"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8812e-07" ixy="0" ixz="0" iyy="1.8812e-07" iyz="0" izz="1.8812e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.019793" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009698" length="0.039586"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019793" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009698" length="0.039586"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019793"/><mass value="0.01000"/><inertia ixx="6.2682e-06" ixy="0" ixz="0" iyy="6.2682e-06" iyz="0" izz="6.2682e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.017568" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017845 0.017845 0.035137"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017568" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017845 0.017845 0.035137"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017568"/><mass value="0.01000"/><inertia ixx="1.2346e-06" ixy="0" ixz="0" iyy="1.2346e-06" iyz="0" izz="1.2346e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.011602 -0.030797 0.035139" rpy="-0.669563 -0.374053 3.069389"/><geometry><cylinder radius="0.008817" length="0.096286"/></geometry></visual>
    <collision><origin xyz="0.011602 -0.030797 0.035139" rpy="-0.669563 -0.374053 3.069389"/><geometry><cylinder radius="0.008817" length="0.096286"/></geometry></collision>
    <inertial><origin xyz="0.011602 -0.030797 0.035139"/><mass value="0.01000"/><inertia ixx="3.7084e-05" ixy="0" ixz="0" iyy="3.7084e-05" iyz="0" izz="3.7084e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.009369 -0.032522 -0.012513" rpy="1.730291 -0.078039 -2.832199"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.015765 0.031408" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.032032 -0.031495 0.025315" rpy="-1.570796 -0.000000 1.985827"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.18074" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02266" upper="1.54305" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.039586" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.25635" upper="0.06213" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.035137" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.002806 0.115511" rpy="-0.688349 -0.141358 -2.851959"/>
    <axis xyz="-0.928429 0.067153 0.365392"/>
    <limit lower="-0.16597" upper="1.48054" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.023203 -0.061594 0.070277" rpy="-1.959276 -0.439211 2.066475"/>
  </joint>
</robot>
