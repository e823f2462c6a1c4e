<?xml version="1.0"?>
<robot name="proc_row_9000256">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.041472" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.036839" length="0.082944"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041472" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.036839" length="0.082944"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041472"/><mass value="0.30000"/><inertia ixx="8.2556e-04" ixy="0" ixz="0" iyy="8.2556e-04" iyz="0" izz="8.2556e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.009920 0.008989 -0.011464" rpy="2.287450 0.140047 2.428008"/><geometry><box size="0.020538 0.020538 0.035250"/></geometry></visual>
    <collision><origin xyz="0.009920 0.008989 -0.011464" rpy="2.287450 0.140047 2.428008"/><geometry><box size="0.020538 0.020538 0.035250"/></geometry></collision>
    <inertial><origin xyz="0.009920 0.008989 -0.011464"/><mass value="0.01000"/><inertia ixx="1.2426e-06" ixy="0" ixz="0" iyy="1.2426e-06" iyz="0" izz="1.2426e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.017571" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009448" length="0.035142"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017571" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009448" length="0.035142"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017571"/><mass value="0.01000"/><inertia ixx="4.9397e-06" ixy="0" ixz="0" iyy="4.9397e-06" iyz="0" izz="4.9397e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.005944" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008626"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005944" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008626"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005944"/><mass value="0.01000"/><inertia ixx="2.9764e-07" ixy="0" ixz="0" iyy="2.9764e-07" iyz="0" izz="2.9764e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019542" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018671 0.018671 0.039084"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019542" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018671 0.018671 0.039084"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019542"/><mass value="0.01000"/><inertia ixx="1.5276e-06" ixy="0" ixz="0" iyy="1.5276e-06" iyz="0" izz="1.5276e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.001149 0.010075 -0.000997" rpy="-1.767429 -1.046230 0.057230"/><geometry><cylinder radius="0.008589" length="0.020378"/></geometry></visual>
    <collision><origin xyz="0.001149 0.010075 -0.000997" rpy="-1.767429 -1.046230 0.057230"/><geometry><cylinder radius="0.008589" length="0.020378"/></geometry></collision>
    <inertial><origin xyz="0.001149 0.010075 -0.000997"/><mass value="0.01000"/><inertia ixx="1.6611e-06" ixy="0" ixz="0" iyy="1.6611e-06" iyz="0" izz="1.6611e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.005571" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015684 0.015684 0.011142"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005571" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015684 0.015684 0.011142"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005571"/><mass value="0.01000"/><inertia ixx="2.4599e-07" ixy="0" ixz="0" iyy="2.4599e-07" iyz="0" izz="2.4599e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.037388" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009336" length="0.074775"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037388" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009336" length="0.074775"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037388"/><mass value="0.01000"/><inertia ixx="2.2365e-05" ixy="0" ixz="0" iyy="2.2365e-05" iyz="0" izz="2.2365e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.008688 -0.005491 -0.000389" rpy="1.611599 0.386687 -0.991758"/><geometry><sphere radius="0.010286"/></geometry></visual>
    <collision><origin xyz="-0.008688 -0.005491 -0.000389" rpy="1.611599 0.386687 -0.991758"/><geometry><sphere radius="0.010286"/></geometry></collision>
    <inertial><origin xyz="-0.008688 -0.005491 -0.000389"/><mass value="0.01000"/><inertia ixx="4.2317e-07" ixy="0" ixz="0" iyy="4.2317e-07" iyz="0" izz="4.2317e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000257 -0.014035 -0.003567" rpy="1.854385 -0.494545 -0.155742"/><geometry><box size="0.018671 0.018671 0.028966"/></geometry></visual>
    <collision><origin xyz="-0.000257 -0.014035 -0.003567" rpy="1.854385 -0.494545 -0.155742"/><geometry><box size="0.018671 0.018671 0.028966"/></geometry></collision>
    <inertial><origin xyz="-0.000257 -0.014035 -0.003567"/><mass value="0.01000"/><inertia ixx="8.3903e-07" ixy="0" ixz="0" iyy="8.3903e-07" iyz="0" izz="8.3903e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.010418 0.008354 -0.004578" rpy="-1.965441 0.567190 -1.115076"/><geometry><cylinder radius="0.008589" length="0.028234"/></geometry></visual>
    <collision><origin xyz="0.010418 0.008354 -0.004578" rpy="-1.965441 0.567190 -1.115076"/><geometry><cylinder radius="0.008589" length="0.028234"/></geometry></collision>
    <inertial><origin xyz="0.010418 0.008354 -0.004578"/><mass value="0.01000"/><inertia ixx="3.1886e-06" ixy="0" ixz="0" iyy="3.1886e-06" iyz="0" izz="3.1886e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011668" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007842" length="0.023335"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011668" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007842" length="0.023335"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011668"/><mass value="0.01000"/><inertia ixx="2.1782e-06" ixy="0" ixz="0" iyy="2.1782e-06" iyz="0" izz="2.1782e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.001237 0.000699 0.000450" rpy="1.261714 -0.111316 2.120457"/><geometry><cylinder radius="0.007095" length="0.002980"/></geometry></visual>
    <collision><origin xyz="0.001237 0.000699 0.000450" rpy="1.261714 -0.111316 2.120457"/><geometry><cylinder radius="0.007095" length="0.002980"/></geometry></collision>
    <inertial><origin xyz="0.001237 0.000699 0.000450"/><mass value="0.01000"/><inertia ixx="2.0136e-07" ixy="0" ixz="0" iyy="2.0136e-07" iyz="0" izz="2.0136e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.033602 0.029917 0.025523" rpy="-0.952966 -0.551337 0.486989"/><geometry><box size="0.018671 0.018671 0.103452"/></geometry></visual>
    <collision><origin xyz="-0.033602 0.029917 0.025523" rpy="-0.952966 -0.551337 0.486989"/><geometry><box size="0.018671 0.018671 0.103452"/></geometry></collision>
    <inertial><origin xyz="-0.033602 0.029917 0.025523"/><mass value="0.01000"/><inertia ixx="1.0702e-05" ixy="0" ixz="0" iyy="1.0702e-05" iyz="0" izz="1.0702e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.033661 -0.053819 0.027967" rpy="-2.493372 0.357974 -1.725052"/>
    <axis xyz="-0.748619 0.648140 -0.139589"/>
    <limit lower="-0.07350" upper="1.11961" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.019841 0.017978 -0.022928" rpy="2.287450 0.140047 2.428008"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11560" upper="1.12385" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.035142" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09690" upper="1.07970" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.011887" rpy="0.442702 -0.196857 -2.830920"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.016453 -0.002728 0.094279" rpy="0.000000 0.023155 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86227" upper="0.01272" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.039084" rpy="1.669432 -0.112966 1.043469"/>
    <axis xyz="0.500018 0.028647 0.865541"/>
    <limit lower="-0.08545" upper="0.68328" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.002297 0.020150 -0.001994" rpy="-1.767429 -1.046230 0.057230"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91537" upper="-0.13714" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-0.88227" offset="-0.26253"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.005484 -0.001351 0.094279" rpy="0.000000 0.116546 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06539" upper="1.21157" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.074775" rpy="-1.641442 1.006025 0.327274"/>
    <axis xyz="0.506814 -0.775189 -0.377122"/>
    <limit lower="0.26169" upper="1.19386" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.65168" offset="0.35430"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.017377 -0.010983 -0.000777" rpy="1.611599 0.386687 -0.991758"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.005484 -0.004661 0.094279" rpy="-1.801532 -0.014243 -0.516235"/>
    <axis xyz="-0.869532 0.136528 -0.474631"/>
    <limit lower="-0.62607" upper="0.06512" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000513 -0.028069 -0.007134" rpy="-2.826161 0.502669 -0.835517"/>
    <axis xyz="0.371194 -0.757339 -0.537264"/>
    <limit lower="0.02249" upper="1.00909" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.020837 0.016708 -0.009156" rpy="-1.965441 0.567190 -1.115076"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63785" upper="0.00333" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 0.000000 0.023335" rpy="0.998084 -0.979013 -2.767024"/>
    <axis xyz="-0.519164 0.847424 0.111086"/>
    <limit lower="0.27900" upper="0.78916" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-0.63970" offset="0.33113"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.002473 0.001397 0.000901" rpy="1.261714 -0.111316 2.120457"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.016453 -0.004529 0.094279" rpy="0.880941 0.789230 0.151449"/>
    <axis xyz="0.752797 0.398626 0.523826"/>
    <limit lower="-0.10410" upper="1.26542" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="-0.067204 0.059834 0.051047" rpy="-0.952966 -0.551337 0.486989"/>
  </joint>
</robot>
