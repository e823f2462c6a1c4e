<?xml version="1.0"?>
<robot name="proc_circle_9000208">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.015306" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.055226" length="0.030611"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015306" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.055226" length="0.030611"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015306"/><mass value="0.30000"/><inertia ixx="3.6600e-04" ixy="0" ixz="0" iyy="3.6600e-04" iyz="0" izz="3.6600e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.890753 -0.414316 -3.098421"/><geometry><sphere radius="0.007517"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.890753 -0.414316 -3.098421"/><geometry><sphere radius="0.007517"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1302e-07" ixy="0" ixz="0" iyy="1.1302e-07" iyz="0" izz="1.1302e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000907 -0.000274 0.019127" rpy="-0.015425 0.047000 -0.610415"/><geometry><box size="0.015035 0.015035 0.038302"/></geometry></visual>
    <collision><origin xyz="0.000907 -0.000274 0.019127" rpy="-0.015425 0.047000 -0.610415"/><geometry><box size="0.015035 0.015035 0.038302"/></geometry></collision>
    <inertial><origin xyz="0.000907 -0.000274 0.019127"/><mass value="0.01000"/><inertia ixx="1.4670e-06" ixy="0" ixz="0" iyy="1.4670e-06" iyz="0" izz="1.4670e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.003428 -0.006696 -0.009231" rpy="2.708908 0.547412 0.371782"/><geometry><sphere radius="0.011908"/></geometry></visual>
    <collision><origin xyz="-0.003428 -0.006696 -0.009231" rpy="2.708908 0.547412 0.371782"/><geometry><sphere radius="0.011908"/></geometry></collision>
    <inertial><origin xyz="-0.003428 -0.006696 -0.009231"/><mass value="0.01000"/><inertia ixx="5.6716e-07" ixy="0" ixz="0" iyy="5.6716e-07" iyz="0" izz="5.6716e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003195" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006390"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003195" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006390"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003195"/><mass value="0.00400"/><inertia ixx="6.5328e-08" ixy="0" ixz="0" iyy="6.5328e-08" iyz="0" izz="6.5328e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.713976 -0.259364 -2.322020"/><geometry><sphere radius="0.007517"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.713976 -0.259364 -2.322020"/><geometry><sphere radius="0.007517"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1302e-07" ixy="0" ixz="0" iyy="1.1302e-07" iyz="0" izz="1.1302e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.006098 -0.025472 0.034867" rpy="0.095459 0.638155 -1.646393"/><geometry><cylinder radius="0.007517" length="0.087217"/></geometry></visual>
    <collision><origin xyz="-0.006098 -0.025472 0.034867" rpy="0.095459 0.638155 -1.646393"/><geometry><cylinder radius="0.007517" length="0.087217"/></geometry></collision>
    <inertial><origin xyz="-0.006098 -0.025472 0.034867"/><mass value="0.01000"/><inertia ixx="3.0428e-05" ixy="0" ixz="0" iyy="3.0428e-05" iyz="0" izz="3.0428e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.008240" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006916" length="0.016479"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008240" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006916" length="0.016479"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008240"/><mass value="0.01000"/><inertia ixx="1.0863e-06" ixy="0" ixz="0" iyy="1.0863e-06" iyz="0" izz="1.0863e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003195" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006390"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003195" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.006390"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003195"/><mass value="0.00400"/><inertia ixx="6.5328e-08" ixy="0" ixz="0" iyy="6.5328e-08" iyz="0" izz="6.5328e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="1.063548 0.940071 -3.107430"/><geometry><sphere radius="0.007517"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="1.063548 0.940071 -3.107430"/><geometry><sphere radius="0.007517"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1302e-07" ixy="0" ixz="0" iyy="1.1302e-07" iyz="0" izz="1.1302e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.018650" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007517" length="0.037301"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018650" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007517" length="0.037301"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018650"/><mass value="0.01000"/><inertia ixx="5.5653e-06" ixy="0" ixz="0" iyy="5.5653e-06" iyz="0" izz="5.5653e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.017426" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013832 0.013832 0.034853"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017426" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013832 0.013832 0.034853"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017426"/><mass value="0.01000"/><inertia ixx="1.2147e-06" ixy="0" ixz="0" iyy="1.2147e-06" iyz="0" izz="1.2147e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007517"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007517"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1302e-07" ixy="0" ixz="0" iyy="1.1302e-07" iyz="0" izz="1.1302e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024754" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.015035 0.015035 0.049508"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024754" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.015035 0.015035 0.049508"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024754"/><mass value="0.01000"/><inertia ixx="2.4511e-06" ixy="0" ixz="0" iyy="2.4511e-06" iyz="0" izz="2.4511e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012071" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.013832 0.013832 0.024141"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012071" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.013832 0.013832 0.024141"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012071"/><mass value="0.01000"/><inertia ixx="5.8280e-07" ixy="0" ixz="0" iyy="5.8280e-07" iyz="0" izz="5.8280e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.005032 -0.009122 -0.002487" rpy="-1.806920 0.122179 2.608179"/><geometry><cylinder radius="0.006315" length="0.021422"/></geometry></visual>
    <collision><origin xyz="-0.005032 -0.009122 -0.002487" rpy="-1.806920 0.122179 2.608179"/><geometry><cylinder radius="0.006315" length="0.021422"/></geometry></collision>
    <inertial><origin xyz="-0.005032 -0.009122 -0.002487"/><mass value="0.01000"/><inertia ixx="1.8355e-06" ixy="0" ixz="0" iyy="1.8355e-06" iyz="0" izz="1.8355e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000107 0.002736 -0.002036" rpy="2.961805 0.919110 -1.756530"/><geometry><box size="0.011426 0.011426 0.006823"/></geometry></visual>
    <collision><origin xyz="-0.000107 0.002736 -0.002036" rpy="2.961805 0.919110 -1.756530"/><geometry><box size="0.011426 0.011426 0.006823"/></geometry></collision>
    <inertial><origin xyz="-0.000107 0.002736 -0.002036"/><mass value="0.01000"/><inertia ixx="1.3056e-07" ixy="0" ixz="0" iyy="1.3056e-07" iyz="0" izz="1.3056e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.001035 0.041696 0.040128" rpy="-1.747527 0.034849 -2.751354"/>
    <axis xyz="-0.085530 -0.953829 -0.287914"/>
    <limit lower="0.00000" upper="0.20244" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.873439 0.182646 3.046895"/>
    <axis xyz="-0.818505 0.572575 0.046983"/>
    <limit lower="-1.55881" upper="0.20970" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.001813 -0.000547 0.038255" rpy="-2.499859 0.339638 -0.015242"/>
    <axis xyz="0.795539 0.310192 -0.520479"/>
    <limit lower="0.12763" upper="1.44662" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.68928" offset="0.32217"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.006857 -0.013392 -0.018461" rpy="2.708908 0.547412 0.371782"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.041644 0.002326 0.040128" rpy="-2.570770 -0.246347 -0.803885"/>
    <axis xyz="0.143803 -0.453610 -0.879522"/>
    <limit lower="-0.20047" upper="0.20047" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.754791 0.292895 2.404837"/>
    <axis xyz="-0.060661 -0.800902 -0.595715"/>
    <limit lower="-0.35778" upper="1.39947" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.012195 -0.050945 0.069734" rpy="0.095459 0.638155 -1.646393"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.21556" upper="0.40421" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.86486" offset="0.04479"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.016479" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.006066 -0.041266 0.040128" rpy="1.400820 0.259487 0.769036"/>
    <axis xyz="-0.421937 0.860175 0.286476"/>
    <limit lower="0.00000" upper="0.44374" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.063548 0.940071 -3.107430"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.037301" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.034853" rpy="-1.626975 1.098930 -1.420763"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.041471 -0.004446 0.040128" rpy="-0.071343 -0.000000 -1.677590"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.48748" upper="0.48748" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.22190" upper="0.87039" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.049508" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69584" upper="0.09515" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.024141" rpy="-1.836956 0.489083 2.888571"/>
    <axis xyz="-0.854657 0.504685 -0.121875"/>
    <limit lower="-0.18981" upper="0.52026" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.010064 -0.018244 -0.004974" rpy="-0.866760 -1.367332 -2.140893"/>
    <axis xyz="0.112006 0.596096 0.795062"/>
    <limit lower="-0.80691" upper="0.02027" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.000214 0.005471 -0.004072" rpy="2.961805 0.919110 -1.756530"/>
  </joint>
</robot>
