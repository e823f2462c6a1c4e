<?xml version="1.0"?>
<robot name="proc_row_9000047">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.041873" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.095526 0.015423 0.083747"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041873" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.095526 0.015423 0.083747"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041873"/><mass value="0.30000"/><inertia ixx="2.7376e-04" ixy="0" ixz="0" iyy="2.7376e-04" iyz="0" izz="2.7376e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.005502 -0.002627 0.003438" rpy="-0.294649 1.031774 -3.036014"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.005502 -0.002627 0.003438" rpy="-0.294649 1.031774 -3.036014"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.005502 -0.002627 0.003438"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.005602 -0.010183 -0.005758" rpy="-2.081044 -0.429867 -2.409504"/><geometry><box size="0.014626 0.014626 0.025941"/></geometry></visual>
    <collision><origin xyz="0.005602 -0.010183 -0.005758" rpy="-2.081044 -0.429867 -2.409504"/><geometry><box size="0.014626 0.014626 0.025941"/></geometry></collision>
    <inertial><origin xyz="0.005602 -0.010183 -0.005758"/><mass value="0.01000"/><inertia ixx="6.7294e-07" ixy="0" ixz="0" iyy="6.7294e-07" iyz="0" izz="6.7294e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.011038 -0.001816 0.000099" rpy="1.561294 0.381300 -1.411263"/><geometry><cylinder radius="0.006728" length="0.022373"/></geometry></visual>
    <collision><origin xyz="-0.011038 -0.001816 0.000099" rpy="1.561294 0.381300 -1.411263"/><geometry><cylinder radius="0.006728" length="0.022373"/></geometry></collision>
    <inertial><origin xyz="-0.011038 -0.001816 0.000099"/><mass value="0.01000"/><inertia ixx="2.0022e-06" ixy="0" ixz="0" iyy="2.0022e-06" iyz="0" izz="2.0022e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.003765 -0.010334 -0.001192" rpy="1.756987 -0.949569 0.197372"/><geometry><cylinder radius="0.006143" length="0.022127"/></geometry></visual>
    <collision><origin xyz="0.003765 -0.010334 -0.001192" rpy="1.756987 -0.949569 0.197372"/><geometry><cylinder radius="0.006143" length="0.022127"/></geometry></collision>
    <inertial><origin xyz="0.003765 -0.010334 -0.001192"/><mass value="0.01000"/><inertia ixx="1.9583e-06" ixy="0" ixz="0" iyy="1.9583e-06" iyz="0" izz="1.9583e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.021598 -0.007878 -0.000143" rpy="1.621445 1.447852 -1.170763"/><geometry><cylinder radius="0.006648" length="0.045980"/></geometry></visual>
    <collision><origin xyz="-0.021598 -0.007878 -0.000143" rpy="1.621445 1.447852 -1.170763"/><geometry><cylinder radius="0.006648" length="0.045980"/></geometry></collision>
    <inertial><origin xyz="-0.021598 -0.007878 -0.000143"/><mass value="0.01000"/><inertia ixx="8.4566e-06" ixy="0" ixz="0" iyy="8.4566e-06" iyz="0" izz="8.4566e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017139" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006116" length="0.034279"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017139" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006116" length="0.034279"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017139"/><mass value="0.01000"/><inertia ixx="4.7002e-06" ixy="0" ixz="0" iyy="4.7002e-06" iyz="0" izz="4.7002e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.003847" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005585" length="0.007694"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003847" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005585" length="0.007694"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003847"/><mass value="0.01000"/><inertia ixx="2.3677e-07" ixy="0" ixz="0" iyy="2.3677e-07" iyz="0" izz="2.3677e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.078939 -0.057072 -0.066527" rpy="2.547888 -0.308794 -0.973815"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.007712 0.025124" rpy="1.411073 0.356164 -2.146730"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="0.043955 0.020665 0.023541" rpy="-1.217629 0.364239 1.140743"/>
    <axis xyz="-0.676112 -0.607612 0.416750"/>
    <limit lower="-0.03893" upper="1.23410" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.011204 -0.020366 -0.011517" rpy="-3.119691 -0.461365 2.256089"/>
    <axis xyz="0.147448 -0.916395 -0.372127"/>
    <limit lower="-0.18557" upper="1.22525" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.022075 -0.003632 0.000197" rpy="-1.013324 1.126653 -2.352850"/>
    <axis xyz="-0.570734 -0.114133 -0.813165"/>
    <limit lower="-0.93480" upper="0.12035" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.007530 -0.020669 -0.002384" rpy="1.756987 -0.949569 0.197372"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.016073 0.065772 0.005414" rpy="-0.457611 0.085128 -1.579979"/>
    <axis xyz="-0.047760 0.112953 0.992452"/>
    <limit lower="-0.79908" upper="0.11378" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.043195 -0.015756 -0.000285" rpy="1.621445 1.447852 -1.170763"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.26506" upper="-0.00731" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.034279" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79005" upper="-0.05377" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.007694" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
