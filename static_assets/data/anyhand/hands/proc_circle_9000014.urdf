<?xml version="1.0"?>
<robot name="proc_circle_9000014">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.039605" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019195" length="0.079210"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039605" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019195" length="0.079210"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039605"/><mass value="0.50000"/><inertia ixx="1.2549e-03" ixy="0" ixz="0" iyy="1.2549e-03" iyz="0" izz="1.2549e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.005686 -0.013837 0.021654" rpy="0.211596 0.570708 -0.802422"/><geometry><cylinder radius="0.052498" length="0.052637"/></geometry></visual>
    <collision><origin xyz="0.005686 -0.013837 0.021654" rpy="0.211596 0.570708 -0.802422"/><geometry><cylinder radius="0.052498" length="0.052637"/></geometry></collision>
    <inertial><origin xyz="0.005686 -0.013837 0.021654"/><mass value="0.30000"/><inertia ixx="3.3248e-04" ixy="0" ixz="0" iyy="3.3248e-04" iyz="0" izz="3.3248e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8640e-07" ixy="0" ixz="0" iyy="1.8640e-07" iyz="0" izz="1.8640e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.009851 0.018673 0.002605" rpy="1.387650 -0.833363 -2.519894"/><geometry><box size="0.019308 0.019308 0.042545"/></geometry></visual>
    <collision><origin xyz="-0.009851 0.018673 0.002605" rpy="1.387650 -0.833363 -2.519894"/><geometry><box size="0.019308 0.019308 0.042545"/></geometry></collision>
    <inertial><origin xyz="-0.009851 0.018673 0.002605"/><mass value="0.01000"/><inertia ixx="1.8100e-06" ixy="0" ixz="0" iyy="1.8100e-06" iyz="0" izz="1.8100e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.014422" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.014422"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014422" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.014422"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014422"/><mass value="0.01000"/><inertia ixx="8.3199e-07" ixy="0" ixz="0" iyy="8.3199e-07" iyz="0" izz="8.3199e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8640e-07" ixy="0" ixz="0" iyy="1.8640e-07" iyz="0" izz="1.8640e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.028432" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.019308 0.019308 0.056863"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.028432" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.019308 0.019308 0.056863"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.028432"/><mass value="0.01000"/><inertia ixx="3.2335e-06" ixy="0" ixz="0" iyy="3.2335e-06" iyz="0" izz="3.2335e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.016525 -0.006474 0.000731" rpy="-1.529298 -0.126873 1.938942"/><geometry><sphere radius="0.017763"/></geometry></visual>
    <collision><origin xyz="-0.016525 -0.006474 0.000731" rpy="-1.529298 -0.126873 1.938942"/><geometry><sphere radius="0.017763"/></geometry></collision>
    <inertial><origin xyz="-0.016525 -0.006474 0.000731"/><mass value="0.01000"/><inertia ixx="1.2621e-06" ixy="0" ixz="0" iyy="1.2621e-06" iyz="0" izz="1.2621e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009654"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8640e-07" ixy="0" ixz="0" iyy="1.8640e-07" iyz="0" izz="1.8640e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.028214" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019308 0.019308 0.056428"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028214" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019308 0.019308 0.056428"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028214"/><mass value="0.01000"/><inertia ixx="3.1841e-06" ixy="0" ixz="0" iyy="3.1841e-06" iyz="0" izz="3.1841e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.010086 -0.000948 0.006992" rpy="0.884447 -0.459271 1.825379"/><geometry><cylinder radius="0.008882" length="0.024619"/></geometry></visual>
    <collision><origin xyz="0.010086 -0.000948 0.006992" rpy="0.884447 -0.459271 1.825379"/><geometry><cylinder radius="0.008882" length="0.024619"/></geometry></collision>
    <inertial><origin xyz="0.010086 -0.000948 0.006992"/><mass value="0.01000"/><inertia ixx="2.4244e-06" ixy="0" ixz="0" iyy="2.4244e-06" iyz="0" izz="2.4244e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.011978" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016219 0.016219 0.023956"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011978" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016219 0.016219 0.023956"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011978"/><mass value="0.01000"/><inertia ixx="5.7389e-07" ixy="0" ixz="0" iyy="5.7389e-07" iyz="0" izz="5.7389e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.533914 -0.443061 2.612728"/>
    <axis xyz="-0.780015 0.625561 -0.015792"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="2.406543 0.015792 2.465642"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="2.572987 0.217771 -2.499372"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.001893 -0.005960 0.073836" rpy="0.408769 -0.007945 0.401412"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.23099" upper="0.23099" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.432186 0.481481 2.235329"/>
    <axis xyz="-0.546579 -0.391611 0.740197"/>
    <limit lower="-0.27610" upper="1.01956" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.019702 0.037346 0.005210" rpy="1.387650 -0.833363 -2.519894"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.09636" upper="0.12761" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.028844" rpy="-2.376963 0.473027 -1.554061"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.013322 -0.057350 0.044993" rpy="-0.425223 -0.554344 2.420534"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.41389" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.056863" rpy="-1.458361 1.195241 -2.909953"/>
    <axis xyz="-0.356993 0.925497 0.126533"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.033050 -0.012948 0.001462" rpy="-1.529298 -0.126873 1.938942"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.045375 -0.045068 0.037428" rpy="-0.671393 0.393248 -2.107560"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.42836" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.00262" upper="0.43584" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.056428" rpy="-0.134823 -0.960328 -1.975555"/>
    <axis xyz="0.225745 -0.867484 -0.443295"/>
    <limit lower="-0.72153" upper="0.00354" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.020172 -0.001897 0.013985" rpy="0.884447 -0.459271 1.825379"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.84167" upper="0.16481" effort="2" velocity="4"/>
  </joint>
</robot>
