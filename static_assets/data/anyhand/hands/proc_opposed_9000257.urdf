<?xml version="1.0"?>
<robot name="proc_opposed_9000257">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.058665" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020218" length="0.117329"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.058665" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.020218" length="0.117329"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.058665"/><mass value="0.50000"/><inertia ixx="2.7532e-03" ixy="0" ixz="0" iyy="2.7532e-03" iyz="0" izz="2.7532e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.016452" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.085393 0.091123 0.032905"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016452" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.085393 0.091123 0.032905"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016452"/><mass value="0.30000"/><inertia ixx="2.4910e-04" ixy="0" ixz="0" iyy="2.4910e-04" iyz="0" izz="2.4910e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008815"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008815"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5540e-07" ixy="0" ixz="0" iyy="1.5540e-07" iyz="0" izz="1.5540e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000195 -0.007407 0.013338" rpy="0.419644 0.293514 -0.601614"/><geometry><cylinder radius="0.008815" length="0.030515"/></geometry></visual>
    <collision><origin xyz="-0.000195 -0.007407 0.013338" rpy="0.419644 0.293514 -0.601614"/><geometry><cylinder radius="0.008815" length="0.030515"/></geometry></collision>
    <inertial><origin xyz="-0.000195 -0.007407 0.013338"/><mass value="0.01000"/><inertia ixx="3.7247e-06" ixy="0" ixz="0" iyy="3.7247e-06" iyz="0" izz="3.7247e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.014202 -0.000937 0.002900" rpy="1.251161 -0.882255 1.755165"/><geometry><box size="0.016219 0.016219 0.029050"/></geometry></visual>
    <collision><origin xyz="0.014202 -0.000937 0.002900" rpy="1.251161 -0.882255 1.755165"/><geometry><box size="0.016219 0.016219 0.029050"/></geometry></collision>
    <inertial><origin xyz="0.014202 -0.000937 0.002900"/><mass value="0.01000"/><inertia ixx="8.4390e-07" ixy="0" ixz="0" iyy="8.4390e-07" iyz="0" izz="8.4390e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.006438 -0.005487 -0.002147" rpy="1.850381 -0.469932 -0.994276"/><geometry><cylinder radius="0.007404" length="0.017454"/></geometry></visual>
    <collision><origin xyz="-0.006438 -0.005487 -0.002147" rpy="1.850381 -0.469932 -0.994276"/><geometry><cylinder radius="0.007404" length="0.017454"/></geometry></collision>
    <inertial><origin xyz="-0.006438 -0.005487 -0.002147"/><mass value="0.01000"/><inertia ixx="1.2186e-06" ixy="0" ixz="0" iyy="1.2186e-06" iyz="0" izz="1.2186e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 -0.000000 0.006341" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006699"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006341" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006699"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006341"/><mass value="0.01000"/><inertia ixx="1.7952e-07" ixy="0" ixz="0" iyy="1.7952e-07" iyz="0" izz="1.7952e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.003607 -0.000871 0.000514" rpy="-0.741794 -1.383454 -2.627938"/><geometry><sphere radius="0.007493"/></geometry></visual>
    <collision><origin xyz="0.003607 -0.000871 0.000514" rpy="-0.741794 -1.383454 -2.627938"/><geometry><sphere radius="0.007493"/></geometry></collision>
    <inertial><origin xyz="0.003607 -0.000871 0.000514"/><mass value="0.00400"/><inertia ixx="8.9823e-08" ixy="0" ixz="0" iyy="8.9823e-08" iyz="0" izz="8.9823e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.740409 -0.717831 0.479375"/><geometry><sphere radius="0.008815"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.740409 -0.717831 0.479375"/><geometry><sphere radius="0.008815"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5540e-07" ixy="0" ixz="0" iyy="1.5540e-07" iyz="0" izz="1.5540e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.020233 0.041362 -0.028494" rpy="2.425205 0.798575 -1.998186"/><geometry><box size="0.017630 0.017630 0.108299"/></geometry></visual>
    <collision><origin xyz="-0.020233 0.041362 -0.028494" rpy="2.425205 0.798575 -1.998186"/><geometry><box size="0.017630 0.017630 0.108299"/></geometry></collision>
    <inertial><origin xyz="-0.020233 0.041362 -0.028494"/><mass value="0.01000"/><inertia ixx="1.1729e-05" ixy="0" ixz="0" iyy="1.1729e-05" iyz="0" izz="1.1729e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008815"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008815"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5540e-07" ixy="0" ixz="0" iyy="1.5540e-07" iyz="0" izz="1.5540e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.047690" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017630 0.017630 0.095379"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.047690" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017630 0.017630 0.095379"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.047690"/><mass value="0.01000"/><inertia ixx="9.0972e-06" ixy="0" ixz="0" iyy="9.0972e-06" iyz="0" izz="9.0972e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.604195 -0.534741 2.582001"/><geometry><sphere radius="0.008815"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.604195 -0.534741 2.582001"/><geometry><sphere radius="0.008815"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5540e-07" ixy="0" ixz="0" iyy="1.5540e-07" iyz="0" izz="1.5540e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.032516" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017630 0.017630 0.065032"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032516" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017630 0.017630 0.065032"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032516"/><mass value="0.01000"/><inertia ixx="4.2291e-06" ixy="0" ixz="0" iyy="4.2291e-06" iyz="0" izz="4.2291e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.002655 0.718271 1.614501"/><geometry><sphere radius="0.008815"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.002655 0.718271 1.614501"/><geometry><sphere radius="0.008815"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.5540e-07" ixy="0" ixz="0" iyy="1.5540e-07" iyz="0" izz="1.5540e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.016490" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017630 0.017630 0.032979"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016490" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017630 0.017630 0.032979"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016490"/><mass value="0.01000"/><inertia ixx="1.0876e-06" ixy="0" ixz="0" iyy="1.0876e-06" iyz="0" izz="1.0876e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.006856" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008110" length="0.013713"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006856" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008110" length="0.013713"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006856"/><mass value="0.01000"/><inertia ixx="7.5216e-07" ixy="0" ixz="0" iyy="7.5216e-07" iyz="0" izz="7.5216e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 0.000000 0.005838" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014809 0.014809 0.011677"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005838" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014809 0.014809 0.011677"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005838"/><mass value="0.01000"/><inertia ixx="2.1930e-07" ixy="0" ixz="0" iyy="2.1930e-07" iyz="0" izz="2.1930e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="0.000000 0.000000 0.004475" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006699"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004475" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006699"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004475"/><mass value="0.01000"/><inertia ixx="1.7952e-07" ixy="0" ixz="0" iyy="1.7952e-07" iyz="0" izz="1.7952e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.032747 0.029882 -0.043719" rpy="2.924412 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.35203" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.506909 0.012773 0.661243"/>
    <axis xyz="-0.789165 0.541769 0.289318"/>
    <limit lower="-0.57257" upper="0.19006" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000390 -0.014813 0.026676" rpy="-1.238768 -0.962045 -1.949784"/>
    <axis xyz="-0.116487 0.624642 0.772174"/>
    <limit lower="-0.05240" upper="0.61682" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.028403 -0.001873 0.005800" rpy="-0.611630 0.054700 2.342220"/>
    <axis xyz="0.486019 -0.747485 0.452826"/>
    <limit lower="0.07081" upper="0.67081" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.012876 -0.010973 -0.004294" rpy="1.850381 -0.469932 -0.994276"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61212" upper="-0.01212" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.012682" rpy="-1.037329 -1.297378 -2.215222"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.032747 0.000000 -0.043719" rpy="-2.649193 -0.838821 -1.575605"/>
    <axis xyz="0.741956 -0.374606 -0.556032"/>
    <limit lower="-0.37717" upper="0.37717" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.075703 -0.049853 -1.533700"/>
    <axis xyz="0.289206 0.634968 0.716362"/>
    <limit lower="-1.68589" upper="0.49384" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.040467 0.082725 -0.056988" rpy="0.224125 -0.893853 2.286732"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.032747 -0.029882 -0.043719" rpy="3.025936 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.49278" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.26302" upper="1.25077" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.095379" rpy="-1.660657 0.443281 2.698612"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.032747 0.029882 -0.043719" rpy="-2.502754 0.751585 -1.633633"/>
    <axis xyz="-0.656996 -0.258817 -0.708075"/>
    <limit lower="-0.35042" upper="0.35042" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.604195 -0.534741 2.582001"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.68289" upper="0.29386" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.065032" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f4_spread"/>
    <origin xyz="0.032747 -0.029882 -0.043719" rpy="-2.418967 0.117384 -3.108462"/>
    <axis xyz="-0.026099 0.657569 0.752942"/>
    <limit lower="0.00000" upper="0.45484" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.002655 0.718271 1.614501"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.36467" upper="0.85490" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.032979" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.34359" upper="0.10771" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.10801" offset="-0.34635"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.013713" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.09331" upper="0.01579" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.82742" offset="-0.33595"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="0.000000 0.000000 0.011677" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.27287" upper="1.19489" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="1.12150" offset="0.18611"/>
  </joint>
</robot>
