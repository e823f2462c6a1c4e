<?xml version="1.0"?>
<robot name="proc_circle_9000225">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015375" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081663 0.081663 0.030750"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015375" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081663 0.081663 0.030750"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015375"/><mass value="0.30000"/><inertia ixx="2.0006e-04" ixy="0" ixz="0" iyy="2.0006e-04" iyz="0" izz="2.0006e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017146" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010487" length="0.034291"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017146" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010487" length="0.034291"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017146"/><mass value="0.01000"/><inertia ixx="4.7035e-06" ixy="0" ixz="0" iyy="4.7035e-06" iyz="0" izz="4.7035e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012318" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019296 0.019296 0.024636"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012318" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019296 0.019296 0.024636"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012318"/><mass value="0.01000"/><inertia ixx="6.0691e-07" ixy="0" ixz="0" iyy="6.0691e-07" iyz="0" izz="6.0691e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.003620 -0.006793 0.000175" rpy="-1.538143 0.801156 -2.628532"/><geometry><cylinder radius="0.008809" length="0.015398"/></geometry></visual>
    <collision><origin xyz="0.003620 -0.006793 0.000175" rpy="-1.538143 0.801156 -2.628532"/><geometry><cylinder radius="0.008809" length="0.015398"/></geometry></collision>
    <inertial><origin xyz="0.003620 -0.006793 0.000175"/><mass value="0.01000"/><inertia ixx="9.4836e-07" ixy="0" ixz="0" iyy="9.4836e-07" iyz="0" izz="9.4836e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 -0.000000 0.007486" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015940 0.015940 0.014973"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007486" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015940 0.015940 0.014973"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007486"/><mass value="0.01000"/><inertia ixx="2.5409e-07" ixy="0" ixz="0" iyy="2.5409e-07" iyz="0" izz="2.5409e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.019243" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020974 0.020974 0.038487"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.019243" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.020974 0.020974 0.038487"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.019243"/><mass value="0.01000"/><inertia ixx="1.4812e-06" ixy="0" ixz="0" iyy="1.4812e-06" iyz="0" izz="1.4812e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.011108 -0.005673 0.012555" rpy="0.641247 -0.483639 1.655715"/><geometry><cylinder radius="0.009648" length="0.035395"/></geometry></visual>
    <collision><origin xyz="0.011108 -0.005673 0.012555" rpy="0.641247 -0.483639 1.655715"/><geometry><cylinder radius="0.009648" length="0.035395"/></geometry></collision>
    <inertial><origin xyz="0.011108 -0.005673 0.012555"/><mass value="0.01000"/><inertia ixx="5.0112e-06" ixy="0" ixz="0" iyy="5.0112e-06" iyz="0" izz="5.0112e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.001407 -0.008975 -0.000827" rpy="-1.681457 -0.608078 3.049458"/><geometry><box size="0.017618 0.017618 0.018244"/></geometry></visual>
    <collision><origin xyz="-0.001407 -0.008975 -0.000827" rpy="-1.681457 -0.608078 3.049458"/><geometry><box size="0.017618 0.017618 0.018244"/></geometry></collision>
    <inertial><origin xyz="-0.001407 -0.008975 -0.000827"/><mass value="0.01000"/><inertia ixx="3.3284e-07" ixy="0" ixz="0" iyy="3.3284e-07" iyz="0" izz="3.3284e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.006946 0.023332 0.043237" rpy="-0.010104 0.000000 0.289349"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.75392" upper="0.32312" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.034291" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.08722" upper="0.77346" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.024636" rpy="-1.545053 -0.489469 2.328064"/>
    <axis xyz="-0.606280 -0.341568 -0.718161"/>
    <limit lower="-0.06857" upper="0.80749" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.007239 -0.013585 0.000350" rpy="-1.538143 0.801156 -2.628532"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.15908" upper="0.93058" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="1.12967" offset="-0.03162"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.014973" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.011801 -0.021293 0.043237" rpy="-0.238728 -0.000000 -2.635516"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.16769" upper="0.35319" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.038487" rpy="-0.424379 -0.678524 -1.667400"/>
    <axis xyz="-0.075089 0.882119 0.465004"/>
    <limit lower="0.00128" upper="0.81173" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.022215 -0.011346 0.025111" rpy="-1.951091 0.900303 -0.882366"/>
    <axis xyz="-0.817266 0.075512 0.571291"/>
    <limit lower="0.03597" upper="1.16159" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.26550" offset="0.08434"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.002814 -0.017949 -0.001654" rpy="-1.681457 -0.608078 3.049458"/>
  </joint>
</robot>
