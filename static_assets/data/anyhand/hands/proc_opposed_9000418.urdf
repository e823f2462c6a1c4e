<?xml version="1.0"?>
<robot name="proc_opposed_9000418">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014386" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.048520 0.087874 0.028772"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014386" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.048520 0.087874 0.028772"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014386"/><mass value="0.30000"/><inertia ixx="2.3166e-04" ixy="0" ixz="0" iyy="2.3166e-04" iyz="0" izz="2.3166e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.001776 -0.000733 0.014805" rpy="-0.119927 0.047764 -1.585170"/><geometry><box size="0.017010 0.017010 0.029859"/></geometry></visual>
    <collision><origin xyz="0.001776 -0.000733 0.014805" rpy="-0.119927 0.047764 -1.585170"/><geometry><box size="0.017010 0.017010 0.029859"/></geometry></collision>
    <inertial><origin xyz="0.001776 -0.000733 0.014805"/><mass value="0.01000"/><inertia ixx="8.9156e-07" ixy="0" ixz="0" iyy="8.9156e-07" iyz="0" izz="8.9156e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012877" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007824" length="0.025753"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012877" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007824" length="0.025753"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012877"/><mass value="0.01000"/><inertia ixx="2.6529e-06" ixy="0" ixz="0" iyy="2.6529e-06" iyz="0" izz="2.6529e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.011120" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007144" length="0.022241"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011120" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007144" length="0.022241"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011120"/><mass value="0.01000"/><inertia ixx="1.9786e-06" ixy="0" ixz="0" iyy="1.9786e-06" iyz="0" izz="1.9786e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000473 0.003576 0.000235" rpy="-1.505361 -0.106608 -0.138522"/><geometry><sphere radius="0.007229"/></geometry></visual>
    <collision><origin xyz="0.000473 0.003576 0.000235" rpy="-1.505361 -0.106608 -0.138522"/><geometry><sphere radius="0.007229"/></geometry></collision>
    <inertial><origin xyz="0.000473 0.003576 0.000235"/><mass value="0.00400"/><inertia ixx="8.3614e-08" ixy="0" ixz="0" iyy="8.3614e-08" iyz="0" izz="8.3614e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.006309 -0.016209 0.004416" rpy="1.270600 0.587872 -0.541192"/><geometry><box size="0.017010 0.017010 0.035890"/></geometry></visual>
    <collision><origin xyz="-0.006309 -0.016209 0.004416" rpy="1.270600 0.587872 -0.541192"/><geometry><box size="0.017010 0.017010 0.035890"/></geometry></collision>
    <inertial><origin xyz="-0.006309 -0.016209 0.004416"/><mass value="0.01000"/><inertia ixx="1.2881e-06" ixy="0" ixz="0" iyy="1.2881e-06" iyz="0" izz="1.2881e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.014871" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007824" length="0.029742"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014871" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007824" length="0.029742"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014871"/><mass value="0.01000"/><inertia ixx="3.5383e-06" ixy="0" ixz="0" iyy="3.5383e-06" iyz="0" izz="3.5383e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000793 0.000756 0.003445" rpy="0.298978 -0.074823 2.569840"/><geometry><sphere radius="0.007229"/></geometry></visual>
    <collision><origin xyz="0.000793 0.000756 0.003445" rpy="0.298978 -0.074823 2.569840"/><geometry><sphere radius="0.007229"/></geometry></collision>
    <inertial><origin xyz="0.000793 0.000756 0.003445"/><mass value="0.00400"/><inertia ixx="8.3614e-08" ixy="0" ixz="0" iyy="8.3614e-08" iyz="0" izz="8.3614e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.027903" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017010 0.017010 0.055806"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027903" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017010 0.017010 0.055806"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027903"/><mass value="0.01000"/><inertia ixx="3.1143e-06" ixy="0" ixz="0" iyy="3.1143e-06" iyz="0" izz="3.1143e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.018582" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015649 0.015649 0.037165"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018582" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015649 0.015649 0.037165"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018582"/><mass value="0.01000"/><inertia ixx="1.3812e-06" ixy="0" ixz="0" iyy="1.3812e-06" iyz="0" izz="1.3812e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.011702" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017010 0.017010 0.023405"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011702" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017010 0.017010 0.023405"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011702"/><mass value="0.01000"/><inertia ixx="5.4779e-07" ixy="0" ixz="0" iyy="5.4779e-07" iyz="0" izz="5.4779e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.010622" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015649 0.015649 0.021244"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.010622" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015649 0.015649 0.021244"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.010622"/><mass value="0.01000"/><inertia ixx="4.5129e-07" ixy="0" ixz="0" iyy="4.5129e-07" iyz="0" izz="4.5129e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.007628" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007144" length="0.015255"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007628" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007144" length="0.015255"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007628"/><mass value="0.01000"/><inertia ixx="9.3090e-07" ixy="0" ixz="0" iyy="9.3090e-07" iyz="0" izz="9.3090e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 -0.000000 0.002294" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006464"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.002294" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006464"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.002294"/><mass value="0.01000"/><inertia ixx="1.6711e-07" ixy="0" ixz="0" iyy="1.6711e-07" iyz="0" izz="1.6711e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.003615" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007229"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003615" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007229"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003615"/><mass value="0.00400"/><inertia ixx="8.3614e-08" ixy="0" ixz="0" iyy="8.3614e-08" iyz="0" izz="8.3614e-08"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.011755 0.031432 0.039276" rpy="-0.048221 -0.031458 1.585161"/>
    <axis xyz="-0.014357 -0.998756 -0.047746"/>
    <limit lower="-0.23463" upper="0.82022" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.003552 -0.001467 0.029611" rpy="-0.119927 0.047764 -1.585170"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03348" upper="0.84875" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.025753" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12724" upper="0.84841" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.022241" rpy="1.505167 -0.131269 0.115437"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.011755 0.031432 0.039276" rpy="-1.518057 0.509897 0.614339"/>
    <axis xyz="0.713208 -0.428674 -0.554592"/>
    <limit lower="-0.27207" upper="1.23476" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.012617 -0.032418 0.008831" rpy="1.270600 0.587872 -0.541192"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10984" upper="1.20870" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.029742" rpy="0.215940 -0.221255 -2.605194"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.011755 -0.031432 0.039276" rpy="-0.233889 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.33968" upper="1.22339" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.055806" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19827" upper="1.22811" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.011755 -0.031432 0.039276" rpy="-0.056465 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16900" upper="0.66051" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.023405" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01875" upper="0.81574" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.021244" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17655" upper="0.73135" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.015255" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90242" upper="-0.03195" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.004588" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
