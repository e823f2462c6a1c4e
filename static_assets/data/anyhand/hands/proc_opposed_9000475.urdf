<?xml version="1.0"?>
<robot name="proc_opposed_9000475">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020547" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.075895 0.088731 0.041095"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020547" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.075895 0.088731 0.041095"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020547"/><mass value="0.30000"/><inertia ixx="2.3620e-04" ixy="0" ixz="0" iyy="2.3620e-04" iyz="0" izz="2.3620e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.001146 -0.011304 0.006237" rpy="0.067741 1.067513 -1.594550"/><geometry><cylinder radius="0.010646" length="0.025922"/></geometry></visual>
    <collision><origin xyz="-0.001146 -0.011304 0.006237" rpy="0.067741 1.067513 -1.594550"/><geometry><cylinder radius="0.010646" length="0.025922"/></geometry></collision>
    <inertial><origin xyz="-0.001146 -0.011304 0.006237"/><mass value="0.01000"/><inertia ixx="2.6878e-06" ixy="0" ixz="0" iyy="2.6878e-06" iyz="0" izz="2.6878e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.008544" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009794" length="0.017088"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008544" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009794" length="0.017088"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008544"/><mass value="0.01000"/><inertia ixx="1.1680e-06" ixy="0" ixz="0" iyy="1.1680e-06" iyz="0" izz="1.1680e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008453" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017885 0.017885 0.016906"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008453" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017885 0.017885 0.016906"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008453"/><mass value="0.01000"/><inertia ixx="3.1989e-07" ixy="0" ixz="0" iyy="3.1989e-07" iyz="0" izz="3.1989e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.007544" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016182 0.016182 0.015088"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007544" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016182 0.016182 0.015088"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007544"/><mass value="0.01000"/><inertia ixx="2.6186e-07" ixy="0" ixz="0" iyy="2.6186e-07" iyz="0" izz="2.6186e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.018942" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021292 0.021292 0.037885"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018942" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021292 0.021292 0.037885"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018942"/><mass value="0.01000"/><inertia ixx="1.4352e-06" ixy="0" ixz="0" iyy="1.4352e-06" iyz="0" izz="1.4352e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000914 0.009624 0.007832" rpy="0.185409 0.875720 1.905044"/><geometry><box size="0.019589 0.019589 0.024884"/></geometry></visual>
    <collision><origin xyz="-0.000914 0.009624 0.007832" rpy="0.185409 0.875720 1.905044"/><geometry><box size="0.019589 0.019589 0.024884"/></geometry></collision>
    <inertial><origin xyz="-0.000914 0.009624 0.007832"/><mass value="0.01000"/><inertia ixx="6.1922e-07" ixy="0" ixz="0" iyy="6.1922e-07" iyz="0" izz="6.1922e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.009741 0.001337 0.003971" rpy="-1.153862 0.390728 1.601489"/><geometry><box size="0.017885 0.017885 0.021208"/></geometry></visual>
    <collision><origin xyz="-0.009741 0.001337 0.003971" rpy="-1.153862 0.390728 1.601489"/><geometry><box size="0.017885 0.017885 0.021208"/></geometry></collision>
    <inertial><origin xyz="-0.009741 0.001337 0.003971"/><mass value="0.01000"/><inertia ixx="4.4978e-07" ixy="0" ixz="0" iyy="4.4978e-07" iyz="0" izz="4.4978e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.008280" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008091" length="0.016560"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008280" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008091" length="0.016560"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008280"/><mass value="0.01000"/><inertia ixx="1.0970e-06" ixy="0" ixz="0" iyy="1.0970e-06" iyz="0" izz="1.0970e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.019873" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010646" length="0.039746"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019873" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010646" length="0.039746"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019873"/><mass value="0.01000"/><inertia ixx="6.3189e-06" ixy="0" ixz="0" iyy="6.3189e-06" iyz="0" izz="6.3189e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.017148" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009794" length="0.034295"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017148" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009794" length="0.034295"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017148"/><mass value="0.01000"/><inertia ixx="4.7047e-06" ixy="0" ixz="0" iyy="4.7047e-06" iyz="0" izz="4.7047e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.021192 -0.022388 -0.031645" rpy="-2.919293 0.746054 2.650225"/><geometry><cylinder radius="0.010646" length="0.088357"/></geometry></visual>
    <collision><origin xyz="0.021192 -0.022388 -0.031645" rpy="-2.919293 0.746054 2.650225"/><geometry><cylinder radius="0.010646" length="0.088357"/></geometry></collision>
    <inertial><origin xyz="0.021192 -0.022388 -0.031645"/><mass value="0.01000"/><inertia ixx="3.1228e-05" ixy="0" ixz="0" iyy="3.1228e-05" iyz="0" izz="3.1228e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.046946" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010646" length="0.093892"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.046946" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010646" length="0.093892"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.046946"/><mass value="0.01000"/><inertia ixx="3.5263e-05" ixy="0" ixz="0" iyy="3.5263e-05" iyz="0" izz="3.5263e-05"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.023301 0.029719 0.053741" rpy="-1.063794 0.323288 1.582878"/>
    <axis xyz="0.011455 0.482168 0.876004"/>
    <limit lower="-0.66206" upper="0.46156" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.002292 -0.022608 0.012474" rpy="0.067741 1.067513 -1.594550"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04241" upper="0.64241" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.017088" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13463" upper="0.69961" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.016906" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14874" upper="0.71419" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.015088" rpy="1.201017 -0.670541 -1.672760"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.029719 0.053741" rpy="-0.153299 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.46340" upper="0.76031" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.037885" rpy="0.887730 0.073552 -1.783059"/>
    <axis xyz="-0.210103 0.605000 -0.768005"/>
    <limit lower="-0.13095" upper="0.63431" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.001829 0.019249 0.015664" rpy="-1.003930 0.647241 -0.959788"/>
    <axis xyz="0.028375 -0.924197 0.380861"/>
    <limit lower="-0.59632" upper="0.10075" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.019482 0.002674 0.007941" rpy="-1.153862 0.390728 1.601489"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78595" upper="0.05827" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.023301 0.029719 0.053741" rpy="-0.033490 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.48620" upper="1.10579" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.039746" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.16340" upper="-0.05064" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.034295" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.023301 -0.029719 0.053741" rpy="-2.456534 -0.441953 -0.772292"/>
    <axis xyz="0.647488 -0.346501 0.678746"/>
    <limit lower="-1.03527" upper="0.18076" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.042384 -0.044776 -0.063290" rpy="-2.919293 0.746054 2.650225"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.023301 -0.029719 0.053741" rpy="-0.104643 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.50964" upper="0.31669" effort="2" velocity="4"/>
  </joint>
</robot>
