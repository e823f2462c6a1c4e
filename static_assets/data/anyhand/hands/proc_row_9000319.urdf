<?xml version="1.0"?>
<robot name="proc_row_9000319">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.044643" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.095307 0.016243 0.089287"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.044643" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.095307 0.016243 0.089287"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.044643"/><mass value="0.30000"/><inertia ixx="2.7250e-04" ixy="0" ixz="0" iyy="2.7250e-04" iyz="0" izz="2.7250e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007790"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007790"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2137e-07" ixy="0" ixz="0" iyy="1.2137e-07" iyz="0" izz="1.2137e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.027227" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007790" length="0.054454"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.027227" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007790" length="0.054454"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.027227"/><mass value="0.01000"/><inertia ixx="1.1861e-05" ixy="0" ixz="0" iyy="1.1861e-05" iyz="0" izz="1.1861e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000857 0.000115 -0.003306" rpy="-2.900692 0.086890 -1.776552"/><geometry><cylinder radius="0.007167" length="0.006835"/></geometry></visual>
    <collision><origin xyz="0.000857 0.000115 -0.003306" rpy="-2.900692 0.086890 -1.776552"/><geometry><cylinder radius="0.007167" length="0.006835"/></geometry></collision>
    <inertial><origin xyz="0.000857 0.000115 -0.003306"/><mass value="0.01000"/><inertia ixx="2.0546e-07" ixy="0" ixz="0" iyy="2.0546e-07" iyz="0" izz="2.0546e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.002075" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006544" length="0.004149"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002075" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006544" length="0.004149"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002075"/><mass value="0.01000"/><inertia ixx="1.7128e-07" ixy="0" ixz="0" iyy="1.7128e-07" iyz="0" izz="1.7128e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.864313 -0.343343 0.602753"/><geometry><sphere radius="0.007082"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.864313 -0.343343 0.602753"/><geometry><sphere radius="0.007082"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0031e-07" ixy="0" ixz="0" iyy="1.0031e-07" iyz="0" izz="1.0031e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.024224" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014164 0.014164 0.048447"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024224" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014164 0.014164 0.048447"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024224"/><mass value="0.01000"/><inertia ixx="2.3472e-06" ixy="0" ixz="0" iyy="2.3472e-06" iyz="0" izz="2.3472e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.001263 -0.005022 0.006762" rpy="-0.614109 -0.239675 2.570532"/><geometry><box size="0.013031 0.013031 0.017034"/></geometry></visual>
    <collision><origin xyz="-0.001263 -0.005022 0.006762" rpy="-0.614109 -0.239675 2.570532"/><geometry><box size="0.013031 0.013031 0.017034"/></geometry></collision>
    <inertial><origin xyz="-0.001263 -0.005022 0.006762"/><mass value="0.01000"/><inertia ixx="2.9015e-07" ixy="0" ixz="0" iyy="2.9015e-07" iyz="0" izz="2.9015e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.008055" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005949" length="0.016110"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008055" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005949" length="0.016110"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008055"/><mass value="0.01000"/><inertia ixx="1.0382e-06" ixy="0" ixz="0" iyy="1.0382e-06" iyz="0" izz="1.0382e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.005368" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005382"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005368" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005382"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005368"/><mass value="0.01000"/><inertia ixx="1.1588e-07" ixy="0" ixz="0" iyy="1.1588e-07" iyz="0" izz="1.1588e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007082"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007082"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0031e-07" ixy="0" ixz="0" iyy="1.0031e-07" iyz="0" izz="1.0031e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.020458 -0.002420 -0.001454" rpy="1.641267 0.025339 1.454853"/><geometry><cylinder radius="0.007082" length="0.041303"/></geometry></visual>
    <collision><origin xyz="0.020458 -0.002420 -0.001454" rpy="1.641267 0.025339 1.454853"/><geometry><cylinder radius="0.007082" length="0.041303"/></geometry></collision>
    <inertial><origin xyz="0.020458 -0.002420 -0.001454"/><mass value="0.01000"/><inertia ixx="6.8238e-06" ixy="0" ixz="0" iyy="6.8238e-06" iyz="0" izz="6.8238e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.010753 -0.007127 -0.007596" rpy="-2.207201 -0.547654 -1.788823"/><geometry><box size="0.013031 0.013031 0.029941"/></geometry></visual>
    <collision><origin xyz="0.010753 -0.007127 -0.007596" rpy="-2.207201 -0.547654 -1.788823"/><geometry><box size="0.013031 0.013031 0.029941"/></geometry></collision>
    <inertial><origin xyz="0.010753 -0.007127 -0.007596"/><mass value="0.01000"/><inertia ixx="8.9649e-07" ixy="0" ixz="0" iyy="8.9649e-07" iyz="0" izz="8.9649e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.008963" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011898 0.011898 0.017926"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008963" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011898 0.011898 0.017926"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008963"/><mass value="0.01000"/><inertia ixx="3.2132e-07" ixy="0" ixz="0" iyy="3.2132e-07" iyz="0" izz="3.2132e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.002772" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005382"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002772" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.005382"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002772"/><mass value="0.01000"/><inertia ixx="1.1588e-07" ixy="0" ixz="0" iyy="1.1588e-07" iyz="0" izz="1.1588e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.042672 0.011814 0.029226" rpy="-0.355241 1.293470 -0.297812"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.045081 -0.021246 0.032619" rpy="-1.570796 -0.000000 1.910753"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-1.26502" upper="1.26502" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85379" upper="-0.07852" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.054454" rpy="3.106717 -0.253469 -1.782631"/>
    <axis xyz="0.203536 0.975214 0.086781"/>
    <limit lower="-1.18882" upper="0.17386" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.001714 0.000231 -0.006612" rpy="-2.900692 0.086890 -1.776552"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17437" upper="1.19581" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.032914 0.001034 0.098369" rpy="1.834979 0.400123 0.485109"/>
    <axis xyz="-0.429473 0.055654 0.901363"/>
    <limit lower="-0.20112" upper="0.20112" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.864313 -0.343343 0.602753"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84365" upper="0.17131" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.048447" rpy="-0.638829 0.148787 -2.543497"/>
    <axis xyz="-0.817279 0.525074 0.237387"/>
    <limit lower="0.05411" upper="0.76694" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.002525 -0.010044 0.013524" rpy="-0.614109 -0.239675 2.570532"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10684" upper="0.91291" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.016110" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84872" upper="0.09762" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.010736" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.032914 -0.002686 0.098369" rpy="0.000000 0.056267 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.43195" upper="0.43195" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.111769 -1.433681 0.562222"/>
    <axis xyz="0.115647 0.992967 -0.025336"/>
    <limit lower="-0.04329" upper="0.60320" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.040916 -0.004839 -0.002907" rpy="-2.814209 0.796361 -0.410236"/>
    <axis xyz="0.184669 0.833537 -0.520686"/>
    <limit lower="-0.65899" upper="0.11998" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.021506 -0.014255 -0.015192" rpy="-2.207201 -0.547654 -1.788823"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08450" upper="0.80551" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.017926" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81572" upper="0.01406" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.005544" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
