<?xml version="1.0"?>
<robot name="proc_row_9000340">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.107128" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024116" length="0.214256"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.107128" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024116" length="0.214256"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.107128"/><mass value="0.50000"/><inertia ixx="9.1811e-03" ixy="0" ixz="0" iyy="9.1811e-03" iyz="0" izz="9.1811e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.025298 0.022240 -0.037780" rpy="-2.564446 0.471936 -1.459163"/><geometry><box size="0.086581 0.032637 0.101231"/></geometry></visual>
    <collision><origin xyz="0.025298 0.022240 -0.037780" rpy="-2.564446 0.471936 -1.459163"/><geometry><box size="0.086581 0.032637 0.101231"/></geometry></collision>
    <inertial><origin xyz="0.025298 0.022240 -0.037780"/><mass value="0.30000"/><inertia ixx="3.0743e-04" ixy="0" ixz="0" iyy="3.0743e-04" iyz="0" izz="3.0743e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.002174 0.000504 -0.003319" rpy="2.713423 0.422145 -1.067019"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.002174 0.000504 -0.003319" rpy="2.713423 0.422145 -1.067019"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.002174 0.000504 -0.003319"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.002250 0.011324 -0.009692" rpy="2.900783 -0.847239 1.691285"/><geometry><box size="0.021527 0.021527 0.030149"/></geometry></visual>
    <collision><origin xyz="0.002250 0.011324 -0.009692" rpy="2.900783 -0.847239 1.691285"/><geometry><box size="0.021527 0.021527 0.030149"/></geometry></collision>
    <inertial><origin xyz="0.002250 0.011324 -0.009692"/><mass value="0.01000"/><inertia ixx="9.0898e-07" ixy="0" ixz="0" iyy="9.0898e-07" iyz="0" izz="9.0898e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.015018" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019805 0.019805 0.030037"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015018" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019805 0.019805 0.030037"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015018"/><mass value="0.01000"/><inertia ixx="9.0221e-07" ixy="0" ixz="0" iyy="9.0221e-07" iyz="0" izz="9.0221e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007389" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009041"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007389" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009041"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007389"/><mass value="0.01000"/><inertia ixx="3.2698e-07" ixy="0" ixz="0" iyy="3.2698e-07" iyz="0" izz="3.2698e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="2.896321 0.287789 -1.383011"/><geometry><sphere radius="0.009785"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="2.896321 0.287789 -1.383011"/><geometry><sphere radius="0.009785"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9149e-07" ixy="0" ixz="0" iyy="1.9149e-07" iyz="0" izz="1.9149e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.046775" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009785" length="0.093549"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.046775" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009785" length="0.093549"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.046775"/><mass value="0.01000"/><inertia ixx="3.5006e-05" ixy="0" ixz="0" iyy="3.5006e-05" iyz="0" izz="3.5006e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.030369 -0.018318" rpy="2.836314 1.036133 -1.374815"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.001138 0.015843 -0.030599" rpy="-0.155842 0.488622 -0.181114"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.044598 0.039911 0.011477" rpy="1.879571 -0.959577 -2.220785"/>
    <axis xyz="-0.079578 0.657255 0.749455"/>
    <limit lower="-0.08513" upper="0.95151" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.004501 0.022649 -0.019385" rpy="2.900783 -0.847239 1.691285"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08454" upper="0.68602" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.030037" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78221" upper="0.05262" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.014778" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.063083 0.048484 -0.080631" rpy="0.396966 -0.663941 -0.550368"/>
    <axis xyz="-0.940151 -0.248805 0.232833"/>
    <limit lower="-0.42043" upper="0.42043" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="2.896321 0.287789 -1.383011"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06713" upper="1.04741" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.093549" rpy="-2.468915 0.876739 -2.820369"/>
  </joint>
</robot>
