<?xml version="1.0"?>
<robot name="proc_circle_9000245">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.045039" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023405" length="0.090077"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.045039" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023405" length="0.090077"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.045039"/><mass value="0.50000"/><inertia ixx="1.6228e-03" ixy="0" ixz="0" iyy="1.6228e-03" iyz="0" izz="1.6228e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.013714 -0.008472 0.014074" rpy="0.487743 0.730995 -1.916744"/><geometry><box size="0.109704 0.109704 0.042799"/></geometry></visual>
    <collision><origin xyz="-0.013714 -0.008472 0.014074" rpy="0.487743 0.730995 -1.916744"/><geometry><box size="0.109704 0.109704 0.042799"/></geometry></collision>
    <inertial><origin xyz="-0.013714 -0.008472 0.014074"/><mass value="0.30000"/><inertia ixx="3.6105e-04" ixy="0" ixz="0" iyy="3.6105e-04" iyz="0" izz="3.6105e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.041391" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021644 0.021644 0.082782"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.041391" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021644 0.021644 0.082782"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.041391"/><mass value="0.01000"/><inertia ixx="6.8529e-06" ixy="0" ixz="0" iyy="6.8529e-06" iyz="0" izz="6.8529e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016421" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010822" length="0.032843"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016421" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010822" length="0.032843"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016421"/><mass value="0.01000"/><inertia ixx="4.3146e-06" ixy="0" ixz="0" iyy="4.3146e-06" iyz="0" izz="4.3146e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012698" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009956" length="0.025396"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012698" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009956" length="0.025396"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012698"/><mass value="0.01000"/><inertia ixx="2.5798e-06" ixy="0" ixz="0" iyy="2.5798e-06" iyz="0" izz="2.5798e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.012375" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009091" length="0.024751"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012375" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009091" length="0.024751"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012375"/><mass value="0.01000"/><inertia ixx="2.4504e-06" ixy="0" ixz="0" iyy="2.4504e-06" iyz="0" izz="2.4504e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.008123" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008225" length="0.016246"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.008123" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008225" length="0.016246"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.008123"/><mass value="0.01000"/><inertia ixx="1.0557e-06" ixy="0" ixz="0" iyy="1.0557e-06" iyz="0" izz="1.0557e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.021180" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.021644 0.021644 0.042360"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021180" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.021644 0.021644 0.042360"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021180"/><mass value="0.01000"/><inertia ixx="1.7944e-06" ixy="0" ixz="0" iyy="1.7944e-06" iyz="0" izz="1.7944e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.020477" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009956" length="0.040954"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020477" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009956" length="0.040954"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020477"/><mass value="0.01000"/><inertia ixx="6.7090e-06" ixy="0" ixz="0" iyy="6.7090e-06" iyz="0" izz="6.7090e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.028957" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.021644 0.021644 0.057914"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.028957" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.021644 0.021644 0.057914"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.028957"/><mass value="0.01000"/><inertia ixx="3.3541e-06" ixy="0" ixz="0" iyy="3.3541e-06" iyz="0" izz="3.3541e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.020704" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009956" length="0.041408"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.020704" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009956" length="0.041408"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.020704"/><mass value="0.01000"/><inertia ixx="6.8585e-06" ixy="0" ixz="0" iyy="6.8585e-06" iyz="0" izz="6.8585e-06"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022979" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010822" length="0.045958"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022979" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010822" length="0.045958"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022979"/><mass value="0.01000"/><inertia ixx="8.4486e-06" ixy="0" ixz="0" iyy="8.4486e-06" iyz="0" izz="8.4486e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013167" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009956" length="0.026335"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013167" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009956" length="0.026335"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013167"/><mass value="0.01000"/><inertia ixx="2.7741e-06" ixy="0" ixz="0" iyy="2.7741e-06" iyz="0" izz="2.7741e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.001775 0.012075 0.001727" rpy="1.092543 1.261405 2.536954"/><geometry><box size="0.018181 0.018181 0.024652"/></geometry></visual>
    <collision><origin xyz="0.001775 0.012075 0.001727" rpy="1.092543 1.261405 2.536954"/><geometry><box size="0.018181 0.018181 0.024652"/></geometry></collision>
    <inertial><origin xyz="0.001775 0.012075 0.001727"/><mass value="0.01000"/><inertia ixx="6.0773e-07" ixy="0" ixz="0" iyy="6.0773e-07" iyz="0" izz="6.0773e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="-0.001330 0.001909 -0.002753" rpy="-2.824438 0.636890 -0.457838"/><geometry><cylinder radius="0.008225" length="0.007209"/></geometry></visual>
    <collision><origin xyz="-0.001330 0.001909 -0.002753" rpy="-2.824438 0.636890 -0.457838"/><geometry><cylinder radius="0.008225" length="0.007209"/></geometry></collision>
    <inertial><origin xyz="-0.001330 0.001909 -0.002753"/><mass value="0.01000"/><inertia ixx="2.7060e-07" ixy="0" ixz="0" iyy="2.7060e-07" iyz="0" izz="2.7060e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.274149 0.854803 0.565967"/>
    <axis xyz="0.554020 -0.138852 -0.820842"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.408746 0.962884 -0.245567"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="2.599725 -0.695606 2.806496"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.348712 0.356400 2.455266"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.046856 0.012889 0.046673" rpy="0.189864 -0.782424 0.033615"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-1.04017" upper="0.46917" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.064437 -0.015011 0.012747" rpy="-0.956436 -0.431115 1.710931"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.51675" upper="0.39082" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.032843" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10278" upper="0.64263" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.025396" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.57690" upper="0.02310" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.024751" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14245" upper="0.62087" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.016246" rpy="-1.943668 -0.204654 0.674651"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.040148 -0.052274 0.013982" rpy="-0.885802 0.481290 2.597669"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.57400" upper="0.33483" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.042360" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.49388" upper="0.06796" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.012072 -0.051392 0.041870" rpy="0.141928 0.833571 -2.309994"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.47332" upper="1.08930" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.057914" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.04400" upper="0.58115" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.97602" offset="0.06918"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.011294 -0.014532 0.064817" rpy="0.547857 0.127647 -1.129690"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75332" upper="0.32134" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.000000 0.000000 0.045958" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86246" upper="0.03662" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.026335" rpy="1.428712 -0.144530 -1.826717"/>
    <axis xyz="0.250497 -0.173086 0.952519"/>
    <limit lower="-0.61263" upper="0.12707" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="0.003551 0.024149 0.003455" rpy="0.481124 1.113189 -0.735729"/>
    <axis xyz="0.721151 -0.355354 -0.594698"/>
    <limit lower="-0.17654" upper="0.66949" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_tip"/>
    <origin xyz="-0.002660 0.003817 -0.005507" rpy="-2.824438 0.636890 -0.457838"/>
  </joint>
</robot>
