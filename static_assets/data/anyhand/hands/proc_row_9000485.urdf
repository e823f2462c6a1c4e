<?xml version="1.0"?>
<robot name="proc_row_9000485">
  <link name="palm">
    <visual><origin xyz="0.023930 -0.012532 0.019754" rpy="0.661332 0.725784 0.382238"/><geometry><box size="0.079792 0.019547 0.066929"/></geometry></visual>
    <collision><origin xyz="0.023930 -0.012532 0.019754" rpy="0.661332 0.725784 0.382238"/><geometry><box size="0.079792 0.019547 0.066929"/></geometry></collision>
    <inertial><origin xyz="0.023930 -0.012532 0.019754"/><mass value="0.30000"/><inertia ixx="1.9100e-04" ixy="0" ixz="0" iyy="1.9100e-04" iyz="0" izz="1.9100e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021381" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010585" length="0.042762"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021381" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010585" length="0.042762"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021381"/><mass value="0.01000"/><inertia ixx="7.3144e-06" ixy="0" ixz="0" iyy="7.3144e-06" iyz="0" izz="7.3144e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013774" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013774"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013774" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013774"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013774"/><mass value="0.01000"/><inertia ixx="7.5892e-07" ixy="0" ixz="0" iyy="7.5892e-07" iyz="0" izz="7.5892e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009623"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009623"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8519e-07" ixy="0" ixz="0" iyy="1.8519e-07" iyz="0" izz="1.8519e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.052093" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019245 0.019245 0.104186"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.052093" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019245 0.019245 0.104186"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.052093"/><mass value="0.01000"/><inertia ixx="1.0855e-05" ixy="0" ixz="0" iyy="1.0855e-05" iyz="0" izz="1.0855e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.015177 0.001124 0.016342" rpy="-0.909465 0.725784 0.382238"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.036134 -0.005155 -0.037801" rpy="3.141593 -0.968106 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05743" upper="-0.06464" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.042762" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.25976" upper="-0.28827" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.87782" offset="-0.28153"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.027549" rpy="-0.137227 0.114300 -1.299976"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.000000 -0.058473 -0.014362" rpy="1.570796 -0.000000 0.115125"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.22579" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.24360" upper="-0.05218" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.104186" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
