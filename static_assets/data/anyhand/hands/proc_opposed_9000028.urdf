<?xml version="1.0"?>
<robot name="proc_opposed_9000028">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.031780" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016339" length="0.063560"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031780" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016339" length="0.063560"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031780"/><mass value="0.50000"/><inertia ixx="8.0798e-04" ixy="0" ixz="0" iyy="8.0798e-04" iyz="0" izz="8.0798e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.000411 0.012175 -0.010563" rpy="-2.313595 -0.251123 0.258099"/><geometry><box size="0.080845 0.074525 0.032248"/></geometry></visual>
    <collision><origin xyz="-0.000411 0.012175 -0.010563" rpy="-2.313595 -0.251123 0.258099"/><geometry><box size="0.080845 0.074525 0.032248"/></geometry></collision>
    <inertial><origin xyz="-0.000411 0.012175 -0.010563"/><mass value="0.30000"/><inertia ixx="1.9608e-04" ixy="0" ixz="0" iyy="1.9608e-04" iyz="0" izz="1.9608e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.010934" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018572 0.018572 0.021868"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.010934" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018572 0.018572 0.021868"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.010934"/><mass value="0.01000"/><inertia ixx="4.7820e-07" ixy="0" ixz="0" iyy="4.7820e-07" iyz="0" izz="4.7820e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.009813" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008543" length="0.019627"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009813" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008543" length="0.019627"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009813"/><mass value="0.01000"/><inertia ixx="1.5408e-06" ixy="0" ixz="0" iyy="1.5408e-06" iyz="0" izz="1.5408e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.009379" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015600 0.015600 0.018758"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009379" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015600 0.015600 0.018758"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009379"/><mass value="0.01000"/><inertia ixx="3.5185e-07" ixy="0" ixz="0" iyy="3.5185e-07" iyz="0" izz="3.5185e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.012860 -0.002286 0.009774" rpy="-0.766051 0.589202 2.270523"/><geometry><box size="0.018572 0.018572 0.032628"/></geometry></visual>
    <collision><origin xyz="-0.012860 -0.002286 0.009774" rpy="-0.766051 0.589202 2.270523"/><geometry><box size="0.018572 0.018572 0.032628"/></geometry></collision>
    <inertial><origin xyz="-0.012860 -0.002286 0.009774"/><mass value="0.01000"/><inertia ixx="1.0646e-06" ixy="0" ixz="0" iyy="1.0646e-06" iyz="0" izz="1.0646e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012357" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008543" length="0.024714"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012357" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008543" length="0.024714"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012357"/><mass value="0.01000"/><inertia ixx="2.4430e-06" ixy="0" ixz="0" iyy="2.4430e-06" iyz="0" izz="2.4430e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.004661 -0.000480 0.003273" rpy="0.954806 -0.132584 1.561380"/><geometry><sphere radius="0.007800"/></geometry></visual>
    <collision><origin xyz="0.004661 -0.000480 0.003273" rpy="0.954806 -0.132584 1.561380"/><geometry><sphere radius="0.007800"/></geometry></collision>
    <inertial><origin xyz="0.004661 -0.000480 0.003273"/><mass value="0.01000"/><inertia ixx="2.4336e-07" ixy="0" ixz="0" iyy="2.4336e-07" iyz="0" izz="2.4336e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.028816" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018572 0.018572 0.057633"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.028816" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018572 0.018572 0.057633"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.028816"/><mass value="0.01000"/><inertia ixx="3.3215e-06" ixy="0" ixz="0" iyy="3.3215e-06" iyz="0" izz="3.3215e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.023872" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017086 0.017086 0.047745"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023872" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017086 0.017086 0.047745"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023872"/><mass value="0.01000"/><inertia ixx="2.2796e-06" ixy="0" ixz="0" iyy="2.2796e-06" iyz="0" izz="2.2796e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.016200 -0.009543 0.000103" rpy="-1.562293 -0.869235 -2.109639"/><geometry><cylinder radius="0.009286" length="0.037604"/></geometry></visual>
    <collision><origin xyz="0.016200 -0.009543 0.000103" rpy="-1.562293 -0.869235 -2.109639"/><geometry><cylinder radius="0.009286" length="0.037604"/></geometry></collision>
    <inertial><origin xyz="0.016200 -0.009543 0.000103"/><mass value="0.01000"/><inertia ixx="5.6564e-06" ixy="0" ixz="0" iyy="5.6564e-06" iyz="0" izz="5.6564e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.015647 -0.003311 0.003505" rpy="0.264686 -1.347137 2.661913"/><geometry><cylinder radius="0.008543" length="0.032747"/></geometry></visual>
    <collision><origin xyz="0.015647 -0.003311 0.003505" rpy="0.264686 -1.347137 2.661913"/><geometry><cylinder radius="0.008543" length="0.032747"/></geometry></collision>
    <inertial><origin xyz="0.015647 -0.003311 0.003505"/><mass value="0.01000"/><inertia ixx="4.2894e-06" ixy="0" ixz="0" iyy="4.2894e-06" iyz="0" izz="4.2894e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.856149 -0.025508 -1.928067"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.018143 0.011603 -0.052371" rpy="-2.540504 -0.251123 0.258099"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91568" upper="0.25537" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.021868" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.97841" upper="0.12163" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.019627" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03576" upper="-0.27319" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.60231" offset="-0.39645"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.018758" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.032687 0.025021 -0.038884" rpy="1.769256 -0.662726 -2.435706"/>
    <axis xyz="0.535418 -0.636024 0.555698"/>
    <limit lower="-0.87430" upper="0.49323" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.025720 -0.004572 0.019549" rpy="-0.766051 0.589202 2.270523"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79703" upper="-0.06933" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.024714" rpy="-0.145740 -0.953500 -1.554671"/>
    <axis xyz="-0.009334 -0.991180 -0.132196"/>
    <limit lower="-1.15564" upper="-0.35290" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="0.96570" offset="-0.33595"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.009322 -0.000961 0.006547" rpy="0.954806 -0.132584 1.561380"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.034907 0.040722 -0.018157" rpy="2.242439 0.251123 -2.883494"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.34557" upper="1.27419" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.057633" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.59055" upper="0.15547" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.01621" offset="-0.24570"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.047745" rpy="2.487672 -0.367918 -1.751051"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.015922 0.054140 -0.004670" rpy="-2.994998 0.777552 1.007156"/>
    <axis xyz="0.331188 0.553958 -0.763836"/>
    <limit lower="-1.13698" upper="0.44406" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.032400 -0.019086 0.000206" rpy="0.783366 0.003634 -0.233549"/>
    <axis xyz="-0.196767 0.102359 0.975092"/>
    <limit lower="-0.10118" upper="1.19882" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.031294 -0.006623 0.007010" rpy="0.264686 -1.347137 2.661913"/>
  </joint>
</robot>
