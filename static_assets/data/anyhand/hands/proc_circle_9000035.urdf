<?xml version="1.0"?>
<robot name="proc_circle_9000035">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.111754" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013348" length="0.223508"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.111754" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.013348" length="0.223508"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.111754"/><mass value="0.50000"/><inertia ixx="9.9911e-03" ixy="0" ixz="0" iyy="9.9911e-03" iyz="0" izz="9.9911e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.021583" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.054851" length="0.043166"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021583" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.054851" length="0.043166"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021583"/><mass value="0.30000"/><inertia ixx="3.6103e-04" ixy="0" ixz="0" iyy="3.6103e-04" iyz="0" izz="3.6103e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007870 -0.009596 -0.003024" rpy="-1.985118 -0.942219 2.796453"/><geometry><cylinder radius="0.008127" length="0.025547"/></geometry></visual>
    <collision><origin xyz="-0.007870 -0.009596 -0.003024" rpy="-1.985118 -0.942219 2.796453"/><geometry><cylinder radius="0.008127" length="0.025547"/></geometry></collision>
    <inertial><origin xyz="-0.007870 -0.009596 -0.003024"/><mass value="0.01000"/><inertia ixx="2.6106e-06" ixy="0" ixz="0" iyy="2.6106e-06" iyz="0" izz="2.6106e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.005121 0.005569 0.003198" rpy="1.108336 0.510077 -2.636840"/><geometry><box size="0.014954 0.014954 0.016427"/></geometry></visual>
    <collision><origin xyz="-0.005121 0.005569 0.003198" rpy="1.108336 0.510077 -2.636840"/><geometry><box size="0.014954 0.014954 0.016427"/></geometry></collision>
    <inertial><origin xyz="-0.005121 0.005569 0.003198"/><mass value="0.01000"/><inertia ixx="2.6985e-07" ixy="0" ixz="0" iyy="2.6985e-07" iyz="0" izz="2.6985e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.002458 0.005785 -0.004119" rpy="2.328396 0.647618 -2.221222"/><geometry><box size="0.013654 0.013654 0.015031"/></geometry></visual>
    <collision><origin xyz="-0.002458 0.005785 -0.004119" rpy="2.328396 0.647618 -2.221222"/><geometry><box size="0.013654 0.013654 0.015031"/></geometry></collision>
    <inertial><origin xyz="-0.002458 0.005785 -0.004119"/><mass value="0.01000"/><inertia ixx="2.2592e-07" ixy="0" ixz="0" iyy="2.2592e-07" iyz="0" izz="2.2592e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.004494 0.002495 -0.003542" rpy="-2.699389 -0.892115 -0.039601"/><geometry><box size="0.012353 0.012353 0.012484"/></geometry></visual>
    <collision><origin xyz="0.004494 0.002495 -0.003542" rpy="-2.699389 -0.892115 -0.039601"/><geometry><box size="0.012353 0.012353 0.012484"/></geometry></collision>
    <inertial><origin xyz="0.004494 0.002495 -0.003542"/><mass value="0.01000"/><inertia ixx="1.5584e-07" ixy="0" ixz="0" iyy="1.5584e-07" iyz="0" izz="1.5584e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.049182" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008127" length="0.098364"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.049182" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008127" length="0.098364"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.049182"/><mass value="0.01000"/><inertia ixx="3.8702e-05" ixy="0" ixz="0" iyy="3.8702e-05" iyz="0" izz="3.8702e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.030474" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008127" length="0.060947"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.030474" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008127" length="0.060947"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.030474"/><mass value="0.01000"/><inertia ixx="1.4858e-05" ixy="0" ixz="0" iyy="1.4858e-05" iyz="0" izz="1.4858e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.021897" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007477" length="0.043793"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021897" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007477" length="0.043793"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021897"/><mass value="0.01000"/><inertia ixx="7.6714e-06" ixy="0" ixz="0" iyy="7.6714e-06" iyz="0" izz="7.6714e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.025772" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008127" length="0.051544"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025772" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008127" length="0.051544"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025772"/><mass value="0.01000"/><inertia ixx="1.0627e-05" ixy="0" ixz="0" iyy="1.0627e-05" iyz="0" izz="1.0627e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.016346 -0.000909 0.012981" rpy="0.795964 0.477642 -1.938142"/><geometry><box size="0.014954 0.014954 0.041785"/></geometry></visual>
    <collision><origin xyz="-0.016346 -0.000909 0.012981" rpy="0.795964 0.477642 -1.938142"/><geometry><box size="0.014954 0.014954 0.041785"/></geometry></collision>
    <inertial><origin xyz="-0.016346 -0.000909 0.012981"/><mass value="0.01000"/><inertia ixx="1.7460e-06" ixy="0" ixz="0" iyy="1.7460e-06" iyz="0" izz="1.7460e-06"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.018431 0.045315 0.019677" rpy="0.962910 0.858753 3.043101"/><geometry><cylinder radius="0.008127" length="0.105458"/></geometry></visual>
    <collision><origin xyz="-0.018431 0.045315 0.019677" rpy="0.962910 0.858753 3.043101"/><geometry><cylinder radius="0.008127" length="0.105458"/></geometry></collision>
    <inertial><origin xyz="-0.018431 0.045315 0.019677"/><mass value="0.01000"/><inertia ixx="4.4485e-05" ixy="0" ixz="0" iyy="4.4485e-05" iyz="0" izz="4.4485e-05"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003454" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006908"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003454" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006908"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003454"/><mass value="0.00400"/><inertia ixx="7.6355e-08" ixy="0" ixz="0" iyy="7.6355e-08" iyz="0" izz="7.6355e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.024516 0.032517 0.053293" rpy="-1.756147 0.556998 -2.926830"/>
    <axis xyz="0.553320 -0.198935 -0.808865"/>
    <limit lower="-1.06532" upper="0.27311" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.015740 -0.019192 -0.006047" rpy="-2.947976 0.390404 0.230739"/>
    <axis xyz="0.763875 0.422034 0.488244"/>
    <limit lower="-0.76887" upper="0.17587" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.010242 0.011138 0.006396" rpy="0.892441 0.553885 0.586714"/>
    <axis xyz="0.482920 0.634690 0.603288"/>
    <limit lower="-0.71552" upper="0.03836" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.004917 0.011571 -0.008237" rpy="-1.974896 0.644576 2.919488"/>
    <axis xyz="0.627275 -0.024854 0.778401"/>
    <limit lower="-0.11850" upper="0.71814" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.008987 0.004990 -0.007083" rpy="1.662800 0.758988 1.444312"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.019195 0.035916 0.053293" rpy="-0.176573 -0.000000 0.490806"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.21887" upper="0.33791" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.098364" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.035694 -0.019604 0.053293" rpy="-0.008675 -0.000000 2.073042"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.060947" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.043793" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.002638 -0.040638 0.053293" rpy="-0.184333 0.000000 3.076775"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.051544" rpy="-0.069934 0.898453 2.108421"/>
    <axis xyz="0.318945 0.828832 0.459686"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.040289 -0.005932 0.053293" rpy="1.351698 0.155344 2.277059"/>
    <axis xyz="-0.650215 0.064249 -0.757029"/>
    <limit lower="-0.48380" upper="1.53325" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_pad"/>
    <origin xyz="-0.036863 0.090630 0.039353" rpy="0.962910 0.858753 3.043101"/>
  </joint>
</robot>
