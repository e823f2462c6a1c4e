<?xml version="1.0"?>
<robot name="proc_opposed_9000147">
  <link name="post">
    <visual><origin xyz="0.031058 0.030440 0.008901" rpy="-1.315630 -0.652743 -0.952586"/><geometry><cylinder radius="0.022113" length="0.088779"/></geometry></visual>
    <collision><origin xyz="0.031058 0.030440 0.008901" rpy="-1.315630 -0.652743 -0.952586"/><geometry><cylinder radius="0.022113" length="0.088779"/></geometry></collision>
    <inertial><origin xyz="0.031058 0.030440 0.008901"/><mass value="0.50000"/><inertia ixx="1.5763e-03" ixy="0" ixz="0" iyy="1.5763e-03" iyz="0" izz="1.5763e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.007048 0.002836 -0.013487" rpy="2.638655 0.105556 2.142587"/><geometry><box size="0.088697 0.079017 0.030959"/></geometry></visual>
    <collision><origin xyz="0.007048 0.002836 -0.013487" rpy="2.638655 0.105556 2.142587"/><geometry><box size="0.088697 0.079017 0.030959"/></geometry></collision>
    <inertial><origin xyz="0.007048 0.002836 -0.013487"/><mass value="0.30000"/><inertia ixx="2.3601e-04" ixy="0" ixz="0" iyy="2.3601e-04" iyz="0" izz="2.3601e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.021126" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017856 0.017856 0.042252"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.021126" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017856 0.017856 0.042252"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.021126"/><mass value="0.01000"/><inertia ixx="1.7853e-06" ixy="0" ixz="0" iyy="1.7853e-06" iyz="0" izz="1.7853e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.013392" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008214" length="0.026785"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013392" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008214" length="0.026785"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013392"/><mass value="0.01000"/><inertia ixx="2.8697e-06" ixy="0" ixz="0" iyy="2.8697e-06" iyz="0" izz="2.8697e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.004202 0.006050 -0.000851" rpy="-1.813141 1.071970 0.393348"/><geometry><box size="0.014999 0.014999 0.014830"/></geometry></visual>
    <collision><origin xyz="-0.004202 0.006050 -0.000851" rpy="-1.813141 1.071970 0.393348"/><geometry><box size="0.014999 0.014999 0.014830"/></geometry></collision>
    <inertial><origin xyz="-0.004202 0.006050 -0.000851"/><mass value="0.01000"/><inertia ixx="2.2496e-07" ixy="0" ixz="0" iyy="2.2496e-07" iyz="0" izz="2.2496e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.010523 0.008807 0.000871" rpy="1.498963 -0.489616 -2.233798"/><geometry><box size="0.017856 0.017856 0.027499"/></geometry></visual>
    <collision><origin xyz="-0.010523 0.008807 0.000871" rpy="1.498963 -0.489616 -2.233798"/><geometry><box size="0.017856 0.017856 0.027499"/></geometry></collision>
    <inertial><origin xyz="-0.010523 0.008807 0.000871"/><mass value="0.01000"/><inertia ixx="7.5621e-07" ixy="0" ixz="0" iyy="7.5621e-07" iyz="0" izz="7.5621e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012198" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008214" length="0.024395"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012198" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008214" length="0.024395"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012198"/><mass value="0.01000"/><inertia ixx="2.3805e-06" ixy="0" ixz="0" iyy="2.3805e-06" iyz="0" izz="2.3805e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.004041 0.005266 0.004549" rpy="0.200140 -0.955936 -2.468652"/><geometry><box size="0.014999 0.014999 0.016094"/></geometry></visual>
    <collision><origin xyz="0.004041 0.005266 0.004549" rpy="0.200140 -0.955936 -2.468652"/><geometry><box size="0.014999 0.014999 0.016094"/></geometry></collision>
    <inertial><origin xyz="0.004041 0.005266 0.004549"/><mass value="0.01000"/><inertia ixx="2.5902e-07" ixy="0" ixz="0" iyy="2.5902e-07" iyz="0" izz="2.5902e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.003015 -0.003149 0.000710" rpy="-1.403063 -0.275235 2.331921"/><geometry><sphere radius="0.006785"/></geometry></visual>
    <collision><origin xyz="-0.003015 -0.003149 0.000710" rpy="-1.403063 -0.275235 2.331921"/><geometry><sphere radius="0.006785"/></geometry></collision>
    <inertial><origin xyz="-0.003015 -0.003149 0.000710"/><mass value="0.01000"/><inertia ixx="1.8415e-07" ixy="0" ixz="0" iyy="1.8415e-07" iyz="0" izz="1.8415e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.001590 0.014761 -0.004956" rpy="-1.894702 0.100387 -0.140918"/><geometry><cylinder radius="0.008928" length="0.031304"/></geometry></visual>
    <collision><origin xyz="0.001590 0.014761 -0.004956" rpy="-1.894702 0.100387 -0.140918"/><geometry><cylinder radius="0.008928" length="0.031304"/></geometry></collision>
    <inertial><origin xyz="0.001590 0.014761 -0.004956"/><mass value="0.01000"/><inertia ixx="3.9197e-06" ixy="0" ixz="0" iyy="3.9197e-06" iyz="0" izz="3.9197e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.005853" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016427 0.016427 0.011706"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005853" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016427 0.016427 0.011706"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005853"/><mass value="0.01000"/><inertia ixx="2.6985e-07" ixy="0" ixz="0" iyy="2.6985e-07" iyz="0" izz="2.6985e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000685 0.004328 0.002518" rpy="-1.046325 -0.100555 -0.214940"/><geometry><cylinder radius="0.007499" length="0.010108"/></geometry></visual>
    <collision><origin xyz="0.000685 0.004328 0.002518" rpy="-1.046325 -0.100555 -0.214940"/><geometry><cylinder radius="0.007499" length="0.010108"/></geometry></collision>
    <inertial><origin xyz="0.000685 0.004328 0.002518"/><mass value="0.01000"/><inertia ixx="4.0868e-07" ixy="0" ixz="0" iyy="4.0868e-07" iyz="0" izz="4.0868e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.005052" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006785"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005052" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006785"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005052"/><mass value="0.01000"/><inertia ixx="1.8415e-07" ixy="0" ixz="0" iyy="1.8415e-07" iyz="0" izz="1.8415e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.023437" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008928" length="0.046875"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023437" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008928" length="0.046875"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023437"/><mass value="0.01000"/><inertia ixx="8.7890e-06" ixy="0" ixz="0" iyy="8.7890e-06" iyz="0" izz="8.7890e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.016322" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016427 0.016427 0.032643"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016322" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016427 0.016427 0.032643"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016322"/><mass value="0.01000"/><inertia ixx="1.0656e-06" ixy="0" ixz="0" iyy="1.0656e-06" iyz="0" izz="1.0656e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.004488 0.007053 0.007884" rpy="0.163221 0.801897 2.362722"/><geometry><box size="0.014999 0.014999 0.022983"/></geometry></visual>
    <collision><origin xyz="-0.004488 0.007053 0.007884" rpy="0.163221 0.801897 2.362722"/><geometry><box size="0.014999 0.014999 0.022983"/></geometry></collision>
    <inertial><origin xyz="-0.004488 0.007053 0.007884"/><mass value="0.01000"/><inertia ixx="5.2822e-07" ixy="0" ixz="0" iyy="5.2822e-07" iyz="0" izz="5.2822e-07"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.315630 -0.652743 -0.952586"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.130962 -1.284998 0.546270"/>
    <axis xyz="0.146460 -0.859718 0.489320"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.001919 -0.000006 0.000564" rpy="-2.215586 0.194958 -2.140149"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.054833 -0.004864 -0.020444" rpy="2.568323 0.105556 2.142587"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81678" upper="0.24391" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.042252" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05844" upper="0.82349" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.026785" rpy="1.710593 0.602526 -1.004750"/>
    <axis xyz="0.441861 0.183361 -0.878145"/>
    <limit lower="0.22480" upper="1.04523" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.94166" offset="0.21978"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.008405 0.012099 -0.001703" rpy="-2.738457 -0.797691 -2.970751"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.021016 0.047687 -0.027065" rpy="-0.747223 -1.091985 -1.191899"/>
    <axis xyz="0.543174 0.695552 -0.470287"/>
    <limit lower="-0.65030" upper="0.41209" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.021046 0.017613 0.001742" rpy="1.498963 -0.489616 -2.233798"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93330" upper="0.10330" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.024395" rpy="0.858321 -0.526036 2.119530"/>
    <axis xyz="-0.451088 -0.359540 0.816854"/>
    <limit lower="-0.19950" upper="0.71467" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.008081 0.010533 0.009099" rpy="0.709583 1.298524 -3.124017"/>
    <axis xyz="-0.663776 0.696808 0.271773"/>
    <limit lower="0.09364" upper="0.94532" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.82226" offset="0.30767"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.006031 -0.006298 0.001419" rpy="2.198120 -0.059789 3.137563"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.017124 -0.032340 -0.045926" rpy="-0.840265 -0.069325 -0.829361"/>
    <axis xyz="-0.985103 0.139745 0.100219"/>
    <limit lower="-0.85212" upper="0.41877" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.003179 0.029522 -0.009913" rpy="-1.894702 0.100387 -0.140918"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89099" upper="0.18592" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.011706" rpy="1.043887 -0.135927 0.194711"/>
    <axis xyz="-0.972054 0.212212 -0.100385"/>
    <limit lower="-0.72086" upper="-0.02644" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.001370 0.008656 0.005036" rpy="-1.046325 -0.100555 -0.214940"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04670" upper="0.85170" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.010103" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.016692 0.020211 -0.052547" rpy="-2.672968 -0.105556 -0.999005"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18350" upper="0.92531" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.046875" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19166" upper="1.00521" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.032643" rpy="0.729828 0.401217 -2.138352"/>
    <axis xyz="0.494882 -0.488463 0.718676"/>
    <limit lower="-1.09946" upper="0.09344" effort="2" velocity="4"/>
  </joint>
</robot>
