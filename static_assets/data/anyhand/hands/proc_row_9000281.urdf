<?xml version="1.0"?>
<robot name="proc_row_9000281">
  <link name="post">
    <visual><origin xyz="0.055876 -0.000454 -0.006334" rpy="-2.881635 -1.453987 -0.269783"/><geometry><cylinder radius="0.023310" length="0.112472"/></geometry></visual>
    <collision><origin xyz="0.055876 -0.000454 -0.006334" rpy="-2.881635 -1.453987 -0.269783"/><geometry><cylinder radius="0.023310" length="0.112472"/></geometry></collision>
    <inertial><origin xyz="0.055876 -0.000454 -0.006334"/><mass value="0.50000"/><inertia ixx="2.5300e-03" ixy="0" ixz="0" iyy="2.5300e-03" iyz="0" izz="2.5300e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.031044 -0.026201 0.013077" rpy="-1.248309 -0.258022 -2.356868"/><geometry><cylinder radius="0.043366" length="0.085352"/></geometry></visual>
    <collision><origin xyz="0.031044 -0.026201 0.013077" rpy="-1.248309 -0.258022 -2.356868"/><geometry><cylinder radius="0.043366" length="0.085352"/></geometry></collision>
    <inertial><origin xyz="0.031044 -0.026201 0.013077"/><mass value="0.30000"/><inertia ixx="8.7420e-04" ixy="0" ixz="0" iyy="8.7420e-04" iyz="0" izz="8.7420e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.001688 -0.000413 0.003603" rpy="-0.061278 -0.445391 3.043069"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.001688 -0.000413 0.003603" rpy="-0.061278 -0.445391 3.043069"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.001688 -0.000413 0.003603"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.016661 0.013265 0.008719" rpy="1.114940 0.534278 1.998509"/><geometry><cylinder radius="0.007230" length="0.046024"/></geometry></visual>
    <collision><origin xyz="0.016661 0.013265 0.008719" rpy="1.114940 0.534278 1.998509"/><geometry><cylinder radius="0.007230" length="0.046024"/></geometry></collision>
    <inertial><origin xyz="0.016661 0.013265 0.008719"/><mass value="0.01000"/><inertia ixx="8.4730e-06" ixy="0" ixz="0" iyy="8.4730e-06" iyz="0" izz="8.4730e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.011957" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013303 0.013303 0.023913"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011957" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013303 0.013303 0.023913"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011957"/><mass value="0.01000"/><inertia ixx="5.7185e-07" ixy="0" ixz="0" iyy="5.7185e-07" iyz="0" izz="5.7185e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.008569 0.001952 0.004339" rpy="-0.570108 -1.017008 0.421982"/><geometry><cylinder radius="0.006073" length="0.019602"/></geometry></visual>
    <collision><origin xyz="-0.008569 0.001952 0.004339" rpy="-0.570108 -1.017008 0.421982"/><geometry><cylinder radius="0.006073" length="0.019602"/></geometry></collision>
    <inertial><origin xyz="-0.008569 0.001952 0.004339"/><mass value="0.01000"/><inertia ixx="1.5370e-06" ixy="0" ixz="0" iyy="1.5370e-06" iyz="0" izz="1.5370e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006573"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006573"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.6402e-08" ixy="0" ixz="0" iyy="8.6402e-08" iyz="0" izz="8.6402e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.018082" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006573" length="0.036164"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018082" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006573" length="0.036164"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018082"/><mass value="0.01000"/><inertia ixx="5.2315e-06" ixy="0" ixz="0" iyy="5.2315e-06" iyz="0" izz="5.2315e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000802 0.014453 0.004948" rpy="-1.233286 -0.215874 -0.130439"/><geometry><box size="0.012094 0.012094 0.030595"/></geometry></visual>
    <collision><origin xyz="0.000802 0.014453 0.004948" rpy="-1.233286 -0.215874 -0.130439"/><geometry><box size="0.012094 0.012094 0.030595"/></geometry></collision>
    <inertial><origin xyz="0.000802 0.014453 0.004948"/><mass value="0.01000"/><inertia ixx="9.3607e-07" ixy="0" ixz="0" iyy="9.3607e-07" iyz="0" izz="9.3607e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.008808" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011042 0.011042 0.017615"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008808" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011042 0.011042 0.017615"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008808"/><mass value="0.01000"/><inertia ixx="3.1030e-07" ixy="0" ixz="0" iyy="3.1030e-07" iyz="0" izz="3.1030e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006573"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006573"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.6402e-08" ixy="0" ixz="0" iyy="8.6402e-08" iyz="0" izz="8.6402e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.038974" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006573" length="0.077948"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.038974" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006573" length="0.077948"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.038974"/><mass value="0.01000"/><inertia ixx="2.4304e-05" ixy="0" ixz="0" iyy="2.4304e-05" iyz="0" izz="2.4304e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.002378 -0.001217 0.012892" rpy="0.113906 0.170019 -2.073978"/><geometry><box size="0.012094 0.012094 0.026331"/></geometry></visual>
    <collision><origin xyz="-0.002378 -0.001217 0.012892" rpy="0.113906 0.170019 -2.073978"/><geometry><box size="0.012094 0.012094 0.026331"/></geometry></collision>
    <inertial><origin xyz="-0.002378 -0.001217 0.012892"/><mass value="0.01000"/><inertia ixx="6.9332e-07" ixy="0" ixz="0" iyy="6.9332e-07" iyz="0" izz="6.9332e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.001716 -0.001169 -0.001869" rpy="2.320739 0.192179 -0.796630"/><geometry><sphere radius="0.005587"/></geometry></visual>
    <collision><origin xyz="-0.001716 -0.001169 -0.001869" rpy="2.320739 0.192179 -0.796630"/><geometry><sphere radius="0.005587"/></geometry></collision>
    <inertial><origin xyz="-0.001716 -0.001169 -0.001869"/><mass value="0.00400"/><inertia ixx="4.9941e-08" ixy="0" ixz="0" iyy="4.9941e-08" iyz="0" izz="4.9941e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.045371 -0.025226 0.004342" rpy="-1.059703 0.725678 1.592331"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.020912 -0.032862 -0.031923" rpy="2.599696 0.616184 0.471154"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.039571 0.037405 0.048509" rpy="-1.146703 -0.712931 0.297747"/>
    <axis xyz="-0.356984 0.783108 -0.509219"/>
    <limit lower="-0.11828" upper="1.02769" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.033322 0.026529 0.017438" rpy="1.114940 0.534278 1.998509"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.21739" upper="1.29553" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.23295" offset="-0.02156"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.023913" rpy="0.422643 1.063917 0.153019"/>
    <axis xyz="0.479779 0.215398 0.850538"/>
    <limit lower="-0.07180" upper="0.88848" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.75070" offset="0.06700"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.017137 0.003903 0.008679" rpy="-1.870014 0.505652 -0.704202"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.083772 -0.040060 0.027384" rpy="-1.226716 -0.227859 -2.446566"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.38730" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18388" upper="0.86618" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.036164" rpy="1.240949 -0.052427 0.246288"/>
    <axis xyz="0.968492 -0.127050 0.214201"/>
    <limit lower="-0.02023" upper="0.91605" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.001603 0.028906 0.009896" rpy="-1.233286 -0.215874 -0.130439"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05962" upper="0.69989" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.052267 -0.070715 0.040753" rpy="-1.236268 -0.241947 -2.405531"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.49309" upper="0.49309" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.26563" upper="-0.07221" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.077948" rpy="-0.094145 0.181632 2.075116"/>
    <axis xyz="0.475263 0.863421 0.169201"/>
    <limit lower="-1.21447" upper="-0.09660" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="-0.004756 -0.002435 0.025783" rpy="-2.561248 0.865140 -2.585219"/>
  </joint>
</robot>
