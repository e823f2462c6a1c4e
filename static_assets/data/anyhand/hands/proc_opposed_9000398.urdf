<?xml version="1.0"?>
<robot name="proc_opposed_9000398">
  <link name="post">
    <visual><origin xyz="-0.017644 -0.019020 0.066055" rpy="-0.224737 -0.301835 1.478448"/><geometry><cylinder radius="0.012915" length="0.141935"/></geometry></visual>
    <collision><origin xyz="-0.017644 -0.019020 0.066055" rpy="-0.224737 -0.301835 1.478448"/><geometry><cylinder radius="0.012915" length="0.141935"/></geometry></collision>
    <inertial><origin xyz="-0.017644 -0.019020 0.066055"/><mass value="0.50000"/><inertia ixx="4.0291e-03" ixy="0" ixz="0" iyy="4.0291e-03" iyz="0" izz="4.0291e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.021629" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.079088 0.096249 0.043259"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021629" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.079088 0.096249 0.043259"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021629"/><mass value="0.30000"/><inertia ixx="2.7791e-04" ixy="0" ixz="0" iyy="2.7791e-04" iyz="0" izz="2.7791e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.008319 -0.004504 0.013574" rpy="0.419473 0.454946 0.296576"/><geometry><cylinder radius="0.007569" length="0.033091"/></geometry></visual>
    <collision><origin xyz="0.008319 -0.004504 0.013574" rpy="0.419473 0.454946 0.296576"/><geometry><cylinder radius="0.007569" length="0.033091"/></geometry></collision>
    <inertial><origin xyz="0.008319 -0.004504 0.013574"/><mass value="0.01000"/><inertia ixx="4.3799e-06" ixy="0" ixz="0" iyy="4.3799e-06" iyz="0" izz="4.3799e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.009298 -0.002213 0.008071" rpy="-0.743160 0.502830 -1.321447"/><geometry><box size="0.013927 0.013927 0.025019"/></geometry></visual>
    <collision><origin xyz="0.009298 -0.002213 0.008071" rpy="-0.743160 0.502830 -1.321447"/><geometry><box size="0.013927 0.013927 0.025019"/></geometry></collision>
    <inertial><origin xyz="0.009298 -0.002213 0.008071"/><mass value="0.01000"/><inertia ixx="6.2596e-07" ixy="0" ixz="0" iyy="6.2596e-07" iyz="0" izz="6.2596e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.008126 -0.001921 -0.001482" rpy="1.924424 -1.041842 1.030102"/><geometry><cylinder radius="0.006358" length="0.016961"/></geometry></visual>
    <collision><origin xyz="0.008126 -0.001921 -0.001482" rpy="1.924424 -1.041842 1.030102"/><geometry><cylinder radius="0.006358" length="0.016961"/></geometry></collision>
    <inertial><origin xyz="0.008126 -0.001921 -0.001482"/><mass value="0.01000"/><inertia ixx="1.1507e-06" ixy="0" ixz="0" iyy="1.1507e-06" iyz="0" izz="1.1507e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.003100 -0.000688 0.000514" rpy="-1.392782 0.447611 -1.711327"/><geometry><sphere radius="0.006434"/></geometry></visual>
    <collision><origin xyz="0.003100 -0.000688 0.000514" rpy="-1.392782 0.447611 -1.711327"/><geometry><sphere radius="0.006434"/></geometry></collision>
    <inertial><origin xyz="0.003100 -0.000688 0.000514"/><mass value="0.00400"/><inertia ixx="6.6231e-08" ixy="0" ixz="0" iyy="6.6231e-08" iyz="0" izz="6.6231e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.026529 -0.041929 -0.006262" rpy="-1.907961 -1.182627 -2.263707"/><geometry><cylinder radius="0.007569" length="0.100022"/></geometry></visual>
    <collision><origin xyz="0.026529 -0.041929 -0.006262" rpy="-1.907961 -1.182627 -2.263707"/><geometry><cylinder radius="0.007569" length="0.100022"/></geometry></collision>
    <inertial><origin xyz="0.026529 -0.041929 -0.006262"/><mass value="0.01000"/><inertia ixx="4.0017e-05" ixy="0" ixz="0" iyy="4.0017e-05" iyz="0" izz="4.0017e-05"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.024419" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015138 0.015138 0.048839"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024419" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015138 0.015138 0.048839"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024419"/><mass value="0.01000"/><inertia ixx="2.3852e-06" ixy="0" ixz="0" iyy="2.3852e-06" iyz="0" izz="2.3852e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.015146" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006964" length="0.030292"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015146" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006964" length="0.030292"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015146"/><mass value="0.01000"/><inertia ixx="3.6704e-06" ixy="0" ixz="0" iyy="3.6704e-06" iyz="0" izz="3.6704e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.013342" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012716 0.012716 0.026685"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013342" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012716 0.012716 0.026685"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013342"/><mass value="0.01000"/><inertia ixx="7.1209e-07" ixy="0" ixz="0" iyy="7.1209e-07" iyz="0" izz="7.1209e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.003217" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006434"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003217" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006434"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003217"/><mass value="0.00400"/><inertia ixx="6.6231e-08" ixy="0" ixz="0" iyy="6.6231e-08" iyz="0" izz="6.6231e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.010894" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007569" length="0.021787"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010894" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007569" length="0.021787"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010894"/><mass value="0.01000"/><inertia ixx="1.8988e-06" ixy="0" ixz="0" iyy="1.8988e-06" iyz="0" izz="1.8988e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.001979 -0.000978 -0.009621" rpy="2.949658 -0.119066 0.563171"/><geometry><cylinder radius="0.006964" length="0.019743"/></geometry></visual>
    <collision><origin xyz="0.001979 -0.000978 -0.009621" rpy="2.949658 -0.119066 0.563171"/><geometry><cylinder radius="0.006964" length="0.019743"/></geometry></collision>
    <inertial><origin xyz="0.001979 -0.000978 -0.009621"/><mass value="0.01000"/><inertia ixx="1.5591e-06" ixy="0" ixz="0" iyy="1.5591e-06" iyz="0" izz="1.5591e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.005206 -0.002536 0.000095" rpy="1.546778 0.820596 -1.135094"/><geometry><cylinder radius="0.006358" length="0.011583"/></geometry></visual>
    <collision><origin xyz="-0.005206 -0.002536 0.000095" rpy="1.546778 0.820596 -1.135094"/><geometry><cylinder radius="0.006358" length="0.011583"/></geometry></collision>
    <inertial><origin xyz="-0.005206 -0.002536 0.000095"/><mass value="0.01000"/><inertia ixx="5.3668e-07" ixy="0" ixz="0" iyy="5.3668e-07" iyz="0" izz="5.3668e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 0.000000 0.005710" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.011505 0.011505 0.011419"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005710" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.011505 0.011505 0.011419"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005710"/><mass value="0.01000"/><inertia ixx="1.3237e-07" ixy="0" ixz="0" iyy="1.3237e-07" iyz="0" izz="1.3237e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.037840 0.006896 0.009392" rpy="-1.331123 0.037681 -1.381329"/><geometry><box size="0.015138 0.015138 0.079186"/></geometry></visual>
    <collision><origin xyz="0.037840 0.006896 0.009392" rpy="-1.331123 0.037681 -1.381329"/><geometry><box size="0.015138 0.015138 0.079186"/></geometry></collision>
    <inertial><origin xyz="0.037840 0.006896 0.009392"/><mass value="0.01000"/><inertia ixx="6.2704e-06" ixy="0" ixz="0" iyy="6.2704e-06" iyz="0" izz="6.2704e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000497 0.000536 -0.001862" rpy="-2.832452 -0.214414 -0.160200"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.027975 0.036555 0.052828" rpy="-0.449369 -0.535601 -0.045594"/>
    <axis xyz="-0.859068 -0.262521 0.439414"/>
    <limit lower="-0.75092" upper="0.34668" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.016639 -0.009008 0.027148" rpy="0.663863 -0.842607 0.723372"/>
    <axis xyz="-0.216229 0.849124 0.481907"/>
    <limit lower="-0.69558" upper="0.18839" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.018596 -0.004426 0.016142" rpy="2.943250 -0.599439 -0.576096"/>
    <axis xyz="-0.259749 -0.432646 -0.863335"/>
    <limit lower="-0.86226" upper="-0.03740" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.016252 -0.003843 -0.002964" rpy="-2.555609 0.166961 -0.506112"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.036555 0.052828" rpy="-1.660044 -0.709381 -1.895093"/>
    <axis xyz="-0.241774 -0.291210 0.925604"/>
    <limit lower="-0.44449" upper="1.15447" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.027975 0.036555 0.052828" rpy="-0.123039 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.45032" upper="1.10295" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.048839" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.15843" upper="0.22766" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.82799" offset="-0.19520"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.030292" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.98458" upper="0.29848" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.76166" offset="-0.09450"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.026685" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.027975 -0.036555 0.052828" rpy="-0.008728 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.71557" upper="0.19675" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.021787" rpy="-3.040320 -0.201803 0.541434"/>
    <axis xyz="-0.839580 -0.530091 -0.118785"/>
    <limit lower="-0.67500" upper="0.01012" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.003957 -0.001955 -0.019243" rpy="1.457041 -1.337502 -0.159442"/>
    <axis xyz="0.287745 -0.618088 -0.731553"/>
    <limit lower="0.08851" upper="0.68851" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.010412 -0.005072 0.000190" rpy="1.546778 0.820596 -1.135094"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.09789" upper="-0.35921" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="-1.06447" offset="-0.31499"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 -0.000000 0.011419" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.027975 -0.036555 0.052828" rpy="0.336419 -1.088553 -1.988664"/>
    <axis xyz="-0.188202 0.981407 0.037672"/>
    <limit lower="-1.40500" upper="0.31613" effort="2" velocity="4"/>
  </joint>
</robot>
