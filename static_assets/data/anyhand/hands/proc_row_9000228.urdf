<?xml version="1.0"?>
<robot name="proc_row_9000228">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.044169" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.094043 0.017153 0.088339"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.044169" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.094043 0.017153 0.088339"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.044169"/><mass value="0.30000"/><inertia ixx="2.6532e-04" ixy="0" ixz="0" iyy="2.6532e-04" iyz="0" izz="2.6532e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.001745 -0.003304 -0.001428" rpy="1.936721 -0.070502 0.458928"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.001745 -0.003304 -0.001428" rpy="1.936721 -0.070502 0.458928"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.001745 -0.003304 -0.001428"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.021762" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010619" length="0.043524"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021762" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010619" length="0.043524"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021762"/><mass value="0.01000"/><inertia ixx="7.5773e-06" ixy="0" ixz="0" iyy="7.5773e-06" iyz="0" izz="7.5773e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.011523" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019539 0.019539 0.023045"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011523" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019539 0.019539 0.023045"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011523"/><mass value="0.01000"/><inertia ixx="5.3109e-07" ixy="0" ixz="0" iyy="5.3109e-07" iyz="0" izz="5.3109e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8639e-07" ixy="0" ixz="0" iyy="1.8639e-07" iyz="0" izz="1.8639e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.041960" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019307 0.019307 0.083919"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041960" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019307 0.019307 0.083919"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041960"/><mass value="0.01000"/><inertia ixx="7.0424e-06" ixy="0" ixz="0" iyy="7.0424e-06" iyz="0" izz="7.0424e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.006250 0.003688 0.000581" rpy="1.399635 -1.083367 -1.952369"/><geometry><sphere radius="0.008881"/></geometry></visual>
    <collision><origin xyz="-0.006250 0.003688 0.000581" rpy="1.399635 -1.083367 -1.952369"/><geometry><sphere radius="0.008881"/></geometry></collision>
    <inertial><origin xyz="-0.006250 0.003688 0.000581"/><mass value="0.01000"/><inertia ixx="3.1552e-07" ixy="0" ixz="0" iyy="3.1552e-07" iyz="0" izz="3.1552e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8639e-07" ixy="0" ixz="0" iyy="1.8639e-07" iyz="0" izz="1.8639e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.014680" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009654" length="0.029360"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014680" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009654" length="0.029360"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014680"/><mass value="0.01000"/><inertia ixx="3.4481e-06" ixy="0" ixz="0" iyy="3.4481e-06" iyz="0" izz="3.4481e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.010919 0.006588 0.003581" rpy="-1.042429 -1.004752 -1.485703"/><geometry><box size="0.017763 0.017763 0.026492"/></geometry></visual>
    <collision><origin xyz="0.010919 0.006588 0.003581" rpy="-1.042429 -1.004752 -1.485703"/><geometry><box size="0.017763 0.017763 0.026492"/></geometry></collision>
    <inertial><origin xyz="0.010919 0.006588 0.003581"/><mass value="0.01000"/><inertia ixx="7.0182e-07" ixy="0" ixz="0" iyy="7.0182e-07" iyz="0" izz="7.0182e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.001370 -0.008606 -0.004637" rpy="-2.166241 -0.577970 -2.944929"/><geometry><box size="0.016218 0.016218 0.019742"/></geometry></visual>
    <collision><origin xyz="-0.001370 -0.008606 -0.004637" rpy="-2.166241 -0.577970 -2.944929"/><geometry><box size="0.016218 0.016218 0.019742"/></geometry></collision>
    <inertial><origin xyz="-0.001370 -0.008606 -0.004637"/><mass value="0.01000"/><inertia ixx="3.8975e-07" ixy="0" ixz="0" iyy="3.8975e-07" iyz="0" izz="3.8975e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.008071" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014674 0.014674 0.016141"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008071" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014674 0.014674 0.016141"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008071"/><mass value="0.01000"/><inertia ixx="2.6054e-07" ixy="0" ixz="0" iyy="2.6054e-07" iyz="0" izz="2.6054e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.012949 0.054761 0.087853" rpy="-0.223910 0.744200 -0.107432"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.008577 0.026502" rpy="2.782233 0.099699 0.453855"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.043190 -0.026964 0.028926" rpy="-1.570796 -0.000000 2.185640"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.07494" upper="-0.01520" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.043524" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09456" upper="1.11473" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.023045" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.030031 -0.004481 0.099993" rpy="0.000000 -0.034772 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.32857" upper="0.32857" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05755" upper="1.19713" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.083919" rpy="1.414612 1.032296 1.917792"/>
    <axis xyz="-0.174407 -0.434672 0.883540"/>
    <limit lower="0.07628" upper="1.05862" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.030031 -0.000075 0.099993" rpy="0.000000 0.081481 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.41977" upper="0.41977" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14477" upper="0.59888" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.029360" rpy="1.072884 -0.969041 1.490192"/>
    <axis xyz="0.045580 -0.534357 0.844029"/>
    <limit lower="-0.11273" upper="0.48730" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.021838 0.013176 0.007162" rpy="-0.731065 0.494519 2.125972"/>
    <axis xyz="0.821428 0.163660 -0.546325"/>
    <limit lower="-0.60476" upper="0.18712" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.002739 -0.017211 -0.009274" rpy="-2.166241 -0.577970 -2.944929"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15958" upper="0.51470" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.016141" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
