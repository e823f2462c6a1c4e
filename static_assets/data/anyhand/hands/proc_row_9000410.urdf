<?xml version="1.0"?>
<robot name="proc_row_9000410">
  <link name="palm">
    <visual><origin xyz="0.013942 -0.013011 -0.043880" rpy="2.852082 0.294466 1.592325"/><geometry><box size="0.067763 0.028595 0.095690"/></geometry></visual>
    <collision><origin xyz="0.013942 -0.013011 -0.043880" rpy="2.852082 0.294466 1.592325"/><geometry><box size="0.067763 0.028595 0.095690"/></geometry></collision>
    <inertial><origin xyz="0.013942 -0.013011 -0.043880"/><mass value="0.30000"/><inertia ixx="2.7470e-04" ixy="0" ixz="0" iyy="2.7470e-04" iyz="0" izz="2.7470e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.028227" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015029 0.015029 0.056454"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.028227" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015029 0.015029 0.056454"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.028227"/><mass value="0.01000"/><inertia ixx="3.1870e-06" ixy="0" ixz="0" iyy="3.1870e-06" iyz="0" izz="3.1870e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014427" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013827 0.013827 0.028854"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014427" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013827 0.013827 0.028854"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014427"/><mass value="0.01000"/><inertia ixx="8.3256e-07" ixy="0" ixz="0" iyy="8.3256e-07" iyz="0" izz="8.3256e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025150" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013663 0.013663 0.050300"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025150" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013663 0.013663 0.050300"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025150"/><mass value="0.01000"/><inertia ixx="2.5301e-06" ixy="0" ixz="0" iyy="2.5301e-06" iyz="0" izz="2.5301e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008940" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006285" length="0.017880"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008940" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006285" length="0.017880"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008940"/><mass value="0.01000"/><inertia ixx="1.2787e-06" ixy="0" ixz="0" iyy="1.2787e-06" iyz="0" izz="1.2787e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000955 0.004174 0.000922" rpy="1.256706 0.820899 3.133226"/><geometry><cylinder radius="0.005739" length="0.008761"/></geometry></visual>
    <collision><origin xyz="-0.000955 0.004174 0.000922" rpy="1.256706 0.820899 3.133226"/><geometry><cylinder radius="0.005739" length="0.008761"/></geometry></collision>
    <inertial><origin xyz="-0.000955 0.004174 0.000922"/><mass value="0.01000"/><inertia ixx="3.0699e-07" ixy="0" ixz="0" iyy="3.0699e-07" iyz="0" izz="3.0699e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.014955" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006832" length="0.029911"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014955" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006832" length="0.029911"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014955"/><mass value="0.01000"/><inertia ixx="3.5786e-06" ixy="0" ixz="0" iyy="3.5786e-06" iyz="0" izz="3.5786e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013856" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012570 0.012570 0.027713"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013856" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012570 0.012570 0.027713"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013856"/><mass value="0.01000"/><inertia ixx="7.6798e-07" ixy="0" ixz="0" iyy="7.6798e-07" iyz="0" izz="7.6798e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000477 0.004915 0.008607" rpy="-0.518723 -0.049817 0.009673"/><geometry><sphere radius="0.009924"/></geometry></visual>
    <collision><origin xyz="-0.000477 0.004915 0.008607" rpy="-0.518723 -0.049817 0.009673"/><geometry><sphere radius="0.009924"/></geometry></collision>
    <inertial><origin xyz="-0.000477 0.004915 0.008607"/><mass value="0.01000"/><inertia ixx="3.9391e-07" ixy="0" ixz="0" iyy="3.9391e-07" iyz="0" izz="3.9391e-07"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.019823 -0.039060 -0.034579" rpy="1.668039 -0.398908 -0.996921"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.63186" upper="0.13797" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.056454" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.38553" upper="0.08629" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.028854" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.026958 -0.048696 -0.090961" rpy="2.851906 0.296397 1.591724"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07585" upper="1.06355" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.050300" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08920" upper="1.00704" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.017880" rpy="1.353321 0.219880 -2.343891"/>
    <axis xyz="0.681540 -0.005703 0.731759"/>
    <limit lower="-0.99032" upper="-0.03302" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.001911 0.008348 0.001845" rpy="2.486972 -0.199200 -2.822645"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.024456 -0.009180 -0.103473" rpy="2.847735 0.338651 1.578367"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19312" upper="1.03065" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.029911" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03937" upper="0.76008" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.027713" rpy="0.518874 0.048058 0.016305"/>
    <axis xyz="-0.998713 -0.009661 -0.049797"/>
    <limit lower="-1.13359" upper="-0.04121" effort="2" velocity="4"/>
  </joint>
</robot>
