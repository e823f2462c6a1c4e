<?xml version="1.0"?>
<robot name="proc_row_9000258">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.042054 0.002023 0.003775" rpy="1.458374 0.650003 1.550638"/><geometry><box size="0.087030 0.023969 0.084543"/></geometry></visual>
    <collision><origin xyz="0.042054 0.002023 0.003775" rpy="1.458374 0.650003 1.550638"/><geometry><box size="0.087030 0.023969 0.084543"/></geometry></collision>
    <inertial><origin xyz="0.042054 0.002023 0.003775"/><mass value="0.30000"/><inertia ixx="2.2723e-04" ixy="0" ixz="0" iyy="2.2723e-04" iyz="0" izz="2.2723e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.762717 0.121522 1.047122"/><geometry><sphere radius="0.008773"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.762717 0.121522 1.047122"/><geometry><sphere radius="0.008773"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5393e-07" ixy="0" ixz="0" iyy="1.5393e-07" iyz="0" izz="1.5393e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.004108 -0.012729 -0.013485" rpy="-2.929744 -0.757995 -2.186167"/><geometry><cylinder radius="0.008773" length="0.037986"/></geometry></visual>
    <collision><origin xyz="-0.004108 -0.012729 -0.013485" rpy="-2.929744 -0.757995 -2.186167"/><geometry><cylinder radius="0.008773" length="0.037986"/></geometry></collision>
    <inertial><origin xyz="-0.004108 -0.012729 -0.013485"/><mass value="0.01000"/><inertia ixx="5.7716e-06" ixy="0" ixz="0" iyy="5.7716e-06" iyz="0" izz="5.7716e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.005861 -0.004648 0.006636" rpy="0.809253 0.277633 -1.155931"/><geometry><box size="0.016143 0.016143 0.019999"/></geometry></visual>
    <collision><origin xyz="-0.005861 -0.004648 0.006636" rpy="0.809253 0.277633 -1.155931"/><geometry><box size="0.016143 0.016143 0.019999"/></geometry></collision>
    <inertial><origin xyz="-0.005861 -0.004648 0.006636"/><mass value="0.01000"/><inertia ixx="3.9994e-07" ixy="0" ixz="0" iyy="3.9994e-07" iyz="0" izz="3.9994e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005009" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014739 0.014739 0.010017"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005009" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014739 0.014739 0.010017"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005009"/><mass value="0.01000"/><inertia ixx="2.1723e-07" ixy="0" ixz="0" iyy="2.1723e-07" iyz="0" izz="2.1723e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025867" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015951 0.015951 0.051735"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025867" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015951 0.015951 0.051735"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025867"/><mass value="0.01000"/><inertia ixx="2.6765e-06" ixy="0" ixz="0" iyy="2.6765e-06" iyz="0" izz="2.6765e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.017795 -0.010229 -0.002369" rpy="-1.962869 -1.266034 -1.716804"/><geometry><cylinder radius="0.007338" length="0.041324"/></geometry></visual>
    <collision><origin xyz="0.017795 -0.010229 -0.002369" rpy="-1.962869 -1.266034 -1.716804"/><geometry><cylinder radius="0.007338" length="0.041324"/></geometry></collision>
    <inertial><origin xyz="0.017795 -0.010229 -0.002369"/><mass value="0.01000"/><inertia ixx="6.8307e-06" ixy="0" ixz="0" iyy="6.8307e-06" iyz="0" izz="6.8307e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.046870 -0.018955 -0.059480" rpy="-1.173269 0.783403 0.668586"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.024033 0.008446 0.011746" rpy="-0.112423 0.650003 1.550638"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.020435 -0.047173 -0.001129" rpy="2.061438 -0.814640 0.538027"/>
    <axis xyz="0.667957 -0.289000 0.685793"/>
    <limit lower="0.00000" upper="1.24546" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.169713 -0.523953 -0.954036"/>
    <axis xyz="0.419217 0.592998 -0.687467"/>
    <limit lower="-1.00119" upper="0.08984" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.008216 -0.025457 -0.026969" rpy="-2.779849 -0.611377 2.514500"/>
    <axis xyz="-0.387632 0.880126 0.274080"/>
    <limit lower="-1.06604" upper="-0.04285" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.011722 -0.009296 0.013271" rpy="0.809253 0.277633 -1.155931"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94205" upper="-0.07296" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.093976 0.004856 0.008878" rpy="1.443835 0.647697 1.526579"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.051735" rpy="-1.798382 -1.037736 -1.656811"/>
    <axis xyz="-0.043657 -0.296874 0.953918"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
</robot>
