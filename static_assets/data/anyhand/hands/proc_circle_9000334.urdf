<?xml version="1.0"?>
<robot name="proc_circle_9000334">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.017406 0.002332 -0.015969" rpy="-2.332865 -0.226539 -1.226441"/><geometry><box size="0.111199 0.111199 0.047473"/></geometry></visual>
    <collision><origin xyz="0.017406 0.002332 -0.015969" rpy="-2.332865 -0.226539 -1.226441"/><geometry><box size="0.111199 0.111199 0.047473"/></geometry></collision>
    <inertial><origin xyz="0.017406 0.002332 -0.015969"/><mass value="0.30000"/><inertia ixx="3.7095e-04" ixy="0" ixz="0" iyy="3.7095e-04" iyz="0" izz="3.7095e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008139"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008139"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3249e-07" ixy="0" ixz="0" iyy="1.3249e-07" iyz="0" izz="1.3249e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.006555 -0.009316 -0.010095" rpy="2.442861 0.523202 1.149674"/><geometry><cylinder radius="0.008139" length="0.030441"/></geometry></visual>
    <collision><origin xyz="0.006555 -0.009316 -0.010095" rpy="2.442861 0.523202 1.149674"/><geometry><cylinder radius="0.008139" length="0.030441"/></geometry></collision>
    <inertial><origin xyz="0.006555 -0.009316 -0.010095"/><mass value="0.01000"/><inertia ixx="3.7066e-06" ixy="0" ixz="0" iyy="3.7066e-06" iyz="0" izz="3.7066e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.005523" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007488" length="0.011046"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.005523" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007488" length="0.011046"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.005523"/><mass value="0.01000"/><inertia ixx="4.8803e-07" ixy="0" ixz="0" iyy="4.8803e-07" iyz="0" izz="4.8803e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.003526 -0.003376 -0.000600" rpy="1.695943 0.212695 -0.780664"/><geometry><box size="0.013674 0.013674 0.009836"/></geometry></visual>
    <collision><origin xyz="-0.003526 -0.003376 -0.000600" rpy="1.695943 0.212695 -0.780664"/><geometry><box size="0.013674 0.013674 0.009836"/></geometry></collision>
    <inertial><origin xyz="-0.003526 -0.003376 -0.000600"/><mass value="0.01000"/><inertia ixx="1.8698e-07" ixy="0" ixz="0" iyy="1.8698e-07" iyz="0" izz="1.8698e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.003861 0.002231 0.000231" rpy="-1.516337 0.317313 -1.029809"/><geometry><box size="0.012372 0.012372 0.008931"/></geometry></visual>
    <collision><origin xyz="0.003861 0.002231 0.000231" rpy="-1.516337 0.317313 -1.029809"/><geometry><box size="0.012372 0.012372 0.008931"/></geometry></collision>
    <inertial><origin xyz="0.003861 0.002231 0.000231"/><mass value="0.01000"/><inertia ixx="1.5306e-07" ixy="0" ixz="0" iyy="1.5306e-07" iyz="0" izz="1.5306e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003459" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006918"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003459" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006918"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003459"/><mass value="0.00400"/><inertia ixx="7.6582e-08" ixy="0" ixz="0" iyy="7.6582e-08" iyz="0" izz="7.6582e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008139"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008139"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3249e-07" ixy="0" ixz="0" iyy="1.3249e-07" iyz="0" izz="1.3249e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.001490 0.023973 -0.000446" rpy="-1.669721 1.381506 -0.035089"/><geometry><cylinder radius="0.008139" length="0.048046"/></geometry></visual>
    <collision><origin xyz="-0.001490 0.023973 -0.000446" rpy="-1.669721 1.381506 -0.035089"/><geometry><cylinder radius="0.008139" length="0.048046"/></geometry></collision>
    <inertial><origin xyz="-0.001490 0.023973 -0.000446"/><mass value="0.01000"/><inertia ixx="9.2337e-06" ixy="0" ixz="0" iyy="9.2337e-06" iyz="0" izz="9.2337e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.021891" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007488" length="0.043782"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021891" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007488" length="0.043782"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021891"/><mass value="0.01000"/><inertia ixx="7.6675e-06" ixy="0" ixz="0" iyy="7.6675e-06" iyz="0" izz="7.6675e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008139"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008139"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3249e-07" ixy="0" ixz="0" iyy="1.3249e-07" iyz="0" izz="1.3249e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.011635" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016279 0.016279 0.023270"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011635" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016279 0.016279 0.023270"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011635"/><mass value="0.01000"/><inertia ixx="5.4147e-07" ixy="0" ixz="0" iyy="5.4147e-07" iyz="0" izz="5.4147e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.009852 0.001767 0.004430" rpy="-1.064126 -0.584430 -1.690508"/><geometry><box size="0.014976 0.014976 0.021892"/></geometry></visual>
    <collision><origin xyz="0.009852 0.001767 0.004430" rpy="-1.064126 -0.584430 -1.690508"/><geometry><box size="0.014976 0.014976 0.021892"/></geometry></collision>
    <inertial><origin xyz="0.009852 0.001767 0.004430"/><mass value="0.01000"/><inertia ixx="4.7926e-07" ixy="0" ixz="0" iyy="4.7926e-07" iyz="0" izz="4.7926e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.001337 -0.006505 -0.006060" rpy="-2.335719 -0.231255 -2.722363"/><geometry><cylinder radius="0.006837" length="0.017981"/></geometry></visual>
    <collision><origin xyz="0.001337 -0.006505 -0.006060" rpy="-2.335719 -0.231255 -2.722363"/><geometry><cylinder radius="0.006837" length="0.017981"/></geometry></collision>
    <inertial><origin xyz="0.001337 -0.006505 -0.006060"/><mass value="0.01000"/><inertia ixx="1.2933e-06" ixy="0" ixz="0" iyy="1.2933e-06" iyz="0" izz="1.2933e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.001734 -0.006193 -0.002377" rpy="-2.141826 0.874503 2.410681"/><geometry><sphere radius="0.006856"/></geometry></visual>
    <collision><origin xyz="-0.001734 -0.006193 -0.002377" rpy="-2.141826 0.874503 2.410681"/><geometry><sphere radius="0.006856"/></geometry></collision>
    <inertial><origin xyz="-0.001734 -0.006193 -0.002377"/><mass value="0.01000"/><inertia ixx="1.8804e-07" ixy="0" ixz="0" iyy="1.8804e-07" iyz="0" izz="1.8804e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008139"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008139"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3249e-07" ixy="0" ixz="0" iyy="1.3249e-07" iyz="0" izz="1.3249e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.009770 -0.008036 0.020341" rpy="-0.421208 0.375037 -1.573723"/><geometry><box size="0.016279 0.016279 0.047908"/></geometry></visual>
    <collision><origin xyz="0.009770 -0.008036 0.020341" rpy="-0.421208 0.375037 -1.573723"/><geometry><box size="0.016279 0.016279 0.047908"/></geometry></collision>
    <inertial><origin xyz="0.009770 -0.008036 0.020341"/><mass value="0.01000"/><inertia ixx="2.2951e-06" ixy="0" ixz="0" iyy="2.2951e-06" iyz="0" izz="2.2951e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.015905" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014976 0.014976 0.031811"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.015905" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.014976 0.014976 0.031811"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.015905"/><mass value="0.01000"/><inertia ixx="1.0119e-06" ixy="0" ixz="0" iyy="1.0119e-06" iyz="0" izz="1.0119e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003459" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006918"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003459" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006918"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003459"/><mass value="0.00400"/><inertia ixx="7.6582e-08" ixy="0" ixz="0" iyy="7.6582e-08" iyz="0" izz="7.6582e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.062732 -0.077382 -0.039626" rpy="-2.909665 0.951632 -0.462653"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.055798 -0.032425 -0.029551" rpy="2.550415 -0.783428 0.570774"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.47491" upper="0.47491" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.396273 -0.445224 1.167614"/>
    <axis xyz="-0.354099 -0.790543 0.499656"/>
    <limit lower="-0.61034" upper="0.29958" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.013110 -0.018633 -0.020189" rpy="2.442861 0.523202 1.149674"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.66502" upper="0.12630" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.011046" rpy="-1.746722 0.799442 0.087554"/>
    <axis xyz="-0.694437 0.687893 0.211095"/>
    <limit lower="-0.64458" upper="-0.02971" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.007052 -0.006751 -0.001200" rpy="2.709187 0.324811 -1.878585"/>
    <axis xyz="-0.489273 0.814407 0.312015"/>
    <limit lower="-0.61862" upper="-0.12711" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.63673" offset="-0.15819"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.007723 0.004463 0.000462" rpy="-1.516337 0.317313 -1.029809"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.021024 -0.018034 -0.065352" rpy="-2.424845 -0.377701 -1.068499"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.23953" upper="0.23953" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.589417 0.062068 -1.381254"/>
    <axis xyz="-0.188046 0.006601 0.982138"/>
    <limit lower="-1.17106" upper="0.37214" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.002980 0.047945 -0.000893" rpy="-1.669721 1.381506 -0.035089"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.07990" upper="-0.03954" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.031795 0.045390 -0.044350" rpy="-3.108396 0.814607 -2.739609"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.27346" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.45189" upper="0.77032" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.023270" rpy="0.379453 -1.119957 1.801432"/>
    <axis xyz="0.099604 0.828057 -0.551724"/>
    <limit lower="-0.79096" upper="0.01497" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.019705 0.003533 0.008860" rpy="-1.193751 0.114905 1.531770"/>
    <axis xyz="-0.889088 -0.396220 0.229199"/>
    <limit lower="-0.17750" upper="0.66633" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.002674 -0.013010 -0.012120" rpy="1.029788 0.558456 1.544007"/>
    <axis xyz="0.477548 -0.428151 0.767225"/>
    <limit lower="-0.62339" upper="0.30107" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-0.97705" offset="0.07764"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.003468 -0.012386 -0.004754" rpy="0.339004 0.986845 1.491467"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.068347 0.017092 -0.008643" rpy="2.167136 0.140803 1.833235"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.47424" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.376255 -0.420134 1.573779"/>
    <axis xyz="0.002723 0.930490 0.366307"/>
    <limit lower="-1.55430" upper="0.48108" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.019541 -0.016072 0.040681" rpy="-0.421208 0.375037 -1.573723"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.81620" upper="0.37811" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.02896" offset="-0.16690"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="-0.000000 -0.000000 0.031811" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
