<?xml version="1.0"?>
<robot name="proc_row_9000498">
  <link name="post">
    <visual><origin xyz="-0.038251 0.022414 0.051604" rpy="0.418307 0.591535 -2.998606"/><geometry><cylinder radius="0.024497" length="0.136066"/></geometry></visual>
    <collision><origin xyz="-0.038251 0.022414 0.051604" rpy="0.418307 0.591535 -2.998606"/><geometry><cylinder radius="0.024497" length="0.136066"/></geometry></collision>
    <inertial><origin xyz="-0.038251 0.022414 0.051604"/><mass value="0.50000"/><inertia ixx="3.7028e-03" ixy="0" ixz="0" iyy="3.7028e-03" iyz="0" izz="3.7028e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.030030 0.015040 -0.001200" rpy="-1.607612 0.243430 1.097606"/><geometry><box size="0.082984 0.022847 0.067213"/></geometry></visual>
    <collision><origin xyz="-0.030030 0.015040 -0.001200" rpy="-1.607612 0.243430 1.097606"/><geometry><box size="0.082984 0.022847 0.067213"/></geometry></collision>
    <inertial><origin xyz="-0.030030 0.015040 -0.001200"/><mass value="0.30000"/><inertia ixx="2.0659e-04" ixy="0" ixz="0" iyy="2.0659e-04" iyz="0" izz="2.0659e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024216" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015391 0.015391 0.048432"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024216" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015391 0.015391 0.048432"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024216"/><mass value="0.01000"/><inertia ixx="2.3456e-06" ixy="0" ixz="0" iyy="2.3456e-06" iyz="0" izz="2.3456e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.009585" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014160 0.014160 0.019170"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009585" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014160 0.014160 0.019170"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009585"/><mass value="0.01000"/><inertia ixx="3.6747e-07" ixy="0" ixz="0" iyy="3.6747e-07" iyz="0" izz="3.6747e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006996"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006996"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="9.7887e-08" ixy="0" ixz="0" iyy="9.7887e-08" iyz="0" izz="9.7887e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.024093 -0.006686 -0.000914" rpy="2.700716 -1.530381 -2.429701"/><geometry><cylinder radius="0.006996" length="0.050040"/></geometry></visual>
    <collision><origin xyz="-0.024093 -0.006686 -0.000914" rpy="2.700716 -1.530381 -2.429701"/><geometry><cylinder radius="0.006996" length="0.050040"/></geometry></collision>
    <inertial><origin xyz="-0.024093 -0.006686 -0.000914"/><mass value="0.01000"/><inertia ixx="1.0016e-05" ixy="0" ixz="0" iyy="1.0016e-05" iyz="0" izz="1.0016e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.017532" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006436" length="0.035063"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017532" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006436" length="0.035063"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017532"/><mass value="0.01000"/><inertia ixx="4.9177e-06" ixy="0" ixz="0" iyy="4.9177e-06" iyz="0" izz="4.9177e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="1.874651 -1.179521 -2.531739"/><geometry><sphere radius="0.006996"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="1.874651 -1.179521 -2.531739"/><geometry><sphere radius="0.006996"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="9.7887e-08" ixy="0" ixz="0" iyy="9.7887e-08" iyz="0" izz="9.7887e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.002812 -0.009091 -0.006728" rpy="-2.291566 -0.505753 -3.039197"/><geometry><cylinder radius="0.006996" length="0.023308"/></geometry></visual>
    <collision><origin xyz="-0.002812 -0.009091 -0.006728" rpy="-2.291566 -0.505753 -3.039197"/><geometry><cylinder radius="0.006996" length="0.023308"/></geometry></collision>
    <inertial><origin xyz="-0.002812 -0.009091 -0.006728"/><mass value="0.01000"/><inertia ixx="2.1731e-06" ixy="0" ixz="0" iyy="2.1731e-06" iyz="0" izz="2.1731e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.009982 0.004092 -0.004327" rpy="-2.032317 0.580901 -1.448197"/><geometry><box size="0.012873 0.012873 0.023248"/></geometry></visual>
    <collision><origin xyz="0.009982 0.004092 -0.004327" rpy="-2.032317 0.580901 -1.448197"/><geometry><box size="0.012873 0.012873 0.023248"/></geometry></collision>
    <inertial><origin xyz="0.009982 0.004092 -0.004327"/><mass value="0.01000"/><inertia ixx="5.4045e-07" ixy="0" ixz="0" iyy="5.4045e-07" iyz="0" izz="5.4045e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.002720 -0.003504 -0.008500" rpy="-2.720865 0.240380 1.992459"/><geometry><sphere radius="0.009588"/></geometry></visual>
    <collision><origin xyz="-0.002720 -0.003504 -0.008500" rpy="-2.720865 0.240380 1.992459"/><geometry><sphere radius="0.009588"/></geometry></collision>
    <inertial><origin xyz="-0.002720 -0.003504 -0.008500"/><mass value="0.01000"/><inertia ixx="3.6773e-07" ixy="0" ixz="0" iyy="3.6773e-07" iyz="0" izz="3.6773e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000216 0.001157 0.002730" rpy="0.396307 0.095708 2.732259"/><geometry><sphere radius="0.005947"/></geometry></visual>
    <collision><origin xyz="0.000216 0.001157 0.002730" rpy="0.396307 0.095708 2.732259"/><geometry><sphere radius="0.005947"/></geometry></collision>
    <inertial><origin xyz="0.000216 0.001157 0.002730"/><mass value="0.00400"/><inertia ixx="5.6579e-08" ixy="0" ixz="0" iyy="5.6579e-08" iyz="0" izz="5.6579e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006996"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006996"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.7887e-08" ixy="0" ixz="0" iyy="9.7887e-08" iyz="0" izz="9.7887e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.004081 -0.013914 0.002907" rpy="1.224467 -0.953178 0.571454"/><geometry><box size="0.013992 0.013992 0.029577"/></geometry></visual>
    <collision><origin xyz="0.004081 -0.013914 0.002907" rpy="1.224467 -0.953178 0.571454"/><geometry><box size="0.013992 0.013992 0.029577"/></geometry></collision>
    <inertial><origin xyz="0.004081 -0.013914 0.002907"/><mass value="0.01000"/><inertia ixx="8.7482e-07" ixy="0" ixz="0" iyy="8.7482e-07" iyz="0" izz="8.7482e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012157" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012873 0.012873 0.024314"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012157" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012873 0.012873 0.024314"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012157"/><mass value="0.01000"/><inertia ixx="5.9116e-07" ixy="0" ixz="0" iyy="5.9116e-07" iyz="0" izz="5.9116e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010442" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005877" length="0.020884"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010442" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005877" length="0.020884"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010442"/><mass value="0.01000"/><inertia ixx="1.7446e-06" ixy="0" ixz="0" iyy="1.7446e-06" iyz="0" izz="1.7446e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000282 0.009993 0.000338" rpy="1.516757 0.894982 3.127638"/><geometry><cylinder radius="0.005317" length="0.020006"/></geometry></visual>
    <collision><origin xyz="-0.000282 0.009993 0.000338" rpy="1.516757 0.894982 3.127638"/><geometry><cylinder radius="0.005317" length="0.020006"/></geometry></collision>
    <inertial><origin xyz="-0.000282 0.009993 0.000338"/><mass value="0.01000"/><inertia ixx="1.6010e-06" ixy="0" ixz="0" iyy="1.6010e-06" iyz="0" izz="1.6010e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="1.087300 0.579165 2.599707"/><geometry><sphere radius="0.006996"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="1.087300 0.579165 2.599707"/><geometry><sphere radius="0.006996"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.7887e-08" ixy="0" ixz="0" iyy="9.7887e-08" iyz="0" izz="9.7887e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.023117" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006996" length="0.046235"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023117" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006996" length="0.046235"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023117"/><mass value="0.01000"/><inertia ixx="8.5506e-06" ixy="0" ixz="0" iyy="8.5506e-06" iyz="0" izz="8.5506e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.002513 0.011808 0.013257" rpy="-0.738658 -0.003203 0.206194"/><geometry><cylinder radius="0.006436" length="0.035861"/></geometry></visual>
    <collision><origin xyz="-0.002513 0.011808 0.013257" rpy="-0.738658 -0.003203 0.206194"/><geometry><cylinder radius="0.006436" length="0.035861"/></geometry></collision>
    <inertial><origin xyz="-0.002513 0.011808 0.013257"/><mass value="0.01000"/><inertia ixx="5.1440e-06" ixy="0" ixz="0" iyy="5.1440e-06" iyz="0" izz="5.1440e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.418307 0.591535 -2.998606"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.020164 -0.013424" rpy="-2.907598 0.077085 1.111175"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.022624 -0.018012 0.036824" rpy="0.037116 0.274080 -2.025059"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.56716" upper="0.16160" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.048432" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02867" upper="2.31484" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.29776" offset="0.23105"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.019170" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.080291 0.010233 0.003212" rpy="-1.585994 0.245684 1.186834"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.48798" upper="0.48798" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.706695 1.297700 -1.684463"/>
    <axis xyz="-0.030592 -0.026395 0.999183"/>
    <limit lower="-0.06278" upper="1.69395" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.048185 -0.013372 -0.001829" rpy="2.700716 -1.530381 -2.429701"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01695" upper="1.04504" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.035063" rpy="2.864721 -0.247827 0.655390"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.072146 0.026195 -0.000546" rpy="-2.252930 0.441635 -0.993689"/>
    <axis xyz="-0.551699 -0.750471 -0.363898"/>
    <limit lower="-0.32545" upper="0.32545" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.700954 1.203316 -0.906005"/>
    <axis xyz="0.870228 0.089421 -0.484466"/>
    <limit lower="-0.97825" upper="0.19335" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.005623 -0.018181 -0.013457" rpy="-1.110711 0.116566 -1.651938"/>
    <axis xyz="-0.102233 0.829694 0.548777"/>
    <limit lower="-1.20501" upper="0.18197" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.019964 0.008184 -0.008654" rpy="-0.639521 0.335683 2.441988"/>
    <axis xyz="0.397511 -0.886175 0.238072"/>
    <limit lower="-1.06441" upper="0.08945" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="-0.005440 -0.007008 -0.017001" rpy="-3.026094 -0.317260 -1.578754"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.063761 0.042881 -0.001269" rpy="-1.612952 0.242579 1.075415"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.28939" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.364829 -0.279603 -1.039366"/>
    <axis xyz="-0.487086 -0.313207 -0.815260"/>
    <limit lower="-0.76481" upper="-0.06154" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.008163 -0.027828 0.005814" rpy="1.224467 -0.953178 0.571454"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67792" upper="0.12873" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.024314" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08453" upper="0.75140" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.020884" rpy="1.536989 0.028207 -2.246851"/>
    <axis xyz="0.625472 -0.008729 0.780198"/>
    <limit lower="-0.53943" upper="0.09640" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.000564 0.019987 0.000676" rpy="-0.257712 -0.416991 1.515154"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.055802 0.058284 -0.007374" rpy="3.140265 -0.921168 -2.541848"/>
    <axis xyz="0.654927 0.148350 -0.740988"/>
    <limit lower="0.00000" upper="0.21571" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="1.087300 0.579165 2.599707"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.47015" upper="-0.04806" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.046235" rpy="0.727648 0.140630 -0.151331"/>
    <axis xyz="0.978812 0.204735 0.003203"/>
    <limit lower="0.07934" upper="1.41442" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.005026 0.023616 0.026514" rpy="-0.334308 1.309158 -3.122274"/>
  </joint>
</robot>
