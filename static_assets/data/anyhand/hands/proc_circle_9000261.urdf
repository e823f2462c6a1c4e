<?xml version="1.0"?>
<robot name="proc_circle_9000261">
  <link name="post">
    <visual><origin xyz="-0.029328 -0.009256 -0.011551" rpy="-1.931396 -0.083432 1.907927"/><geometry><cylinder radius="0.019351" length="0.065704"/></geometry></visual>
    <collision><origin xyz="-0.029328 -0.009256 -0.011551" rpy="-1.931396 -0.083432 1.907927"/><geometry><cylinder radius="0.019351" length="0.065704"/></geometry></collision>
    <inertial><origin xyz="-0.029328 -0.009256 -0.011551"/><mass value="0.50000"/><inertia ixx="8.6340e-04" ixy="0" ixz="0" iyy="8.6340e-04" iyz="0" izz="8.6340e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.009419 -0.005188 -0.013508" rpy="2.985772 -0.656786 -0.251601"/><geometry><cylinder radius="0.059257" length="0.034531"/></geometry></visual>
    <collision><origin xyz="0.009419 -0.005188 -0.013508" rpy="2.985772 -0.656786 -0.251601"/><geometry><cylinder radius="0.059257" length="0.034531"/></geometry></collision>
    <inertial><origin xyz="0.009419 -0.005188 -0.013508"/><mass value="0.30000"/><inertia ixx="4.2136e-04" ixy="0" ixz="0" iyy="4.2136e-04" iyz="0" izz="4.2136e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.006187 0.002873 -0.001571" rpy="-2.079868 1.092153 0.676090"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.006187 0.002873 -0.001571" rpy="-2.079868 1.092153 0.676090"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.006187 0.002873 -0.001571"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.064317 0.978574 -1.201735"/><geometry><sphere radius="0.007405"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.064317 0.978574 -1.201735"/><geometry><sphere radius="0.007405"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.0968e-07" ixy="0" ixz="0" iyy="1.0968e-07" iyz="0" izz="1.0968e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.003975 -0.007686 -0.003850" rpy="1.990530 -0.070744 0.445749"/><geometry><cylinder radius="0.007405" length="0.018942"/></geometry></visual>
    <collision><origin xyz="0.003975 -0.007686 -0.003850" rpy="1.990530 -0.070744 0.445749"/><geometry><cylinder radius="0.007405" length="0.018942"/></geometry></collision>
    <inertial><origin xyz="0.003975 -0.007686 -0.003850"/><mass value="0.01000"/><inertia ixx="1.4352e-06" ixy="0" ixz="0" iyy="1.4352e-06" iyz="0" izz="1.4352e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.008980 0.000016 0.001473" rpy="-1.206143 1.099748 1.896873"/><geometry><box size="0.013626 0.013626 0.018201"/></geometry></visual>
    <collision><origin xyz="-0.008980 0.000016 0.001473" rpy="-1.206143 1.099748 1.896873"/><geometry><box size="0.013626 0.013626 0.018201"/></geometry></collision>
    <inertial><origin xyz="-0.008980 0.000016 0.001473"/><mass value="0.01000"/><inertia ixx="3.3127e-07" ixy="0" ixz="0" iyy="3.3127e-07" iyz="0" izz="3.3127e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007067" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006220" length="0.014135"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007067" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006220" length="0.014135"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007067"/><mass value="0.01000"/><inertia ixx="7.9918e-07" ixy="0" ixz="0" iyy="7.9918e-07" iyz="0" izz="7.9918e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.005547" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005628" length="0.011094"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005547" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005628" length="0.011094"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005547"/><mass value="0.01000"/><inertia ixx="4.9226e-07" ixy="0" ixz="0" iyy="4.9226e-07" iyz="0" izz="4.9226e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007405"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007405"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0968e-07" ixy="0" ixz="0" iyy="1.0968e-07" iyz="0" izz="1.0968e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.032475" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007405" length="0.064951"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.032475" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007405" length="0.064951"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.032475"/><mass value="0.01000"/><inertia ixx="1.6874e-05" ixy="0" ixz="0" iyy="1.6874e-05" iyz="0" izz="1.6874e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003147" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006294"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003147" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006294"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003147"/><mass value="0.00400"/><inertia ixx="6.3393e-08" ixy="0" ixz="0" iyy="6.3393e-08" iyz="0" izz="6.3393e-08"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.931396 -0.083432 1.907927"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="0.366683 0.577046 -1.156049"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.354280 0.585609 0.012747"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.059134 0.022720 0.004437" rpy="0.304359 0.264644 0.849496"/>
    <axis xyz="0.358633 -0.749050 0.557052"/>
    <limit lower="-0.29480" upper="0.29480" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-1.951181 0.543549 -1.032464"/>
    <axis xyz="0.900031 0.430055 0.070685"/>
    <limit lower="-0.48612" upper="0.79905" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.007950 -0.015372 -0.007700" rpy="-2.146892 -0.332114 2.196108"/>
    <axis xyz="0.145372 -0.429907 0.891093"/>
    <limit lower="-0.75591" upper="0.06014" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.017961 0.000032 0.002946" rpy="-1.206143 1.099748 1.896873"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06492" upper="0.79388" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.014135" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.22506" upper="-0.05437" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="-1.24673" offset="-0.18530"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.011094" rpy="-1.549211 -0.756195 -0.656464"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.017779 -0.057135 0.021266" rpy="0.539083 -1.229168 1.840792"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.47689" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.26058" upper="0.42997" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.064951" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
</robot>
