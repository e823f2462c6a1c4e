<?xml version="1.0"?>
<robot name="proc_circle_9000211">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.011014" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.049007" length="0.022028"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011014" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.049007" length="0.022028"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011014"/><mass value="0.30000"/><inertia ixx="2.8821e-04" ixy="0" ixz="0" iyy="2.8821e-04" iyz="0" izz="2.8821e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019495" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018291 0.018291 0.038989"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019495" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018291 0.018291 0.038989"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019495"/><mass value="0.01000"/><inertia ixx="1.5201e-06" ixy="0" ixz="0" iyy="1.5201e-06" iyz="0" izz="1.5201e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.003875 -0.003375 -0.005322" rpy="2.486798 0.434806 1.355986"/><geometry><cylinder radius="0.008414" length="0.014796"/></geometry></visual>
    <collision><origin xyz="0.003875 -0.003375 -0.005322" rpy="2.486798 0.434806 1.355986"/><geometry><cylinder radius="0.008414" length="0.014796"/></geometry></collision>
    <inertial><origin xyz="0.003875 -0.003375 -0.005322"/><mass value="0.01000"/><inertia ixx="8.7570e-07" ixy="0" ixz="0" iyy="8.7570e-07" iyz="0" izz="8.7570e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.003262 0.001172 -0.001960" rpy="2.126687 0.368735 -1.695538"/><geometry><cylinder radius="0.007682" length="0.007964"/></geometry></visual>
    <collision><origin xyz="-0.003262 0.001172 -0.001960" rpy="2.126687 0.368735 -1.695538"/><geometry><cylinder radius="0.007682" length="0.007964"/></geometry></collision>
    <inertial><origin xyz="-0.003262 0.001172 -0.001960"/><mass value="0.01000"/><inertia ixx="2.5368e-07" ixy="0" ixz="0" iyy="2.5368e-07" iyz="0" izz="2.5368e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.001546 0.009567 0.005857" rpy="-1.023586 0.108153 0.225905"/><geometry><box size="0.018291 0.018291 0.022647"/></geometry></visual>
    <collision><origin xyz="-0.001546 0.009567 0.005857" rpy="-1.023586 0.108153 0.225905"/><geometry><box size="0.018291 0.018291 0.022647"/></geometry></collision>
    <inertial><origin xyz="-0.001546 0.009567 0.005857"/><mass value="0.01000"/><inertia ixx="5.1288e-07" ixy="0" ixz="0" iyy="5.1288e-07" iyz="0" izz="5.1288e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.010095" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008414" length="0.020191"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.010095" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008414" length="0.020191"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.010095"/><mass value="0.01000"/><inertia ixx="1.6307e-06" ixy="0" ixz="0" iyy="1.6307e-06" iyz="0" izz="1.6307e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.004774 0.004076 -0.001466" rpy="-1.806608 -0.230492 -0.809285"/><geometry><cylinder radius="0.007682" length="0.012893"/></geometry></visual>
    <collision><origin xyz="0.004774 0.004076 -0.001466" rpy="-1.806608 -0.230492 -0.809285"/><geometry><cylinder radius="0.007682" length="0.012893"/></geometry></collision>
    <inertial><origin xyz="0.004774 0.004076 -0.001466"/><mass value="0.01000"/><inertia ixx="6.6490e-07" ixy="0" ixz="0" iyy="6.6490e-07" iyz="0" izz="6.6490e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000332 -0.005967 -0.000693" rpy="-1.717448 -0.663393 -2.995312"/><geometry><cylinder radius="0.006951" length="0.012033"/></geometry></visual>
    <collision><origin xyz="0.000332 -0.005967 -0.000693" rpy="-1.717448 -0.663393 -2.995312"/><geometry><cylinder radius="0.006951" length="0.012033"/></geometry></collision>
    <inertial><origin xyz="0.000332 -0.005967 -0.000693"/><mass value="0.01000"/><inertia ixx="5.7914e-07" ixy="0" ixz="0" iyy="5.7914e-07" iyz="0" izz="5.7914e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003887" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007774"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003887" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007774"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003887"/><mass value="0.00400"/><inertia ixx="9.6692e-08" ixy="0" ixz="0" iyy="9.6692e-08" iyz="0" izz="9.6692e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.012394 -0.026483 0.000629" rpy="1.548251 -0.304129 0.444460"/><geometry><cylinder radius="0.009146" length="0.058493"/></geometry></visual>
    <collision><origin xyz="0.012394 -0.026483 0.000629" rpy="1.548251 -0.304129 0.444460"/><geometry><cylinder radius="0.009146" length="0.058493"/></geometry></collision>
    <inertial><origin xyz="0.012394 -0.026483 0.000629"/><mass value="0.01000"/><inertia ixx="1.3686e-05" ixy="0" ixz="0" iyy="1.3686e-05" iyz="0" izz="1.3686e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000319 -0.004634 0.016425" rpy="0.136212 0.240365 -1.117133"/><geometry><cylinder radius="0.008414" length="0.034139"/></geometry></visual>
    <collision><origin xyz="-0.000319 -0.004634 0.016425" rpy="0.136212 0.240365 -1.117133"/><geometry><cylinder radius="0.008414" length="0.034139"/></geometry></collision>
    <inertial><origin xyz="-0.000319 -0.004634 0.016425"/><mass value="0.01000"/><inertia ixx="4.6618e-06" ixy="0" ixz="0" iyy="4.6618e-06" iyz="0" izz="4.6618e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.010381" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018291 0.018291 0.020763"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010381" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018291 0.018291 0.020763"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010381"/><mass value="0.01000"/><inertia ixx="4.3110e-07" ixy="0" ixz="0" iyy="4.3110e-07" iyz="0" izz="4.3110e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.008152 0.000754 -0.006062" rpy="-2.284294 -0.429475 1.824521"/><geometry><cylinder radius="0.008414" length="0.020373"/></geometry></visual>
    <collision><origin xyz="-0.008152 0.000754 -0.006062" rpy="-2.284294 -0.429475 1.824521"/><geometry><cylinder radius="0.008414" length="0.020373"/></geometry></collision>
    <inertial><origin xyz="-0.008152 0.000754 -0.006062"/><mass value="0.01000"/><inertia ixx="1.6603e-06" ixy="0" ixz="0" iyy="1.6603e-06" iyz="0" izz="1.6603e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.007720" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015365 0.015365 0.015441"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007720" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015365 0.015365 0.015441"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007720"/><mass value="0.01000"/><inertia ixx="2.3842e-07" ixy="0" ixz="0" iyy="2.3842e-07" iyz="0" izz="2.3842e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 0.000000 0.006536" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006951" length="0.013073"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006536" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006951" length="0.013073"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006536"/><mass value="0.01000"/><inertia ixx="6.8357e-07" ixy="0" ixz="0" iyy="6.8357e-07" iyz="0" izz="6.8357e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.025432" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009146" length="0.050865"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025432" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009146" length="0.050865"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025432"/><mass value="0.01000"/><inertia ixx="1.0349e-05" ixy="0" ixz="0" iyy="1.0349e-05" iyz="0" izz="1.0349e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.019206" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008414" length="0.038412"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019206" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008414" length="0.038412"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019206"/><mass value="0.01000"/><inertia ixx="5.9021e-06" ixy="0" ixz="0" iyy="5.9021e-06" iyz="0" izz="5.9021e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.008169 -0.032862 0.033173" rpy="-0.214269 -0.000000 2.897950"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.96971" upper="0.16212" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.038989" rpy="-2.576382 -0.551282 1.341852"/>
    <axis xyz="-0.193327 -0.886107 0.421234"/>
    <limit lower="-0.99047" upper="0.04999" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.007750 -0.006751 -0.010644" rpy="0.049297 -0.334111 2.901010"/>
    <axis xyz="0.116056 0.925536 0.360435"/>
    <limit lower="-1.02210" upper="-0.06059" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.006524 0.002345 -0.003920" rpy="2.126687 0.368735 -1.695538"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.029188 -0.017167 0.033173" rpy="0.846786 0.098066 -2.332852"/>
    <axis xyz="0.968897 0.222680 -0.107942"/>
    <limit lower="-0.38239" upper="0.74472" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.003092 0.019133 0.011714" rpy="-1.023586 0.108153 0.225905"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.61604" upper="0.14372" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.020191" rpy="1.916115 -0.833952 -0.023554"/>
    <axis xyz="-0.671768 0.704653 -0.228457"/>
    <limit lower="-0.79983" upper="-0.06411" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.009548 0.008152 -0.002933" rpy="0.160604 -0.411554 2.112957"/>
    <axis xyz="0.779492 0.114845 -0.615794"/>
    <limit lower="-1.06617" upper="-0.34682" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.84184" offset="-0.34285"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.000664 -0.011934 -0.001385" rpy="-1.717448 -0.663393 -2.995312"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.024946 0.022898 0.033173" rpy="-1.664242 -0.468915 -1.091063"/>
    <axis xyz="-0.861410 -0.410239 -0.299462"/>
    <limit lower="-1.49761" upper="0.33456" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.024787 -0.052966 0.001258" rpy="1.007858 -1.429396 0.725448"/>
    <axis xyz="0.425662 -0.873007 -0.238057"/>
    <limit lower="-0.34682" upper="1.85737" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.14847" offset="0.08741"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000638 -0.009269 0.032850" rpy="-3.122297 -1.314456 -1.037199"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.014339 0.030676 0.033173" rpy="-0.064959 -0.000000 0.437247"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.66314" upper="0.43027" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 -0.000000 0.020763" rpy="3.017845 0.927757 1.961234"/>
    <axis xyz="0.228215 -0.880076 -0.416394"/>
    <limit lower="-0.72474" upper="0.03248" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.016304 0.001508 -0.012123" rpy="-2.284294 -0.429475 1.824521"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.67923" upper="-0.07923" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.015441" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.62909" upper="-0.07368" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="0.75902" offset="-0.06354"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.013073" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.033837 0.001294 0.033173" rpy="-0.077659 -0.000000 1.532582"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.050865" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="-0.000000 0.000000 0.038412" rpy="1.793460 0.806577 -0.304424"/>
  </joint>
</robot>
