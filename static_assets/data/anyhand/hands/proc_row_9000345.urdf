<?xml version="1.0"?>
<robot name="proc_row_9000345">
  <link name="post">
    <visual><origin xyz="-0.036380 0.059116 -0.040553" rpy="-2.105825 -0.145945 0.637648"/><geometry><cylinder radius="0.016181" length="0.160782"/></geometry></visual>
    <collision><origin xyz="-0.036380 0.059116 -0.040553" rpy="-2.105825 -0.145945 0.637648"/><geometry><cylinder radius="0.016181" length="0.160782"/></geometry></collision>
    <inertial><origin xyz="-0.036380 0.059116 -0.040553"/><mass value="0.50000"/><inertia ixx="5.1701e-03" ixy="0" ixz="0" iyy="5.1701e-03" iyz="0" izz="5.1701e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.016283 -0.015447 0.025614" rpy="0.719091 0.027793 0.779996"/><geometry><box size="0.097659 0.031566 0.068113"/></geometry></visual>
    <collision><origin xyz="0.016283 -0.015447 0.025614" rpy="0.719091 0.027793 0.779996"/><geometry><box size="0.097659 0.031566 0.068113"/></geometry></collision>
    <inertial><origin xyz="0.016283 -0.015447 0.025614"/><mass value="0.30000"/><inertia ixx="2.8612e-04" ixy="0" ixz="0" iyy="2.8612e-04" iyz="0" izz="2.8612e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010224"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010224"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0907e-07" ixy="0" ixz="0" iyy="2.0907e-07" iyz="0" izz="2.0907e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.026513" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010224" length="0.053026"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026513" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010224" length="0.053026"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026513"/><mass value="0.01000"/><inertia ixx="1.1247e-05" ixy="0" ixz="0" iyy="1.1247e-05" iyz="0" izz="1.1247e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.010210 -0.004080 -0.008155" rpy="-2.248451 -0.316975 2.196701"/><geometry><sphere radius="0.013690"/></geometry></visual>
    <collision><origin xyz="-0.010210 -0.004080 -0.008155" rpy="-2.248451 -0.316975 2.196701"/><geometry><sphere radius="0.013690"/></geometry></collision>
    <inertial><origin xyz="-0.010210 -0.004080 -0.008155"/><mass value="0.01000"/><inertia ixx="7.4963e-07" ixy="0" ixz="0" iyy="7.4963e-07" iyz="0" izz="7.4963e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.526832 0.217398 -1.274151"/><geometry><sphere radius="0.009295"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.526832 0.217398 -1.274151"/><geometry><sphere radius="0.009295"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7279e-07" ixy="0" ixz="0" iyy="1.7279e-07" iyz="0" izz="1.7279e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.009548 -0.003315 0.022555" rpy="-0.391378 -0.160066 1.536356"/><geometry><cylinder radius="0.009295" length="0.049432"/></geometry></visual>
    <collision><origin xyz="-0.009548 -0.003315 0.022555" rpy="-0.391378 -0.160066 1.536356"/><geometry><cylinder radius="0.009295" length="0.049432"/></geometry></collision>
    <inertial><origin xyz="-0.009548 -0.003315 0.022555"/><mass value="0.01000"/><inertia ixx="9.7740e-06" ixy="0" ixz="0" iyy="9.7740e-06" iyz="0" izz="9.7740e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.020080" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017103 0.017103 0.040159"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020080" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017103 0.017103 0.040159"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020080"/><mass value="0.01000"/><inertia ixx="1.6127e-06" ixy="0" ixz="0" iyy="1.6127e-06" iyz="0" izz="1.6127e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.450071 -0.380390 1.580453"/><geometry><sphere radius="0.009295"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.450071 -0.380390 1.580453"/><geometry><sphere radius="0.009295"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7279e-07" ixy="0" ixz="0" iyy="1.7279e-07" iyz="0" izz="1.7279e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.035533" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009295" length="0.071067"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.035533" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009295" length="0.071067"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.035533"/><mass value="0.01000"/><inertia ixx="2.0202e-05" ixy="0" ixz="0" iyy="2.0202e-05" iyz="0" izz="2.0202e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.003131 -0.007447 0.005460" rpy="-0.849890 -0.557854 2.308189"/><geometry><box size="0.017103 0.017103 0.019501"/></geometry></visual>
    <collision><origin xyz="-0.003131 -0.007447 0.005460" rpy="-0.849890 -0.557854 2.308189"/><geometry><box size="0.017103 0.017103 0.019501"/></geometry></collision>
    <inertial><origin xyz="-0.003131 -0.007447 0.005460"/><mass value="0.01000"/><inertia ixx="3.8029e-07" ixy="0" ixz="0" iyy="3.8029e-07" iyz="0" izz="3.8029e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003950" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007901"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003950" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007901"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003950"/><mass value="0.00400"/><inertia ixx="9.9872e-08" ixy="0" ixz="0" iyy="9.9872e-08" iyz="0" izz="9.9872e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.016304 -0.019926 -0.008421" rpy="-1.073632 -0.879838 0.318031"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.006126 -0.058510 -0.006738" rpy="-1.980433 -0.609468 3.031455"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.72560" upper="0.72560" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.09355" upper="0.04005" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.053026" rpy="-2.677749 0.841807 2.560130"/>
    <axis xyz="0.556647 -0.770060 -0.311693"/>
    <limit lower="-1.20792" upper="-0.08859" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.020421 -0.008159 -0.016311" rpy="-2.248451 -0.316975 2.196701"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.017964 -0.061393 0.057135" rpy="-0.043528 -0.218335 2.098369"/>
    <axis xyz="-0.858350 -0.148966 -0.490962"/>
    <limit lower="-0.34662" upper="0.34662" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.470948 0.904216 -3.071351"/>
    <axis xyz="0.033993 0.986631 0.159384"/>
    <limit lower="-0.08691" upper="1.37120" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.019096 -0.006629 0.045110" rpy="-0.391378 -0.160066 1.536356"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.20623" upper="0.01802" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.040159" rpy="0.143406 0.440556 2.768144"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.060983 -0.013842 0.058465" rpy="-0.467903 1.164044 -0.876001"/>
    <axis xyz="0.901934 -0.152817 0.403934"/>
    <limit lower="-0.41663" upper="0.41663" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.450071 -0.380390 1.580453"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07367" upper="1.24062" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.071067" rpy="-0.938109 0.326920 -2.217211"/>
    <axis xyz="-0.570426 0.628001 0.529366"/>
    <limit lower="-0.16479" upper="0.86504" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.70748" offset="-0.06267"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="-0.006262 -0.014894 0.010921" rpy="-0.849890 -0.557854 2.308189"/>
  </joint>
</robot>
