<?xml version="1.0"?>
<robot name="proc_row_9000097">
  <link name="post">
    <visual><origin xyz="-0.000484 0.004072 0.047402" rpy="-0.043908 -0.074311 -0.918217"/><geometry><cylinder radius="0.021415" length="0.095157"/></geometry></visual>
    <collision><origin xyz="-0.000484 0.004072 0.047402" rpy="-0.043908 -0.074311 -0.918217"/><geometry><cylinder radius="0.021415" length="0.095157"/></geometry></collision>
    <inertial><origin xyz="-0.000484 0.004072 0.047402"/><mass value="0.50000"/><inertia ixx="1.8110e-03" ixy="0" ixz="0" iyy="1.8110e-03" iyz="0" izz="1.8110e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.017222 0.024962 -0.014115" rpy="2.345150 0.922968 -1.875248"/><geometry><cylinder radius="0.048769" length="0.066902"/></geometry></visual>
    <collision><origin xyz="-0.017222 0.024962 -0.014115" rpy="2.345150 0.922968 -1.875248"/><geometry><cylinder radius="0.048769" length="0.066902"/></geometry></collision>
    <inertial><origin xyz="-0.017222 0.024962 -0.014115"/><mass value="0.30000"/><inertia ixx="5.3710e-04" ixy="0" ixz="0" iyy="5.3710e-04" iyz="0" izz="5.3710e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.020934 -0.012323 0.013395" rpy="-0.690362 0.894010 2.859374"/><geometry><cylinder radius="0.009768" length="0.055480"/></geometry></visual>
    <collision><origin xyz="-0.020934 -0.012323 0.013395" rpy="-0.690362 0.894010 2.859374"/><geometry><cylinder radius="0.009768" length="0.055480"/></geometry></collision>
    <inertial><origin xyz="-0.020934 -0.012323 0.013395"/><mass value="0.01000"/><inertia ixx="1.2312e-05" ixy="0" ixz="0" iyy="1.2312e-05" iyz="0" izz="1.2312e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010934" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008986" length="0.021869"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010934" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008986" length="0.021869"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010934"/><mass value="0.01000"/><inertia ixx="1.9130e-06" ixy="0" ixz="0" iyy="1.9130e-06" iyz="0" izz="1.9130e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.004009" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016410 0.016410 0.008017"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004009" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016410 0.016410 0.008017"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004009"/><mass value="0.01000"/><inertia ixx="2.6929e-07" ixy="0" ixz="0" iyy="2.6929e-07" iyz="0" izz="2.6929e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.029705" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017760 0.017760 0.059411"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029705" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017760 0.017760 0.059411"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029705"/><mass value="0.01000"/><inertia ixx="3.5297e-06" ixy="0" ixz="0" iyy="3.5297e-06" iyz="0" izz="3.5297e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.009878" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016339 0.016339 0.019756"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009878" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016339 0.016339 0.019756"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009878"/><mass value="0.01000"/><inertia ixx="3.9029e-07" ixy="0" ixz="0" iyy="3.9029e-07" iyz="0" izz="3.9029e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.005406 0.001663 0.005131" rpy="-0.833855 -0.022186 -1.292565"/><geometry><cylinder radius="0.007459" length="0.015273"/></geometry></visual>
    <collision><origin xyz="0.005406 0.001663 0.005131" rpy="-0.833855 -0.022186 -1.292565"/><geometry><cylinder radius="0.007459" length="0.015273"/></geometry></collision>
    <inertial><origin xyz="0.005406 0.001663 0.005131"/><mass value="0.01000"/><inertia ixx="9.3303e-07" ixy="0" ixz="0" iyy="9.3303e-07" iyz="0" izz="9.3303e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.032770" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008880" length="0.065540"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.032770" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008880" length="0.065540"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.032770"/><mass value="0.01000"/><inertia ixx="1.7182e-05" ixy="0" ixz="0" iyy="1.7182e-05" iyz="0" izz="1.7182e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.002603 0.007353 -0.006512" rpy="2.748392 -0.803969 1.753155"/><geometry><cylinder radius="0.008169" length="0.020322"/></geometry></visual>
    <collision><origin xyz="0.002603 0.007353 -0.006512" rpy="2.748392 -0.803969 1.753155"/><geometry><cylinder radius="0.008169" length="0.020322"/></geometry></collision>
    <inertial><origin xyz="0.002603 0.007353 -0.006512"/><mass value="0.01000"/><inertia ixx="1.6519e-06" ixy="0" ixz="0" iyy="1.6519e-06" iyz="0" izz="1.6519e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.016564 -0.011578 0.004571" rpy="1.343859 0.197797 -1.006102"/><geometry><cylinder radius="0.008880" length="0.041439"/></geometry></visual>
    <collision><origin xyz="-0.016564 -0.011578 0.004571" rpy="1.343859 0.197797 -1.006102"/><geometry><cylinder radius="0.008880" length="0.041439"/></geometry></collision>
    <inertial><origin xyz="-0.016564 -0.011578 0.004571"/><mass value="0.01000"/><inertia ixx="6.8688e-06" ixy="0" ixz="0" iyy="6.8688e-06" iyz="0" izz="6.8688e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.008052 0.003917 -0.002049" rpy="-2.779164 1.329963 -2.316546"/><geometry><box size="0.016339 0.016339 0.018372"/></geometry></visual>
    <collision><origin xyz="0.008052 0.003917 -0.002049" rpy="-2.779164 1.329963 -2.316546"/><geometry><box size="0.016339 0.016339 0.018372"/></geometry></collision>
    <inertial><origin xyz="0.008052 0.003917 -0.002049"/><mass value="0.01000"/><inertia ixx="3.3751e-07" ixy="0" ixz="0" iyy="3.3751e-07" iyz="0" izz="3.3751e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.004905" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007459" length="0.009810"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004905" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007459" length="0.009810"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004905"/><mass value="0.01000"/><inertia ixx="3.8493e-07" ixy="0" ixz="0" iyy="3.8493e-07" iyz="0" izz="3.8493e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.001861 -0.000587 0.002003" rpy="0.703028 -0.351601 -0.879075"/><geometry><sphere radius="0.006749"/></geometry></visual>
    <collision><origin xyz="-0.001861 -0.000587 0.002003" rpy="0.703028 -0.351601 -0.879075"/><geometry><sphere radius="0.006749"/></geometry></collision>
    <inertial><origin xyz="-0.001861 -0.000587 0.002003"/><mass value="0.01000"/><inertia ixx="1.8218e-07" ixy="0" ixz="0" iyy="1.8218e-07" iyz="0" izz="1.8218e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.018782 0.036003 0.015517" rpy="-1.130672 0.577529 -0.229193"/><geometry><cylinder radius="0.008880" length="0.086942"/></geometry></visual>
    <collision><origin xyz="0.018782 0.036003 0.015517" rpy="-1.130672 0.577529 -0.229193"/><geometry><cylinder radius="0.008880" length="0.086942"/></geometry></collision>
    <inertial><origin xyz="0.018782 0.036003 0.015517"/><mass value="0.01000"/><inertia ixx="3.0236e-05" ixy="0" ixz="0" iyy="3.0236e-05" iyz="0" izz="3.0236e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.003774" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007548"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003774" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007548"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003774"/><mass value="0.00400"/><inertia ixx="9.1152e-08" ixy="0" ixz="0" iyy="9.1152e-08" iyz="0" izz="9.1152e-08"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.043908 -0.074311 -0.918217"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.020070 -0.050769" rpy="-0.659131 0.993564 1.908682"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.058043 0.057705 -0.000699" rpy="-2.778029 0.592703 -1.814165"/>
    <axis xyz="0.601514 -0.174414 0.779590"/>
    <limit lower="-0.69374" upper="0.02625" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.041867 -0.024646 0.026790" rpy="-0.690362 0.894010 2.859374"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15243" upper="0.73921" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.021869" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12348" upper="0.80308" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.008017" rpy="0.092862 -0.415709 -0.378346"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.033151 0.073444 -0.013999" rpy="2.274785 0.969227 -1.961954"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13292" upper="1.02672" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.059411" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02001" upper="0.74436" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.019756" rpy="0.313383 -0.786597 1.171476"/>
    <axis xyz="-0.274587 0.961306 -0.022184"/>
    <limit lower="-0.86581" upper="-0.01522" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.010812 0.003325 0.010261" rpy="-0.833855 -0.022186 -1.292565"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.039796 0.062360 -0.025492" rpy="2.367498 0.905746 -1.847037"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.065540" rpy="2.295652 -0.259054 1.701341"/>
    <axis xyz="0.125830 -0.682349 -0.720116"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.005206 0.014705 -0.013024" rpy="-2.333054 -0.141297 2.218749"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.039024 0.054234 -0.040805" rpy="1.075385 -0.048130 -1.497672"/>
    <axis xyz="0.524723 -0.828281 -0.196510"/>
    <limit lower="-0.06627" upper="0.87685" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.033128 -0.023156 0.009142" rpy="1.508548 0.209349 -2.789823"/>
    <axis xyz="0.161836 0.175206 0.971139"/>
    <limit lower="-0.70034" upper="0.04131" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.016104 0.007835 -0.004097" rpy="-2.779164 1.329963 -2.316546"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04505" upper="0.84842" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.009810" rpy="-0.285278 0.728187 0.639617"/>
    <axis xyz="-0.598841 0.723033 -0.344401"/>
    <limit lower="-0.75887" upper="0.13505" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.003722 -0.001175 0.004005" rpy="-0.570058 0.456699 0.470689"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.045243 0.043320 -0.052518" rpy="1.587453 1.480337 2.541404"/>
    <axis xyz="-0.815906 0.190345 0.545955"/>
    <limit lower="-1.11729" upper="0.14240" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="0.037565 0.072005 0.031034" rpy="-1.130672 0.577529 -0.229193"/>
  </joint>
</robot>
