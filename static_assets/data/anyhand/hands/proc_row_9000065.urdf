<?xml version="1.0"?>
<robot name="proc_row_9000065">
  <link name="post">
    <visual><origin xyz="0.051749 -0.002627 0.043188" rpy="-0.768955 -0.471410 -2.060325"/><geometry><cylinder radius="0.013151" length="0.134908"/></geometry></visual>
    <collision><origin xyz="0.051749 -0.002627 0.043188" rpy="-0.768955 -0.471410 -2.060325"/><geometry><cylinder radius="0.013151" length="0.134908"/></geometry></collision>
    <inertial><origin xyz="0.051749 -0.002627 0.043188"/><mass value="0.50000"/><inertia ixx="3.6400e-03" ixy="0" ixz="0" iyy="3.6400e-03" iyz="0" izz="3.6400e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.025180 0.000772 -0.031636" rpy="-2.564936 -0.367624 2.044969"/><geometry><cylinder radius="0.030397" length="0.080882"/></geometry></visual>
    <collision><origin xyz="-0.025180 0.000772 -0.031636" rpy="-2.564936 -0.367624 2.044969"/><geometry><cylinder radius="0.030397" length="0.080882"/></geometry></collision>
    <inertial><origin xyz="-0.025180 0.000772 -0.031636"/><mass value="0.30000"/><inertia ixx="7.8503e-04" ixy="0" ixz="0" iyy="7.8503e-04" iyz="0" izz="7.8503e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.034062" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021935 0.021935 0.068123"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.034062" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021935 0.021935 0.068123"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.034062"/><mass value="0.01000"/><inertia ixx="4.6408e-06" ixy="0" ixz="0" iyy="4.6408e-06" iyz="0" izz="4.6408e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.008902" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010090" length="0.017804"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008902" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010090" length="0.017804"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008902"/><mass value="0.01000"/><inertia ixx="1.2680e-06" ixy="0" ixz="0" iyy="1.2680e-06" iyz="0" izz="1.2680e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017704" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009970" length="0.035408"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017704" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009970" length="0.035408"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017704"/><mass value="0.01000"/><inertia ixx="5.0149e-06" ixy="0" ixz="0" iyy="5.0149e-06" iyz="0" izz="5.0149e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.017605" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018345 0.018345 0.035210"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017605" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018345 0.018345 0.035210"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017605"/><mass value="0.01000"/><inertia ixx="1.2397e-06" ixy="0" ixz="0" iyy="1.2397e-06" iyz="0" izz="1.2397e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.014287" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009970" length="0.028574"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014287" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009970" length="0.028574"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014287"/><mass value="0.01000"/><inertia ixx="3.2659e-06" ixy="0" ixz="0" iyy="3.2659e-06" iyz="0" izz="3.2659e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.008344" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009173" length="0.016688"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008344" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009173" length="0.016688"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008344"/><mass value="0.01000"/><inertia ixx="1.1139e-06" ixy="0" ixz="0" iyy="1.1139e-06" iyz="0" izz="1.1139e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005959" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008375" length="0.011918"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005959" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008375" length="0.011918"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005959"/><mass value="0.01000"/><inertia ixx="5.6815e-07" ixy="0" ixz="0" iyy="5.6815e-07" iyz="0" izz="5.6815e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.001235 -0.002058 -0.002972" rpy="-3.116041 0.678856 2.151873"/><geometry><box size="0.015155 0.015155 0.007639"/></geometry></visual>
    <collision><origin xyz="0.001235 -0.002058 -0.002972" rpy="-3.116041 0.678856 2.151873"/><geometry><box size="0.015155 0.015155 0.007639"/></geometry></collision>
    <inertial><origin xyz="0.001235 -0.002058 -0.002972"/><mass value="0.01000"/><inertia ixx="2.2967e-07" ixy="0" ixz="0" iyy="2.2967e-07" iyz="0" izz="2.2967e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.021134 0.005589 0.019125" rpy="-0.851289 0.041356 -1.276038"/><geometry><box size="0.019941 0.019941 0.058091"/></geometry></visual>
    <collision><origin xyz="0.021134 0.005589 0.019125" rpy="-0.851289 0.041356 -1.276038"/><geometry><box size="0.019941 0.019941 0.058091"/></geometry></collision>
    <inertial><origin xyz="0.021134 0.005589 0.019125"/><mass value="0.01000"/><inertia ixx="3.3745e-06" ixy="0" ixz="0" iyy="3.3745e-06" iyz="0" izz="3.3745e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.024180" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018345 0.018345 0.048360"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024180" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018345 0.018345 0.048360"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024180"/><mass value="0.01000"/><inertia ixx="2.3386e-06" ixy="0" ixz="0" iyy="2.3386e-06" iyz="0" izz="2.3386e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.020388" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009970" length="0.040776"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020388" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009970" length="0.040776"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020388"/><mass value="0.01000"/><inertia ixx="6.6508e-06" ixy="0" ixz="0" iyy="6.6508e-06" iyz="0" izz="6.6508e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.012572 -0.008209 0.009067" rpy="0.734277 -0.800482 -0.320614"/><geometry><box size="0.018345 0.018345 0.035081"/></geometry></visual>
    <collision><origin xyz="-0.012572 -0.008209 0.009067" rpy="0.734277 -0.800482 -0.320614"/><geometry><box size="0.018345 0.018345 0.035081"/></geometry></collision>
    <inertial><origin xyz="-0.012572 -0.008209 0.009067"/><mass value="0.01000"/><inertia ixx="1.2306e-06" ixy="0" ixz="0" iyy="1.2306e-06" iyz="0" izz="1.2306e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.005611" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008375"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005611" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008375"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005611"/><mass value="0.01000"/><inertia ixx="2.8056e-07" ixy="0" ixz="0" iyy="2.8056e-07" iyz="0" izz="2.8056e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.013068 -0.013701 -0.035775" rpy="2.285686 0.159714 -0.075488"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.037593 -0.048128 0.000732" rpy="1.270263 0.611153 -0.525867"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.068123" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.017804" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.051896 -0.006910 -0.077558" rpy="-2.558610 -0.391826 2.027905"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.035408" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.035210" rpy="1.486493 -0.911729 -1.458353"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.055392 -0.000740 -0.074625" rpy="-2.583091 -0.283290 2.101684"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72922" upper="-0.08963" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.028574" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79351" upper="0.06348" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.016688" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74732" upper="0.06240" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.011918" rpy="-2.535997 -0.329112 2.039189"/>
    <axis xyz="0.427223 -0.650552 0.627903"/>
    <limit lower="-0.77166" upper="0.08121" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.002469 -0.004115 -0.005944" rpy="-3.116041 0.678856 2.151873"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.058833 0.005475 -0.071734" rpy="-1.756644 0.822091 1.836051"/>
    <axis xyz="-0.290261 0.956054 0.041344"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.042267 0.011178 0.038250" rpy="-0.851289 0.041356 -1.276038"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.048360" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.064106 0.010136 -0.067423" rpy="-2.584381 -0.276093 2.106357"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83093" upper="0.18024" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.040776" rpy="-0.735781 0.799162 -0.324680"/>
    <axis xyz="0.660875 -0.219458 0.717692"/>
    <limit lower="-0.01562" upper="1.02862" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.025145 -0.016418 0.018134" rpy="0.734277 -0.800482 -0.320614"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.97814" upper="0.18824" effort="2" velocity="4"/>
  </joint>
</robot>
