<?xml version="1.0"?>
<robot name="proc_circle_9000187">
  <link name="post">
    <visual><origin xyz="-0.045665 0.073689 -0.041994" rpy="-2.023784 -0.088334 0.597694"/><geometry><cylinder radius="0.023135" length="0.192654"/></geometry></visual>
    <collision><origin xyz="-0.045665 0.073689 -0.041994" rpy="-2.023784 -0.088334 0.597694"/><geometry><cylinder radius="0.023135" length="0.192654"/></geometry></collision>
    <inertial><origin xyz="-0.045665 0.073689 -0.041994"/><mass value="0.50000"/><inertia ixx="7.4231e-03" ixy="0" ixz="0" iyy="7.4231e-03" iyz="0" izz="7.4231e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018413" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.096073 0.096073 0.036827"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018413" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.096073 0.096073 0.036827"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018413"/><mass value="0.30000"/><inertia ixx="2.7690e-04" ixy="0" ixz="0" iyy="2.7690e-04" iyz="0" izz="2.7690e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010296"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010296"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1203e-07" ixy="0" ixz="0" iyy="2.1203e-07" iyz="0" izz="2.1203e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000607 0.010626 -0.020721" rpy="3.011590 0.457648 -1.801410"/><geometry><cylinder radius="0.010296" length="0.046589"/></geometry></visual>
    <collision><origin xyz="-0.000607 0.010626 -0.020721" rpy="3.011590 0.457648 -1.801410"/><geometry><cylinder radius="0.010296" length="0.046589"/></geometry></collision>
    <inertial><origin xyz="-0.000607 0.010626 -0.020721"/><mass value="0.01000"/><inertia ixx="8.6823e-06" ixy="0" ixz="0" iyy="8.6823e-06" iyz="0" izz="8.6823e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.003762 0.005149 0.017552" rpy="0.151823 -0.314891 -2.660597"/><geometry><cylinder radius="0.009473" length="0.037350"/></geometry></visual>
    <collision><origin xyz="0.003762 0.005149 0.017552" rpy="0.151823 -0.314891 -2.660597"/><geometry><cylinder radius="0.009473" length="0.037350"/></geometry></collision>
    <inertial><origin xyz="0.003762 0.005149 0.017552"/><mass value="0.01000"/><inertia ixx="5.5800e-06" ixy="0" ixz="0" iyy="5.5800e-06" iyz="0" izz="5.5800e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010296"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010296"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1203e-07" ixy="0" ixz="0" iyy="2.1203e-07" iyz="0" izz="2.1203e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.039963 -0.010696 -0.022830" rpy="3.013910 1.061998 0.115562"/><geometry><box size="0.020593 0.020593 0.094501"/></geometry></visual>
    <collision><origin xyz="-0.039963 -0.010696 -0.022830" rpy="3.013910 1.061998 0.115562"/><geometry><box size="0.020593 0.020593 0.094501"/></geometry></collision>
    <inertial><origin xyz="-0.039963 -0.010696 -0.022830"/><mass value="0.01000"/><inertia ixx="8.9304e-06" ixy="0" ixz="0" iyy="8.9304e-06" iyz="0" izz="8.9304e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="2.623325 1.156322 1.143548"/><geometry><sphere radius="0.010296"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="2.623325 1.156322 1.143548"/><geometry><sphere radius="0.010296"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.1203e-07" ixy="0" ixz="0" iyy="2.1203e-07" iyz="0" izz="2.1203e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.002159 -0.008635 0.012202" rpy="0.444460 0.462771 -0.998108"/><geometry><cylinder radius="0.010296" length="0.030206"/></geometry></visual>
    <collision><origin xyz="-0.002159 -0.008635 0.012202" rpy="0.444460 0.462771 -0.998108"/><geometry><cylinder radius="0.010296" length="0.030206"/></geometry></collision>
    <inertial><origin xyz="-0.002159 -0.008635 0.012202"/><mass value="0.01000"/><inertia ixx="3.6497e-06" ixy="0" ixz="0" iyy="3.6497e-06" iyz="0" izz="3.6497e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012954" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018945 0.018945 0.025908"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012954" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018945 0.018945 0.025908"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012954"/><mass value="0.01000"/><inertia ixx="6.7120e-07" ixy="0" ixz="0" iyy="6.7120e-07" iyz="0" izz="6.7120e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.010050" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017298 0.017298 0.020101"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010050" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017298 0.017298 0.020101"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010050"/><mass value="0.01000"/><inertia ixx="4.0404e-07" ixy="0" ixz="0" iyy="4.0404e-07" iyz="0" izz="4.0404e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.008358" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008358"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008358" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008358"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008358"/><mass value="0.01000"/><inertia ixx="2.7942e-07" ixy="0" ixz="0" iyy="2.7942e-07" iyz="0" izz="2.7942e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.001019 -0.003014 0.003005" rpy="-0.699868 0.456418 -2.985583"/><geometry><sphere radius="0.008752"/></geometry></visual>
    <collision><origin xyz="-0.001019 -0.003014 0.003005" rpy="-0.699868 0.456418 -2.985583"/><geometry><sphere radius="0.008752"/></geometry></collision>
    <inertial><origin xyz="-0.001019 -0.003014 0.003005"/><mass value="0.00400"/><inertia ixx="1.2256e-07" ixy="0" ixz="0" iyy="1.2256e-07" iyz="0" izz="1.2256e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.820261 -0.672473 -1.882676"/><geometry><sphere radius="0.010296"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.820261 -0.672473 -1.882676"/><geometry><sphere radius="0.010296"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1203e-07" ixy="0" ixz="0" iyy="2.1203e-07" iyz="0" izz="2.1203e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.019733 0.004320 -0.017895" rpy="2.623232 -0.702240 -2.633758"/><geometry><cylinder radius="0.010296" length="0.053974"/></geometry></visual>
    <collision><origin xyz="-0.019733 0.004320 -0.017895" rpy="2.623232 -0.702240 -2.633758"/><geometry><cylinder radius="0.010296" length="0.053974"/></geometry></collision>
    <inertial><origin xyz="-0.019733 0.004320 -0.017895"/><mass value="0.01000"/><inertia ixx="1.1653e-05" ixy="0" ixz="0" iyy="1.1653e-05" iyz="0" izz="1.1653e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.015266" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.018945 0.018945 0.030532"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.015266" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.018945 0.018945 0.030532"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.015266"/><mass value="0.01000"/><inertia ixx="9.3218e-07" ixy="0" ixz="0" iyy="9.3218e-07" iyz="0" izz="9.3218e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 -0.000000 0.009082" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009082"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009082" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009082"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009082"/><mass value="0.01000"/><inertia ixx="3.2990e-07" ixy="0" ixz="0" iyy="3.2990e-07" iyz="0" izz="3.2990e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.563455 0.780704 2.332498"/>
    <axis xyz="-0.177627 -0.858478 0.481107"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.625883 0.289450 -0.766329"/>
    <axis xyz="0.785912 -0.590270 0.184181"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.001069 -0.000998 0.001364" rpy="-0.804014 0.185239 2.497411"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.031426 -0.004453 0.049123" rpy="-0.149323 -0.000000 1.711551"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.27582" upper="0.27582" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.667761 0.026067 -1.777385"/>
    <axis xyz="-0.205053 -0.873345 -0.441839"/>
    <limit lower="-0.16374" upper="1.36243" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.001214 0.021252 -0.041442" rpy="-2.985694 -0.253999 1.908285"/>
    <axis xyz="-0.842944 -0.439913 0.309713"/>
    <limit lower="0.07177" upper="1.15248" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.007524 0.010298 0.035105" rpy="1.535477 -0.993366 -2.459546"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.004726 -0.031386 0.049123" rpy="-0.086667 -0.000000 2.992128"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.27582" upper="0.27582" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.703454 1.007991 0.434963"/>
    <axis xyz="0.483879 0.056168 -0.873331"/>
    <limit lower="-0.16374" upper="1.36243" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.031738 0.000335 0.049123" rpy="-1.958402 0.039824 -0.157226"/>
    <axis xyz="0.121371 -0.928920 -0.349825"/>
    <limit lower="-0.27582" upper="0.27582" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.361326 0.223564 0.373723"/>
    <axis xyz="0.484896 -0.752048 -0.446430"/>
    <limit lower="-0.16374" upper="1.36243" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.004318 -0.017270 0.024403" rpy="0.444460 0.462771 -0.998108"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15238" upper="0.66556" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.025908" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.62449" upper="0.07796" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.020101" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.60909" upper="0.19373" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="-0.000000 -0.000000 0.016716" rpy="-0.786888 0.235115 2.718496"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.005120 0.031325 0.049123" rpy="0.932335 0.756692 1.745226"/>
    <axis xyz="-0.565678 0.628762 0.533541"/>
    <limit lower="-0.27582" upper="0.27582" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.958736 1.091512 0.010581"/>
    <axis xyz="0.667056 0.371230 -0.645930"/>
    <limit lower="-0.98187" upper="0.27688" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.039466 0.008641 -0.035791" rpy="2.623232 -0.702240 -2.633758"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.28577" upper="0.84374" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.81788" offset="-0.00931"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 -0.000000 0.030532" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.25244" upper="0.81298" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.76697" offset="0.00992"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.000000 -0.000000 0.018163" rpy="1.086962 0.564328 -0.112755"/>
  </joint>
</robot>
