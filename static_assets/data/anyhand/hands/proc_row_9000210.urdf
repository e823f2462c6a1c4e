<?xml version="1.0"?>
<robot name="proc_row_9000210">
  <link name="palm">
    <visual><origin xyz="-0.012926 -0.037003 0.037047" rpy="0.702997 0.450166 -0.810435"/><geometry><box size="0.067265 0.022784 0.107866"/></geometry></visual>
    <collision><origin xyz="-0.012926 -0.037003 0.037047" rpy="0.702997 0.450166 -0.810435"/><geometry><box size="0.067265 0.022784 0.107866"/></geometry></collision>
    <inertial><origin xyz="-0.012926 -0.037003 0.037047"/><mass value="0.30000"/><inertia ixx="3.4905e-04" ixy="0" ixz="0" iyy="3.4905e-04" iyz="0" izz="3.4905e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014920" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016517 0.016517 0.029839"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014920" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016517 0.016517 0.029839"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014920"/><mass value="0.01000"/><inertia ixx="8.9038e-07" ixy="0" ixz="0" iyy="8.9038e-07" iyz="0" izz="8.9038e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011577" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007598" length="0.023153"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011577" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007598" length="0.023153"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011577"/><mass value="0.01000"/><inertia ixx="2.1443e-06" ixy="0" ixz="0" iyy="2.1443e-06" iyz="0" izz="2.1443e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007293" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013874 0.013874 0.014586"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007293" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013874 0.013874 0.014586"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007293"/><mass value="0.01000"/><inertia ixx="2.1276e-07" ixy="0" ixz="0" iyy="2.1276e-07" iyz="0" izz="2.1276e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.053905" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015015 0.015015 0.107810"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.053905" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015015 0.015015 0.107810"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.053905"/><mass value="0.01000"/><inertia ixx="1.1623e-05" ixy="0" ixz="0" iyy="1.1623e-05" iyz="0" izz="1.1623e-05"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016512" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007508" length="0.033024"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016512" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007508" length="0.033024"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016512"/><mass value="0.01000"/><inertia ixx="4.3622e-06" ixy="0" ixz="0" iyy="4.3622e-06" iyz="0" izz="4.3622e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.003968 -0.006949 0.005993" rpy="0.894965 -0.289789 0.744084"/><geometry><box size="0.013814 0.013814 0.019995"/></geometry></visual>
    <collision><origin xyz="0.003968 -0.006949 0.005993" rpy="0.894965 -0.289789 0.744084"/><geometry><box size="0.013814 0.013814 0.019995"/></geometry></collision>
    <inertial><origin xyz="0.003968 -0.006949 0.005993"/><mass value="0.01000"/><inertia ixx="3.9979e-07" ixy="0" ixz="0" iyy="3.9979e-07" iyz="0" izz="3.9979e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.002590 0.001876 0.008642" rpy="0.306359 -0.180970 2.714943"/><geometry><cylinder radius="0.006306" length="0.018429"/></geometry></visual>
    <collision><origin xyz="0.002590 0.001876 0.008642" rpy="0.306359 -0.180970 2.714943"/><geometry><cylinder radius="0.006306" length="0.018429"/></geometry></collision>
    <inertial><origin xyz="0.002590 0.001876 0.008642"/><mass value="0.01000"/><inertia ixx="1.3585e-06" ixy="0" ixz="0" iyy="1.3585e-06" iyz="0" izz="1.3585e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.002335 0.003615 -0.000552" rpy="-2.486196 -1.409629 0.335557"/><geometry><sphere radius="0.005706"/></geometry></visual>
    <collision><origin xyz="0.002335 0.003615 -0.000552" rpy="-2.486196 -1.409629 0.335557"/><geometry><sphere radius="0.005706"/></geometry></collision>
    <inertial><origin xyz="0.002335 0.003615 -0.000552"/><mass value="0.01000"/><inertia ixx="1.3022e-07" ixy="0" ixz="0" iyy="1.3022e-07" iyz="0" izz="1.3022e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.045345 -0.007731 0.016062" rpy="-1.488753 -0.810383 1.121711"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16152" upper="1.18301" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.029839" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16860" upper="1.14505" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.023153" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10040" upper="1.00399" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.014586" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.044604 -0.069313 0.086079" rpy="0.695076 0.430159 -0.829025"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.30528" upper="0.15044" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.014210 -0.092845 0.073181" rpy="0.688314 0.411926 -0.845570"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65524" upper="0.13203" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.033024" rpy="-0.859110 -0.408149 -0.694882"/>
    <axis xyz="0.705033 0.649058 0.285750"/>
    <limit lower="-0.16713" upper="0.73000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.007936 -0.013898 0.011986" rpy="-0.472872 0.352738 -1.915339"/>
    <axis xyz="0.895491 -0.407065 -0.179984"/>
    <limit lower="-0.72445" upper="-0.00436" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.005179 0.003751 0.017284" rpy="1.524113 -0.891452 -2.016048"/>
    <axis xyz="-0.151521 -0.052842 -0.987041"/>
    <limit lower="-0.67514" upper="-0.01576" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.004671 0.007231 -0.001104" rpy="1.043612 -1.067174 2.855743"/>
  </joint>
</robot>
