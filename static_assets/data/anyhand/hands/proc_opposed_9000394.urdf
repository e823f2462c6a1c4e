<?xml version="1.0"?>
<robot name="proc_opposed_9000394">
  <link name="palm">
    <visual><origin xyz="0.011855 -0.005162 -0.000779" rpy="-1.698402 1.078721 -2.094024"/><geometry><box size="0.064315 0.087967 0.025907"/></geometry></visual>
    <collision><origin xyz="0.011855 -0.005162 -0.000779" rpy="-1.698402 1.078721 -2.094024"/><geometry><box size="0.064315 0.087967 0.025907"/></geometry></collision>
    <inertial><origin xyz="0.011855 -0.005162 -0.000779"/><mass value="0.30000"/><inertia ixx="2.3215e-04" ixy="0" ixz="0" iyy="2.3215e-04" iyz="0" izz="2.3215e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.020706" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008759" length="0.041412"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020706" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008759" length="0.041412"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020706"/><mass value="0.01000"/><inertia ixx="6.8599e-06" ixy="0" ixz="0" iyy="6.8599e-06" iyz="0" izz="6.8599e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011310" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008058" length="0.022619"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011310" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008058" length="0.022619"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011310"/><mass value="0.01000"/><inertia ixx="2.0465e-06" ixy="0" ixz="0" iyy="2.0465e-06" iyz="0" izz="2.0465e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.005675" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007358"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005675" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007358"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005675"/><mass value="0.01000"/><inertia ixx="2.1654e-07" ixy="0" ixz="0" iyy="2.1654e-07" iyz="0" izz="2.1654e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.016897 0.009893 0.006102" rpy="1.229976 -0.473130 -1.940249"/><geometry><box size="0.017518 0.017518 0.041018"/></geometry></visual>
    <collision><origin xyz="-0.016897 0.009893 0.006102" rpy="1.229976 -0.473130 -1.940249"/><geometry><box size="0.017518 0.017518 0.041018"/></geometry></collision>
    <inertial><origin xyz="-0.016897 0.009893 0.006102"/><mass value="0.01000"/><inertia ixx="1.6825e-06" ixy="0" ixz="0" iyy="1.6825e-06" iyz="0" izz="1.6825e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.007729" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016117 0.016117 0.015458"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007729" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016117 0.016117 0.015458"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007729"/><mass value="0.01000"/><inertia ixx="2.5975e-07" ixy="0" ixz="0" iyy="2.5975e-07" iyz="0" izz="2.5975e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.006246" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007358" length="0.012492"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006246" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007358" length="0.012492"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006246"/><mass value="0.01000"/><inertia ixx="6.2418e-07" ixy="0" ixz="0" iyy="6.2418e-07" iyz="0" izz="6.2418e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.006242" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006657"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006242" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006657"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006242"/><mass value="0.01000"/><inertia ixx="1.7726e-07" ixy="0" ixz="0" iyy="1.7726e-07" iyz="0" izz="1.7726e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.019752" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008759" length="0.039504"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019752" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008759" length="0.039504"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019752"/><mass value="0.01000"/><inertia ixx="6.2422e-06" ixy="0" ixz="0" iyy="6.2422e-06" iyz="0" izz="6.2422e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.013991 0.012422 -0.003137" rpy="-1.758582 0.482637 -0.932714"/><geometry><box size="0.016117 0.016117 0.037942"/></geometry></visual>
    <collision><origin xyz="0.013991 0.012422 -0.003137" rpy="-1.758582 0.482637 -0.932714"/><geometry><box size="0.016117 0.016117 0.037942"/></geometry></collision>
    <inertial><origin xyz="0.013991 0.012422 -0.003137"/><mass value="0.01000"/><inertia ixx="1.4396e-06" ixy="0" ixz="0" iyy="1.4396e-06" iyz="0" izz="1.4396e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.003723" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007445"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003723" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007445"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003723"/><mass value="0.00400"/><inertia ixx="8.8691e-08" ixy="0" ixz="0" iyy="8.8691e-08" iyz="0" izz="8.8691e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.050615" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017518 0.017518 0.101230"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.050615" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017518 0.017518 0.101230"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.050615"/><mass value="0.01000"/><inertia ixx="1.0248e-05" ixy="0" ixz="0" iyy="1.0248e-05" iyz="0" izz="1.0248e-05"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.048334 0.018958 0.000260" rpy="-1.831495 1.078721 -2.094024"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.25600" upper="1.12992" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.041412" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82267" upper="-0.09908" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.022619" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08811" upper="0.89825" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.039175 0.003081 -0.033934" rpy="2.533790 -0.124060 2.148241"/>
    <axis xyz="-0.321436 -0.830084 0.455674"/>
    <limit lower="-0.25600" upper="1.12992" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.033794 0.019786 0.012204" rpy="1.229976 -0.473130 -1.940249"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78312" upper="-0.08272" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.015458" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80311" upper="-0.03089" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.012492" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66130" upper="-0.05551" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.027940 -0.032301 0.029524" rpy="1.463233 -1.078721 1.047568"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.12992" upper="0.25600" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.039504" rpy="1.818166 -0.829374 -0.674108"/>
    <axis xyz="0.527617 -0.711489 -0.464117"/>
    <limit lower="0.09425" upper="1.38243" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.027983 0.024844 -0.006274" rpy="-1.758582 0.482637 -0.932714"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.018781 -0.048178 -0.004669" rpy="1.516354 -1.078721 1.047568"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.25600" upper="1.12992" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.101230" rpy="-0.881226 -0.925635 1.844813"/>
  </joint>
</robot>
