<?xml version="1.0"?>
<robot name="proc_row_9000172">
  <link name="post">
    <visual><origin xyz="-0.043759 -0.020026 0.009346" rpy="1.349151 -0.521244 -1.029848"/><geometry><cylinder radius="0.020793" length="0.098045"/></geometry></visual>
    <collision><origin xyz="-0.043759 -0.020026 0.009346" rpy="1.349151 -0.521244 -1.029848"/><geometry><cylinder radius="0.020793" length="0.098045"/></geometry></collision>
    <inertial><origin xyz="-0.043759 -0.020026 0.009346"/><mass value="0.50000"/><inertia ixx="1.9226e-03" ixy="0" ixz="0" iyy="1.9226e-03" iyz="0" izz="1.9226e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.020509 0.003096 0.042241" rpy="-0.138097 -0.436449 0.167806"/><geometry><box size="0.090142 0.029397 0.094117"/></geometry></visual>
    <collision><origin xyz="-0.020509 0.003096 0.042241" rpy="-0.138097 -0.436449 0.167806"/><geometry><box size="0.090142 0.029397 0.094117"/></geometry></collision>
    <inertial><origin xyz="-0.020509 0.003096 0.042241"/><mass value="0.30000"/><inertia ixx="2.6574e-04" ixy="0" ixz="0" iyy="2.6574e-04" iyz="0" izz="2.6574e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.458837 0.048573 -0.844495"/><geometry><sphere radius="0.009200"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.458837 0.048573 -0.844495"/><geometry><sphere radius="0.009200"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6928e-07" ixy="0" ixz="0" iyy="1.6928e-07" iyz="0" izz="1.6928e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018015" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018400 0.018400 0.036030"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018015" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018400 0.018400 0.036030"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018015"/><mass value="0.01000"/><inertia ixx="1.2981e-06" ixy="0" ixz="0" iyy="1.2981e-06" iyz="0" izz="1.2981e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011405" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008464" length="0.022811"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011405" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008464" length="0.022811"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011405"/><mass value="0.01000"/><inertia ixx="2.0813e-06" ixy="0" ixz="0" iyy="2.0813e-06" iyz="0" izz="2.0813e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.009498" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007728" length="0.018997"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009498" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007728" length="0.018997"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009498"/><mass value="0.01000"/><inertia ixx="1.4435e-06" ixy="0" ixz="0" iyy="1.4435e-06" iyz="0" izz="1.4435e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.000000 0.000000 0.003910" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007820"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003910" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007820"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003910"/><mass value="0.00400"/><inertia ixx="9.7843e-08" ixy="0" ixz="0" iyy="9.7843e-08" iyz="0" izz="9.7843e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014492" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008364" length="0.028983"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014492" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008364" length="0.028983"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014492"/><mass value="0.01000"/><inertia ixx="3.3602e-06" ixy="0" ixz="0" iyy="3.3602e-06" iyz="0" izz="3.3602e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008141" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015389 0.015389 0.016283"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008141" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015389 0.015389 0.016283"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008141"/><mass value="0.01000"/><inertia ixx="2.6513e-07" ixy="0" ixz="0" iyy="2.6513e-07" iyz="0" izz="2.6513e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.002898 0.001979 0.002059" rpy="-0.880306 -0.652550 -1.436453"/><geometry><cylinder radius="0.007025" length="0.008137"/></geometry></visual>
    <collision><origin xyz="0.002898 0.001979 0.002059" rpy="-0.880306 -0.652550 -1.436453"/><geometry><cylinder radius="0.007025" length="0.008137"/></geometry></collision>
    <inertial><origin xyz="0.002898 0.001979 0.002059"/><mass value="0.01000"/><inertia ixx="2.6485e-07" ixy="0" ixz="0" iyy="2.6485e-07" iyz="0" izz="2.6485e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.003806" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006356" length="0.007611"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003806" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006356" length="0.007611"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003806"/><mass value="0.01000"/><inertia ixx="2.3173e-07" ixy="0" ixz="0" iyy="2.3173e-07" iyz="0" izz="2.3173e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.003555" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007109"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003555" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007109"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003555"/><mass value="0.00400"/><inertia ixx="8.0862e-08" ixy="0" ixz="0" iyy="8.0862e-08" iyz="0" izz="8.0862e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.046396" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008364" length="0.092792"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.046396" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008364" length="0.092792"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.046396"/><mass value="0.01000"/><inertia ixx="3.4441e-05" ixy="0" ixz="0" iyy="3.4441e-05" iyz="0" izz="3.4441e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.002146 -0.002814 0.000330" rpy="1.444362 0.742172 -0.737275"/><geometry><sphere radius="0.007109"/></geometry></visual>
    <collision><origin xyz="-0.002146 -0.002814 0.000330" rpy="1.444362 0.742172 -0.737275"/><geometry><sphere radius="0.007109"/></geometry></collision>
    <inertial><origin xyz="-0.002146 -0.002814 0.000330"/><mass value="0.00400"/><inertia ixx="8.0862e-08" ixy="0" ixz="0" iyy="8.0862e-08" iyz="0" izz="8.0862e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.045179" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008364" length="0.090358"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.045179" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008364" length="0.090358"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.045179"/><mass value="0.01000"/><inertia ixx="3.2658e-05" ixy="0" ixz="0" iyy="3.2658e-05" iyz="0" izz="3.2658e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.013163 0.021776 0.020703" rpy="2.793600 -0.915768 -0.693218"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.041267 -0.034899 -0.000144" rpy="-2.860818 0.778229 1.246655"/>
    <axis xyz="0.684588 0.579342 0.442383"/>
    <limit lower="0.00000" upper="1.24688" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.458837 0.048573 -0.844495"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.00809" upper="0.02556" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.036030" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.98756" upper="0.04431" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.022811" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.45513" upper="-0.11974" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="1.19723" offset="-0.22279"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.000000 0.000000 0.018997" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.071443 -0.001171 0.081796" rpy="-0.139491 -0.457263 0.171030"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76812" upper="0.18728" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.028983" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93118" upper="-0.01294" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.016283" rpy="0.765719 -0.792609 1.418612"/>
    <axis xyz="-0.106420 0.787379 -0.607215"/>
    <limit lower="-0.60843" upper="0.01054" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.005795 0.003959 0.004118" rpy="-0.880306 -0.652550 -1.436453"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11898" upper="0.62232" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.007611" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.045310 0.004829 0.094044" rpy="-0.135698 -0.397109 0.161879"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.15755" upper="0.17546" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.092792" rpy="-1.453944 0.648275 0.816927"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.018398 0.003721 0.107191" rpy="-0.141600 -0.486479 0.175670"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.18954" upper="0.14577" effort="2" velocity="4"/>
  </joint>
</robot>
