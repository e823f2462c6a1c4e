<?xml version="1.0"?>
<robot name="proc_row_9000518">
  <link name="palm">
    <visual><origin xyz="0.002291 -0.007125 -0.051710" rpy="3.033488 -0.094919 -0.406730"/><geometry><box size="0.078609 0.030509 0.104498"/></geometry></visual>
    <collision><origin xyz="0.002291 -0.007125 -0.051710" rpy="3.033488 -0.094919 -0.406730"/><geometry><box size="0.078609 0.030509 0.104498"/></geometry></collision>
    <inertial><origin xyz="0.002291 -0.007125 -0.051710"/><mass value="0.30000"/><inertia ixx="3.2760e-04" ixy="0" ixz="0" iyy="3.2760e-04" iyz="0" izz="3.2760e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014944" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010364" length="0.029888"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014944" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010364" length="0.029888"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014944"/><mass value="0.01000"/><inertia ixx="3.5732e-06" ixy="0" ixz="0" iyy="3.5732e-06" iyz="0" izz="3.5732e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000405 0.013088 -0.005907" rpy="-2.270518 0.878286 -0.605797"/><geometry><box size="0.019069 0.019069 0.028730"/></geometry></visual>
    <collision><origin xyz="0.000405 0.013088 -0.005907" rpy="-2.270518 0.878286 -0.605797"/><geometry><box size="0.019069 0.019069 0.028730"/></geometry></collision>
    <inertial><origin xyz="0.000405 0.013088 -0.005907"/><mass value="0.01000"/><inertia ixx="8.2540e-07" ixy="0" ixz="0" iyy="8.2540e-07" iyz="0" izz="8.2540e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000916 0.009611 0.005549" rpy="-0.431160 0.990236 1.162876"/><geometry><cylinder radius="0.008706" length="0.022271"/></geometry></visual>
    <collision><origin xyz="-0.000916 0.009611 0.005549" rpy="-0.431160 0.990236 1.162876"/><geometry><cylinder radius="0.008706" length="0.022271"/></geometry></collision>
    <inertial><origin xyz="-0.000916 0.009611 0.005549"/><mass value="0.01000"/><inertia ixx="1.9839e-06" ixy="0" ixz="0" iyy="1.9839e-06" iyz="0" izz="1.9839e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009422"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009422"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7754e-07" ixy="0" ixz="0" iyy="1.7754e-07" iyz="0" izz="1.7754e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.008912 0.013763 -0.008715" rpy="2.505677 -0.947939 1.733894"/><geometry><cylinder radius="0.009422" length="0.037138"/></geometry></visual>
    <collision><origin xyz="0.008912 0.013763 -0.008715" rpy="2.505677 -0.947939 1.733894"/><geometry><cylinder radius="0.009422" length="0.037138"/></geometry></collision>
    <inertial><origin xyz="0.008912 0.013763 -0.008715"/><mass value="0.01000"/><inertia ixx="5.5168e-06" ixy="0" ixz="0" iyy="5.5168e-06" iyz="0" izz="5.5168e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.014029 -0.001671 0.000998" rpy="1.343450 -1.252858 1.668550"/><geometry><box size="0.017336 0.017336 0.028327"/></geometry></visual>
    <collision><origin xyz="0.014029 -0.001671 0.000998" rpy="1.343450 -1.252858 1.668550"/><geometry><box size="0.017336 0.017336 0.028327"/></geometry></collision>
    <inertial><origin xyz="0.014029 -0.001671 0.000998"/><mass value="0.01000"/><inertia ixx="8.0240e-07" ixy="0" ixz="0" iyy="8.0240e-07" iyz="0" izz="8.0240e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.010078 0.007314 0.005760" rpy="-0.990216 0.699145 1.342445"/><geometry><cylinder radius="0.007914" length="0.027440"/></geometry></visual>
    <collision><origin xyz="-0.010078 0.007314 0.005760" rpy="-0.990216 0.699145 1.342445"/><geometry><cylinder radius="0.007914" length="0.027440"/></geometry></collision>
    <inertial><origin xyz="-0.010078 0.007314 0.005760"/><mass value="0.01000"/><inertia ixx="3.0119e-06" ixy="0" ixz="0" iyy="3.0119e-06" iyz="0" izz="3.0119e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.002800 -0.006649 0.002546" rpy="-1.182328 -0.498040 2.549968"/><geometry><box size="0.014321 0.014321 0.015301"/></geometry></visual>
    <collision><origin xyz="-0.002800 -0.006649 0.002546" rpy="-1.182328 -0.498040 2.549968"/><geometry><box size="0.014321 0.014321 0.015301"/></geometry></collision>
    <inertial><origin xyz="-0.002800 -0.006649 0.002546"/><mass value="0.01000"/><inertia ixx="2.3411e-07" ixy="0" ixz="0" iyy="2.3411e-07" iyz="0" izz="2.3411e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009422"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009422"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7754e-07" ixy="0" ixz="0" iyy="1.7754e-07" iyz="0" izz="1.7754e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.008229 0.029215 0.023879" rpy="0.899788 0.105421 2.783704"/><geometry><cylinder radius="0.009422" length="0.077238"/></geometry></visual>
    <collision><origin xyz="0.008229 0.029215 0.023879" rpy="0.899788 0.105421 2.783704"/><geometry><cylinder radius="0.009422" length="0.077238"/></geometry></collision>
    <inertial><origin xyz="0.008229 0.029215 0.023879"/><mass value="0.01000"/><inertia ixx="2.3863e-05" ixy="0" ixz="0" iyy="2.3863e-05" iyz="0" izz="2.3863e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009422"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009422"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7754e-07" ixy="0" ixz="0" iyy="1.7754e-07" iyz="0" izz="1.7754e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.008829 -0.002895 0.023342" rpy="-0.237335 0.298095 -1.005797"/><geometry><cylinder radius="0.009422" length="0.050246"/></geometry></visual>
    <collision><origin xyz="0.008829 -0.002895 0.023342" rpy="-0.237335 0.298095 -1.005797"/><geometry><cylinder radius="0.009422" length="0.050246"/></geometry></collision>
    <inertial><origin xyz="0.008829 -0.002895 0.023342"/><mass value="0.01000"/><inertia ixx="1.0099e-05" ixy="0" ixz="0" iyy="1.0099e-05" iyz="0" izz="1.0099e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012885" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008668" length="0.025769"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012885" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008668" length="0.025769"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012885"/><mass value="0.01000"/><inertia ixx="2.6562e-06" ixy="0" ixz="0" iyy="2.6562e-06" iyz="0" izz="2.6562e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012107" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012107"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012107" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012107"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012107"/><mass value="0.01000"/><inertia ixx="5.8634e-07" ixy="0" ixz="0" iyy="5.8634e-07" iyz="0" izz="5.8634e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="2.927969 0.273070 -1.154528"/><geometry><sphere radius="0.009422"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="2.927969 0.273070 -1.154528"/><geometry><sphere radius="0.009422"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7754e-07" ixy="0" ixz="0" iyy="1.7754e-07" iyz="0" izz="1.7754e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.005045 -0.000370 -0.025245" rpy="3.057948 0.179390 2.629165"/><geometry><box size="0.018843 0.018843 0.051494"/></geometry></visual>
    <collision><origin xyz="0.005045 -0.000370 -0.025245" rpy="3.057948 0.179390 2.629165"/><geometry><box size="0.018843 0.018843 0.051494"/></geometry></collision>
    <inertial><origin xyz="0.005045 -0.000370 -0.025245"/><mass value="0.01000"/><inertia ixx="2.6516e-06" ixy="0" ixz="0" iyy="2.6516e-06" iyz="0" izz="2.6516e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.011103 -0.005659 0.003391" rpy="-1.302308 -0.143748 -2.081524"/><geometry><cylinder radius="0.008668" length="0.025830"/></geometry></visual>
    <collision><origin xyz="0.011103 -0.005659 0.003391" rpy="-1.302308 -0.143748 -2.081524"/><geometry><cylinder radius="0.008668" length="0.025830"/></geometry></collision>
    <inertial><origin xyz="0.011103 -0.005659 0.003391"/><mass value="0.01000"/><inertia ixx="2.6688e-06" ixy="0" ixz="0" iyy="2.6688e-06" iyz="0" izz="2.6688e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.006207" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015828 0.015828 0.012415"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006207" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015828 0.015828 0.012415"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006207"/><mass value="0.01000"/><inertia ixx="2.5054e-07" ixy="0" ixz="0" iyy="2.5054e-07" iyz="0" izz="2.5054e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.002210 0.001059 0.005650" rpy="0.408705 0.021950 1.966954"/><geometry><box size="0.014321 0.014321 0.012317"/></geometry></visual>
    <collision><origin xyz="0.002210 0.001059 0.005650" rpy="0.408705 0.021950 1.966954"/><geometry><box size="0.014321 0.014321 0.012317"/></geometry></collision>
    <inertial><origin xyz="0.002210 0.001059 0.005650"/><mass value="0.01000"/><inertia ixx="2.0509e-07" ixy="0" ixz="0" iyy="2.0509e-07" iyz="0" izz="2.0509e-07"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.016328 0.042717 -0.024975" rpy="1.714486 -0.003811 -2.804128"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90906" upper="-0.09335" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.029888" rpy="1.994722 -0.028167 -1.018007"/>
    <axis xyz="0.524855 -0.363557 -0.769645"/>
    <limit lower="0.02076" upper="0.76013" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000809 0.026176 -0.011813" rpy="-0.944904 -0.348421 0.036958"/>
    <axis xyz="0.217587 0.503488 -0.836155"/>
    <limit lower="-0.10890" upper="0.83796" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.015704 -0.005481 -0.117069" rpy="3.032109 -0.184598 -0.396842"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.45530" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.135262 -0.500573 1.678978"/>
    <axis xyz="0.094723 -0.575617 -0.812215"/>
    <limit lower="-0.74475" upper="-0.02309" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.017823 0.027527 -0.017430" rpy="-0.022099 0.565788 1.128396"/>
    <axis xyz="-0.030510 0.311117 0.949882"/>
    <limit lower="-0.19188" upper="0.72373" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.028058 -0.003342 0.001996" rpy="2.464822 0.087106 2.274948"/>
    <axis xyz="0.173264 0.745524 -0.643564"/>
    <limit lower="-0.18957" upper="0.83122" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.020156 0.014629 0.011520" rpy="-1.065091 -0.755550 -0.771453"/>
    <axis xyz="0.729203 -0.489960 -0.477704"/>
    <limit lower="-0.79528" upper="0.05819" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.005600 -0.013298 0.005091" rpy="-1.182328 -0.498040 2.549968"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.001656 -0.004462 -0.116440" rpy="3.033888 -0.040273 -0.412663"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.38292" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.885559 -0.214716 -2.834876"/>
    <axis xyz="0.931439 -0.348353 0.105226"/>
    <limit lower="-1.35818" upper="-0.03365" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.016457 0.058430 0.047758" rpy="0.899788 0.105421 2.783704"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.014634 -0.013331 -0.114643" rpy="3.033931 -0.028868 -0.413896"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.29768" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.123382 -0.359084 0.992415"/>
    <axis xyz="-0.511802 0.807341 0.293700"/>
    <limit lower="-0.69269" upper="0.03058" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.017657 -0.005789 0.046683" rpy="-0.237335 0.298095 -1.005797"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03770" upper="0.83350" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.025769" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72473" upper="0.14236" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.024214" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.028918 -0.019257 -0.113193" rpy="-0.379844 -0.273179 0.804903"/>
    <axis xyz="0.870696 0.447451 -0.204147"/>
    <limit lower="-0.40953" upper="0.40953" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.062902 -0.144488 2.524165"/>
    <axis xyz="0.857571 -0.482427 0.178429"/>
    <limit lower="-0.61522" upper="0.13823" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.010089 -0.000739 -0.050490" rpy="2.141423 0.837786 -0.153306"/>
    <axis xyz="0.483771 0.863391 -0.143254"/>
    <limit lower="-0.72884" upper="0.00111" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.022207 -0.011317 0.006781" rpy="-1.302308 -0.143748 -2.081524"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73469" upper="0.14199" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.012415" rpy="0.185264 -0.367056 -1.996889"/>
    <axis xyz="-0.385784 0.922328 -0.021948"/>
    <limit lower="-0.22763" upper="0.69291" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="-0.93595" offset="-0.04473"/>
  </joint>
</robot>
