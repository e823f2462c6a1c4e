<?xml version="1.0"?>
<robot name="proc_row_9000503">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.012249 0.025259 -0.015122" rpy="-2.073069 -0.172786 0.545664"/><geometry><box size="0.066632 0.025846 0.063773"/></geometry></visual>
    <collision><origin xyz="-0.012249 0.025259 -0.015122" rpy="-2.073069 -0.172786 0.545664"/><geometry><box size="0.066632 0.025846 0.063773"/></geometry></collision>
    <inertial><origin xyz="-0.012249 0.025259 -0.015122"/><mass value="0.30000"/><inertia ixx="1.3320e-04" ixy="0" ixz="0" iyy="1.3320e-04" iyz="0" izz="1.3320e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010046"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010046"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0182e-07" ixy="0" ixz="0" iyy="2.0182e-07" iyz="0" izz="2.0182e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.010007 -0.006595 -0.024820" rpy="2.779619 0.273192 -0.369033"/><geometry><box size="0.020091 0.020091 0.055124"/></geometry></visual>
    <collision><origin xyz="-0.010007 -0.006595 -0.024820" rpy="2.779619 0.273192 -0.369033"/><geometry><box size="0.020091 0.020091 0.055124"/></geometry></collision>
    <inertial><origin xyz="-0.010007 -0.006595 -0.024820"/><mass value="0.01000"/><inertia ixx="3.0386e-06" ixy="0" ixz="0" iyy="3.0386e-06" iyz="0" izz="3.0386e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.003401 0.006326 0.006167" rpy="-0.617407 0.645255 0.209523"/><geometry><box size="0.018484 0.018484 0.018932"/></geometry></visual>
    <collision><origin xyz="0.003401 0.006326 0.006167" rpy="-0.617407 0.645255 0.209523"/><geometry><box size="0.018484 0.018484 0.018932"/></geometry></collision>
    <inertial><origin xyz="0.003401 0.006326 0.006167"/><mass value="0.01000"/><inertia ixx="3.5842e-07" ixy="0" ixz="0" iyy="3.5842e-07" iyz="0" izz="3.5842e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.003845 0.002534 -0.005955" rpy="2.572198 -0.350388 -2.645749"/><geometry><box size="0.016876 0.016876 0.015056"/></geometry></visual>
    <collision><origin xyz="-0.003845 0.002534 -0.005955" rpy="2.572198 -0.350388 -2.645749"/><geometry><box size="0.016876 0.016876 0.015056"/></geometry></collision>
    <inertial><origin xyz="-0.003845 0.002534 -0.005955"/><mass value="0.01000"/><inertia ixx="2.8481e-07" ixy="0" ixz="0" iyy="2.8481e-07" iyz="0" izz="2.8481e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023381" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018265 0.018265 0.046762"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023381" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018265 0.018265 0.046762"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023381"/><mass value="0.01000"/><inertia ixx="2.1867e-06" ixy="0" ixz="0" iyy="2.1867e-06" iyz="0" izz="2.1867e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.018609" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008402" length="0.037217"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018609" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008402" length="0.037217"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018609"/><mass value="0.01000"/><inertia ixx="5.5405e-06" ixy="0" ixz="0" iyy="5.5405e-06" iyz="0" izz="5.5405e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.003961 -0.060114 0.044852" rpy="0.480948 0.163633 -0.455809"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.043331 0.009058 0.012813" rpy="0.958028 0.952403 -1.831185"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.85349" upper="0.85349" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.881897 0.371563 -0.269663"/>
    <axis xyz="0.898088 -0.347336 -0.269807"/>
    <limit lower="-0.01914" upper="0.98926" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.020014 -0.013189 -0.049640" rpy="-2.540285 0.787086 0.149532"/>
    <axis xyz="0.781474 0.166175 -0.601402"/>
    <limit lower="-0.05683" upper="0.94430" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.006801 0.012651 0.012333" rpy="3.032517 -0.277690 -2.397787"/>
    <axis xyz="0.826125 0.446866 -0.343262"/>
    <limit lower="-0.88049" upper="-0.02623" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.75341" offset="-0.11905"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.007690 0.005068 -0.011910" rpy="-2.510817 0.974719 1.243105"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.028798 0.059358 -0.035470" rpy="-2.066339 -0.192634 0.508626"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07489" upper="1.28671" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.046762" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07168" upper="1.60324" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.15667" offset="0.06494"/>
  </joint>
</robot>
