<?xml version="1.0"?>
<robot name="proc_row_9000207">
  <link name="post">
    <visual><origin xyz="-0.054046 0.048495 -0.090672" rpy="2.769200 -0.577215 3.031537"/><geometry><cylinder radius="0.023750" length="0.232330"/></geometry></visual>
    <collision><origin xyz="-0.054046 0.048495 -0.090672" rpy="2.769200 -0.577215 3.031537"/><geometry><cylinder radius="0.023750" length="0.232330"/></geometry></collision>
    <inertial><origin xyz="-0.054046 0.048495 -0.090672"/><mass value="0.50000"/><inertia ixx="1.0795e-02" ixy="0" ixz="0" iyy="1.0795e-02" iyz="0" izz="1.0795e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.044549 0.005177 -0.010540" rpy="-2.195198 -1.168721 2.040649"/><geometry><box size="0.070694 0.017854 0.092141"/></geometry></visual>
    <collision><origin xyz="-0.044549 0.005177 -0.010540" rpy="-2.195198 -1.168721 2.040649"/><geometry><box size="0.070694 0.017854 0.092141"/></geometry></collision>
    <inertial><origin xyz="-0.044549 0.005177 -0.010540"/><mass value="0.30000"/><inertia ixx="2.5470e-04" ixy="0" ixz="0" iyy="2.5470e-04" iyz="0" izz="2.5470e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010251"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010251"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1016e-07" ixy="0" ixz="0" iyy="2.1016e-07" iyz="0" izz="2.1016e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024694" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010251" length="0.049387"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024694" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010251" length="0.049387"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024694"/><mass value="0.01000"/><inertia ixx="9.7563e-06" ixy="0" ixz="0" iyy="9.7563e-06" iyz="0" izz="9.7563e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000152 -0.000225 -0.015141" rpy="-3.131366 -0.014687 -2.772740"/><geometry><sphere radius="0.015144"/></geometry></visual>
    <collision><origin xyz="-0.000152 -0.000225 -0.015141" rpy="-3.131366 -0.014687 -2.772740"/><geometry><sphere radius="0.015144"/></geometry></collision>
    <inertial><origin xyz="-0.000152 -0.000225 -0.015141"/><mass value="0.01000"/><inertia ixx="9.1731e-07" ixy="0" ixz="0" iyy="9.1731e-07" iyz="0" izz="9.1731e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.036777" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018638 0.018638 0.073555"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036777" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018638 0.018638 0.073555"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036777"/><mass value="0.01000"/><inertia ixx="5.4103e-06" ixy="0" ixz="0" iyy="5.4103e-06" iyz="0" izz="5.4103e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.020526" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009319" length="0.041051"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020526" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009319" length="0.041051"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020526"/><mass value="0.01000"/><inertia ixx="6.7408e-06" ixy="0" ixz="0" iyy="6.7408e-06" iyz="0" izz="6.7408e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.013911 -0.011082 0.000559" rpy="-1.520527 0.895811 -2.204215"/><geometry><cylinder radius="0.008573" length="0.035590"/></geometry></visual>
    <collision><origin xyz="0.013911 -0.011082 0.000559" rpy="-1.520527 0.895811 -2.204215"/><geometry><cylinder radius="0.008573" length="0.035590"/></geometry></collision>
    <inertial><origin xyz="0.013911 -0.011082 0.000559"/><mass value="0.01000"/><inertia ixx="5.0665e-06" ixy="0" ixz="0" iyy="5.0665e-06" iyz="0" izz="5.0665e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.002987 -0.006080 0.009481" rpy="0.560963 0.280413 0.041820"/><geometry><sphere radius="0.011652"/></geometry></visual>
    <collision><origin xyz="0.002987 -0.006080 0.009481" rpy="0.560963 0.280413 0.041820"/><geometry><sphere radius="0.011652"/></geometry></collision>
    <inertial><origin xyz="0.002987 -0.006080 0.009481"/><mass value="0.01000"/><inertia ixx="5.4312e-07" ixy="0" ixz="0" iyy="5.4312e-07" iyz="0" izz="5.4312e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-1.322050 -0.466752 -0.551298"/>
    <axis xyz="0.431119 0.890901 0.142942"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.008244 -0.008370 0.027304" rpy="-1.033042 -1.387636 2.486303"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.025094 0.011412 -0.009158" rpy="2.517191 -1.168721 2.040649"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.029998 0.001320 -0.037573" rpy="3.141593 -0.727550 3.141593"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.22711" upper="1.22711" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.049387" rpy="-3.126758 0.010011 -2.772591"/>
    <axis xyz="-0.932641 -0.360506 0.014686"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.019825 -0.075818 -0.012828" rpy="1.570796 -0.000000 0.099005"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13348" upper="1.50251" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.073555" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.019825 -0.075818 -0.008255" rpy="1.570796 -0.000000 0.007257"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72758" upper="0.03162" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.041051" rpy="-1.520421 -0.897500 2.205769"/>
    <axis xyz="-0.369872 -0.503663 -0.780716"/>
    <limit lower="-0.07145" upper="0.69822" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.027823 -0.022164 0.001117" rpy="-1.703621 0.946253 -1.740249"/>
    <axis xyz="0.960101 0.040175 -0.276753"/>
    <limit lower="-0.13255" upper="0.78818" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.005975 -0.012159 0.018963" rpy="0.560963 0.280413 0.041820"/>
  </joint>
</robot>
