<?xml version="1.0"?>
<robot name="proc_row_9000388">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.042429" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.049627" length="0.084859"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042429" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.049627" length="0.084859"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042429"/><mass value="0.30000"/><inertia ixx="8.6412e-04" ixy="0" ixz="0" iyy="8.6412e-04" iyz="0" izz="8.6412e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007501"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007501"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1254e-07" ixy="0" ixz="0" iyy="1.1254e-07" iyz="0" izz="1.1254e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022095" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007501" length="0.044191"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022095" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007501" length="0.044191"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022095"/><mass value="0.01000"/><inertia ixx="7.8114e-06" ixy="0" ixz="0" iyy="7.8114e-06" iyz="0" izz="7.8114e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.008856" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013803 0.013803 0.017713"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008856" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013803 0.013803 0.017713"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008856"/><mass value="0.01000"/><inertia ixx="3.1375e-07" ixy="0" ixz="0" iyy="3.1375e-07" iyz="0" izz="3.1375e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008038" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012602 0.012602 0.016076"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008038" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012602 0.012602 0.016076"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008038"/><mass value="0.01000"/><inertia ixx="2.5844e-07" ixy="0" ixz="0" iyy="2.5844e-07" iyz="0" izz="2.5844e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.165157 0.771649 0.796594"/><geometry><sphere radius="0.006819"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.165157 0.771649 0.796594"/><geometry><sphere radius="0.006819"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.3011e-08" ixy="0" ixz="0" iyy="9.3011e-08" iyz="0" izz="9.3011e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.008660 -0.034764 -0.001350" rpy="-1.609282 0.205740 2.889595"/><geometry><cylinder radius="0.006819" length="0.071704"/></geometry></visual>
    <collision><origin xyz="-0.008660 -0.034764 -0.001350" rpy="-1.609282 0.205740 2.889595"/><geometry><cylinder radius="0.006819" length="0.071704"/></geometry></collision>
    <inertial><origin xyz="-0.008660 -0.034764 -0.001350"/><mass value="0.01000"/><inertia ixx="2.0566e-05" ixy="0" ixz="0" iyy="2.0566e-05" iyz="0" izz="2.0566e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.006288 -0.001532 -0.004509" rpy="2.273778 0.485956 1.708647"/><geometry><box size="0.012548 0.012548 0.015775"/></geometry></visual>
    <collision><origin xyz="0.006288 -0.001532 -0.004509" rpy="2.273778 0.485956 1.708647"/><geometry><box size="0.012548 0.012548 0.015775"/></geometry></collision>
    <inertial><origin xyz="0.006288 -0.001532 -0.004509"/><mass value="0.01000"/><inertia ixx="2.4885e-07" ixy="0" ixz="0" iyy="2.4885e-07" iyz="0" izz="2.4885e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.002037 -0.001952 0.000664" rpy="-1.294744 -0.572094 -2.487059"/><geometry><sphere radius="0.005797"/></geometry></visual>
    <collision><origin xyz="0.002037 -0.001952 0.000664" rpy="-1.294744 -0.572094 -2.487059"/><geometry><sphere radius="0.005797"/></geometry></collision>
    <inertial><origin xyz="0.002037 -0.001952 0.000664"/><mass value="0.00400"/><inertia ixx="5.3760e-08" ixy="0" ixz="0" iyy="5.3760e-08" iyz="0" izz="5.3760e-08"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.049627 0.025458" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.042048 -0.068098 0.033350" rpy="-1.570796 -0.000000 2.683662"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.22860" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89530" upper="0.12429" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.044191" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10618" upper="1.12353" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.017713" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04530" upper="0.84675" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.002186 0.093678" rpy="-0.982955 -0.976819 0.300819"/>
    <axis xyz="0.165829 0.733997 0.658597"/>
    <limit lower="-0.20196" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.417187 -0.817230 -2.804948"/>
    <axis xyz="0.947992 -0.244080 0.204292"/>
    <limit lower="-1.11964" upper="0.01574" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.017320 -0.069528 -0.002701" rpy="-2.303202 0.623277 -1.515070"/>
    <axis xyz="-0.121506 0.875841 -0.467053"/>
    <limit lower="-0.07549" upper="1.58427" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.012575 -0.003064 -0.009018" rpy="2.864622 0.259984 -1.032984"/>
  </joint>
</robot>
