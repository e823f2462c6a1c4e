<?xml version="1.0"?>
<robot name="proc_row_9000011">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.051266" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070387 0.015365 0.102532"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051266" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070387 0.015365 0.102532"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051266"/><mass value="0.30000"/><inertia ixx="3.1539e-04" ixy="0" ixz="0" iyy="3.1539e-04" iyz="0" izz="3.1539e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.002458 0.001099 -0.006462" rpy="2.796434 0.195501 -1.495903"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.002458 0.001099 -0.006462" rpy="2.796434 0.195501 -1.495903"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.002458 0.001099 -0.006462"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="1.610479 -0.935993 -2.230701"/><geometry><sphere radius="0.010087"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="1.610479 -0.935993 -2.230701"/><geometry><sphere radius="0.010087"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0348e-07" ixy="0" ixz="0" iyy="2.0348e-07" iyz="0" izz="2.0348e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.022175" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020173 0.020173 0.044351"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022175" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020173 0.020173 0.044351"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022175"/><mass value="0.01000"/><inertia ixx="1.9670e-06" ixy="0" ixz="0" iyy="1.9670e-06" iyz="0" izz="1.9670e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.018184" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018559 0.018559 0.036368"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018184" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018559 0.018559 0.036368"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018184"/><mass value="0.01000"/><inertia ixx="1.3226e-06" ixy="0" ixz="0" iyy="1.3226e-06" iyz="0" izz="1.3226e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.562825 -0.265064 0.722965"/><geometry><sphere radius="0.009170"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.562825 -0.265064 0.722965"/><geometry><sphere radius="0.009170"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6816e-07" ixy="0" ixz="0" iyy="1.6816e-07" iyz="0" izz="1.6816e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.016080 -0.001928 0.015285" rpy="0.578586 -0.609709 2.171249"/><geometry><cylinder radius="0.009170" length="0.044538"/></geometry></visual>
    <collision><origin xyz="0.016080 -0.001928 0.015285" rpy="0.578586 -0.609709 2.171249"/><geometry><cylinder radius="0.009170" length="0.044538"/></geometry></collision>
    <inertial><origin xyz="0.016080 -0.001928 0.015285"/><mass value="0.01000"/><inertia ixx="7.9344e-06" ixy="0" ixz="0" iyy="7.9344e-06" iyz="0" izz="7.9344e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010378" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016872 0.016872 0.020756"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010378" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016872 0.016872 0.020756"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010378"/><mass value="0.01000"/><inertia ixx="4.3082e-07" ixy="0" ixz="0" iyy="4.3082e-07" iyz="0" izz="4.3082e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009170"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009170"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6816e-07" ixy="0" ixz="0" iyy="1.6816e-07" iyz="0" izz="1.6816e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.004156 0.020416 0.005095" rpy="1.296192 -0.503214 3.075791"/><geometry><box size="0.018339 0.018339 0.042897"/></geometry></visual>
    <collision><origin xyz="0.004156 0.020416 0.005095" rpy="1.296192 -0.503214 3.075791"/><geometry><box size="0.018339 0.018339 0.042897"/></geometry></collision>
    <inertial><origin xyz="0.004156 0.020416 0.005095"/><mass value="0.01000"/><inertia ixx="1.8402e-06" ixy="0" ixz="0" iyy="1.8402e-06" iyz="0" izz="1.8402e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.002190 0.000889 -0.015346" rpy="-3.039695 0.114088 -2.024357"/><geometry><sphere radius="0.015527"/></geometry></visual>
    <collision><origin xyz="0.002190 0.000889 -0.015346" rpy="-3.039695 0.114088 -2.024357"/><geometry><sphere radius="0.015527"/></geometry></collision>
    <inertial><origin xyz="0.002190 0.000889 -0.015346"/><mass value="0.01000"/><inertia ixx="9.6434e-07" ixy="0" ixz="0" iyy="9.6434e-07" iyz="0" izz="9.6434e-07"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.070479 0.070640 0.031261" rpy="2.365486 0.361354 -3.095864"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.007683 0.030760" rpy="2.752822 -1.203958 -1.364699"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="0.007561 0.025103 0.037497" rpy="1.912356 0.183625 -2.024610"/>
    <axis xyz="-0.461883 -0.659959 -0.592552"/>
    <limit lower="-1.21726" upper="1.21726" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.610479 -0.935993 -2.230701"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02248" upper="0.96329" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.044351" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16842" upper="1.28433" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.079982 0.028871 -0.013127" rpy="0.260053 0.727334 -2.157588"/>
    <axis xyz="0.661309 -0.532919 -0.527890"/>
    <limit lower="0.00000" upper="0.23376" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.362399 0.448314 2.707507"/>
    <axis xyz="0.463209 -0.676413 -0.572629"/>
    <limit lower="-1.29181" upper="0.09174" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.032159 -0.003857 0.030570" rpy="0.578586 -0.609709 2.171249"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.17978" upper="0.01004" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.78770" offset="-0.11222"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.020756" rpy="1.149084 -0.838901 -0.201446"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.081230 -0.009165 -0.025195" rpy="-1.925947 0.176089 -1.549974"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.27752" upper="0.27752" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.326225 -0.195009 2.670405"/>
    <axis xyz="0.874141 -0.057603 -0.482244"/>
    <limit lower="-1.05517" upper="0.13933" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.008312 0.040832 0.010190" rpy="-3.033345 1.184128 1.539265"/>
    <axis xyz="-0.435321 -0.893049 -0.113841"/>
    <limit lower="-0.09362" upper="1.25676" effort="2" velocity="4"/>
  </joint>
</robot>
