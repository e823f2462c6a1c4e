<?xml version="1.0"?>
<robot name="proc_row_9000531">
  <link name="post">
    <visual><origin xyz="-0.051962 -0.033832 0.096232" rpy="0.227029 0.530112 -2.135891"/><geometry><cylinder radius="0.018965" length="0.228957"/></geometry></visual>
    <collision><origin xyz="-0.051962 -0.033832 0.096232" rpy="0.227029 0.530112 -2.135891"/><geometry><cylinder radius="0.018965" length="0.228957"/></geometry></collision>
    <inertial><origin xyz="-0.051962 -0.033832 0.096232"/><mass value="0.50000"/><inertia ixx="1.0484e-02" ixy="0" ixz="0" iyy="1.0484e-02" iyz="0" izz="1.0484e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.036567" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.063148 0.030651 0.073134"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036567" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.063148 0.030651 0.073134"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036567"/><mass value="0.30000"/><inertia ixx="1.6046e-04" ixy="0" ixz="0" iyy="1.6046e-04" iyz="0" izz="1.6046e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="2.817903 -0.108938 2.635698"/><geometry><sphere radius="0.008458"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="2.817903 -0.108938 2.635698"/><geometry><sphere radius="0.008458"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4309e-07" ixy="0" ixz="0" iyy="1.4309e-07" iyz="0" izz="1.4309e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.006077 0.008630 -0.014162" rpy="2.520874 -0.169479 -2.759713"/><geometry><box size="0.016917 0.016917 0.035324"/></geometry></visual>
    <collision><origin xyz="-0.006077 0.008630 -0.014162" rpy="2.520874 -0.169479 -2.759713"/><geometry><box size="0.016917 0.016917 0.035324"/></geometry></collision>
    <inertial><origin xyz="-0.006077 0.008630 -0.014162"/><mass value="0.01000"/><inertia ixx="1.2478e-06" ixy="0" ixz="0" iyy="1.2478e-06" iyz="0" izz="1.2478e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.007330 0.010630 -0.005589" rpy="2.150582 -0.759680 2.114250"/><geometry><box size="0.015564 0.015564 0.028139"/></geometry></visual>
    <collision><origin xyz="0.007330 0.010630 -0.005589" rpy="2.150582 -0.759680 2.114250"/><geometry><box size="0.015564 0.015564 0.028139"/></geometry></collision>
    <inertial><origin xyz="0.007330 0.010630 -0.005589"/><mass value="0.01000"/><inertia ixx="7.9182e-07" ixy="0" ixz="0" iyy="7.9182e-07" iyz="0" izz="7.9182e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.011792 -0.016729 0.012337" rpy="-0.644383 0.868856 -2.962111"/><geometry><box size="0.015379 0.015379 0.047796"/></geometry></visual>
    <collision><origin xyz="-0.011792 -0.016729 0.012337" rpy="-0.644383 0.868856 -2.962111"/><geometry><box size="0.015379 0.015379 0.047796"/></geometry></collision>
    <inertial><origin xyz="-0.011792 -0.016729 0.012337"/><mass value="0.01000"/><inertia ixx="2.2845e-06" ixy="0" ixz="0" iyy="2.2845e-06" iyz="0" izz="2.2845e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011588" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007074" length="0.023177"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011588" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007074" length="0.023177"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011588"/><mass value="0.01000"/><inertia ixx="2.1487e-06" ixy="0" ixz="0" iyy="2.1487e-06" iyz="0" izz="2.1487e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.003959 0.020082 0.003201" rpy="0.479642 1.395743 2.251398"/><geometry><box size="0.015379 0.015379 0.041435"/></geometry></visual>
    <collision><origin xyz="-0.003959 0.020082 0.003201" rpy="0.479642 1.395743 2.251398"/><geometry><box size="0.015379 0.015379 0.041435"/></geometry></collision>
    <inertial><origin xyz="-0.003959 0.020082 0.003201"/><mass value="0.01000"/><inertia ixx="1.7169e-06" ixy="0" ixz="0" iyy="1.7169e-06" iyz="0" izz="1.7169e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.016562" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014149 0.014149 0.033124"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016562" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014149 0.014149 0.033124"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016562"/><mass value="0.01000"/><inertia ixx="1.0972e-06" ixy="0" ixz="0" iyy="1.0972e-06" iyz="0" izz="1.0972e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003268" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006536"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003268" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006536"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003268"/><mass value="0.00400"/><inertia ixx="6.8353e-08" ixy="0" ixz="0" iyy="6.8353e-08" iyz="0" izz="6.8353e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.024581 -0.008436 -0.010303" rpy="1.797826 0.530112 -2.135891"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.028326 -0.030621 0.014236" rpy="-1.941888 0.511716 -1.139311"/>
    <axis xyz="-0.489674 -0.812557 -0.316182"/>
    <limit lower="-1.12787" upper="1.12787" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.256140 -0.158419 -0.825798"/>
    <axis xyz="-0.914671 -0.367326 0.168668"/>
    <limit lower="0.01861" upper="1.12455" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.012154 0.017259 -0.028323" rpy="-0.671228 0.041337 1.569767"/>
    <axis xyz="-0.374923 0.620596 0.688690"/>
    <limit lower="-0.04478" upper="1.10940" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.95320" offset="-0.01252"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.017896 0.000342 0.082823" rpy="-0.938236 0.518656 2.388358"/>
    <axis xyz="-0.635329 -0.115270 -0.763590"/>
    <limit lower="-0.09210" upper="1.58694" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.023584 -0.033459 0.024673" rpy="-0.644383 0.868856 -2.962111"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07549" upper="1.17551" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.023177" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.017896 -0.008908 0.082823" rpy="1.459967 0.197254 -1.673536"/>
    <axis xyz="0.109592 -0.135356 0.984717"/>
    <limit lower="-1.40461" upper="0.00049" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.007917 0.040165 0.006402" rpy="0.479642 1.395743 2.251398"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.36788" upper="0.11762" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.98605" offset="0.06713"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.033124" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
