<?xml version="1.0"?>
<robot name="proc_circle_9000291">
  <link name="post">
    <visual><origin xyz="-0.063581 -0.082574 -0.020220" rpy="-1.852858 0.817159 2.277169"/><geometry><cylinder radius="0.020777" length="0.212318"/></geometry></visual>
    <collision><origin xyz="-0.063581 -0.082574 -0.020220" rpy="-1.852858 0.817159 2.277169"/><geometry><cylinder radius="0.020777" length="0.212318"/></geometry></collision>
    <inertial><origin xyz="-0.063581 -0.082574 -0.020220"/><mass value="0.50000"/><inertia ixx="9.0158e-03" ixy="0" ixz="0" iyy="9.0158e-03" iyz="0" izz="9.0158e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020272" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.129417 0.129417 0.040545"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020272" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.129417 0.129417 0.040545"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020272"/><mass value="0.30000"/><inertia ixx="5.0246e-04" ixy="0" ixz="0" iyy="5.0246e-04" iyz="0" izz="5.0246e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010310"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010310"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1259e-07" ixy="0" ixz="0" iyy="2.1259e-07" iyz="0" izz="2.1259e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014448" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.020620 0.020620 0.028896"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014448" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.020620 0.020620 0.028896"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014448"/><mass value="0.01000"/><inertia ixx="8.3495e-07" ixy="0" ixz="0" iyy="8.3495e-07" iyz="0" izz="8.3495e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.011482 -0.006844 0.000767" rpy="-1.511346 -0.268630 -2.124120"/><geometry><cylinder radius="0.009485" length="0.026779"/></geometry></visual>
    <collision><origin xyz="0.011482 -0.006844 0.000767" rpy="-1.511346 -0.268630 -2.124120"/><geometry><cylinder radius="0.009485" length="0.026779"/></geometry></collision>
    <inertial><origin xyz="0.011482 -0.006844 0.000767"/><mass value="0.01000"/><inertia ixx="2.8684e-06" ixy="0" ixz="0" iyy="2.8684e-06" iyz="0" izz="2.8684e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.006339 0.001375 0.004866" rpy="0.852748 -0.422583 -1.440348"/><geometry><box size="0.017321 0.017321 0.016218"/></geometry></visual>
    <collision><origin xyz="-0.006339 0.001375 0.004866" rpy="0.852748 -0.422583 -1.440348"/><geometry><box size="0.017321 0.017321 0.016218"/></geometry></collision>
    <inertial><origin xyz="-0.006339 0.001375 0.004866"/><mass value="0.01000"/><inertia ixx="3.0001e-07" ixy="0" ixz="0" iyy="3.0001e-07" iyz="0" izz="3.0001e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.002453" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007836" length="0.004905"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002453" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007836" length="0.004905"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002453"/><mass value="0.01000"/><inertia ixx="2.4558e-07" ixy="0" ixz="0" iyy="2.4558e-07" iyz="0" izz="2.4558e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004382" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008763"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004382" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008763"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004382"/><mass value="0.00400"/><inertia ixx="1.2288e-07" ixy="0" ixz="0" iyy="1.2288e-07" iyz="0" izz="1.2288e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.902902 -0.402814 -2.978650"/><geometry><sphere radius="0.010310"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-1.902902 -0.402814 -2.978650"/><geometry><sphere radius="0.010310"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1259e-07" ixy="0" ixz="0" iyy="2.1259e-07" iyz="0" izz="2.1259e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019405" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010310" length="0.038810"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019405" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010310" length="0.038810"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019405"/><mass value="0.01000"/><inertia ixx="6.0248e-06" ixy="0" ixz="0" iyy="6.0248e-06" iyz="0" izz="6.0248e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000910 0.015193 -0.009162" rpy="2.152530 0.352374 -2.978221"/><geometry><cylinder radius="0.009485" length="0.035530"/></geometry></visual>
    <collision><origin xyz="0.000910 0.015193 -0.009162" rpy="2.152530 0.352374 -2.978221"/><geometry><cylinder radius="0.009485" length="0.035530"/></geometry></collision>
    <inertial><origin xyz="0.000910 0.015193 -0.009162"/><mass value="0.01000"/><inertia ixx="5.0496e-06" ixy="0" ixz="0" iyy="5.0496e-06" iyz="0" izz="5.0496e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011339" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011339"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011339" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.011339"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011339"/><mass value="0.01000"/><inertia ixx="5.1426e-07" ixy="0" ixz="0" iyy="5.1426e-07" iyz="0" izz="5.1426e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010310"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010310"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1259e-07" ixy="0" ixz="0" iyy="2.1259e-07" iyz="0" izz="2.1259e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.005948 0.003087 -0.020657" rpy="-2.837026 0.076453 0.853706"/><geometry><box size="0.020620 0.020620 0.043433"/></geometry></visual>
    <collision><origin xyz="-0.005948 0.003087 -0.020657" rpy="-2.837026 0.076453 0.853706"/><geometry><box size="0.020620 0.020620 0.043433"/></geometry></collision>
    <inertial><origin xyz="-0.005948 0.003087 -0.020657"/><mass value="0.01000"/><inertia ixx="1.8864e-06" ixy="0" ixz="0" iyy="1.8864e-06" iyz="0" izz="1.8864e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.010922" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010922"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010922" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010922"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010922"/><mass value="0.01000"/><inertia ixx="4.7718e-07" ixy="0" ixz="0" iyy="4.7718e-07" iyz="0" izz="4.7718e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010310"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010310"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1259e-07" ixy="0" ixz="0" iyy="2.1259e-07" iyz="0" izz="2.1259e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.015187 0.010676 0.016035" rpy="0.711365 -0.529714 -1.653283"/><geometry><box size="0.020620 0.020620 0.049061"/></geometry></visual>
    <collision><origin xyz="-0.015187 0.010676 0.016035" rpy="0.711365 -0.529714 -1.653283"/><geometry><box size="0.020620 0.020620 0.049061"/></geometry></collision>
    <inertial><origin xyz="-0.015187 0.010676 0.016035"/><mass value="0.01000"/><inertia ixx="2.4070e-06" ixy="0" ixz="0" iyy="2.4070e-06" iyz="0" izz="2.4070e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.003781 -0.002848 -0.022912" rpy="2.955956 -0.084445 -1.347377"/><geometry><box size="0.018970 0.018970 0.046791"/></geometry></visual>
    <collision><origin xyz="-0.003781 -0.002848 -0.022912" rpy="2.955956 -0.084445 -1.347377"/><geometry><box size="0.018970 0.018970 0.046791"/></geometry></collision>
    <inertial><origin xyz="-0.003781 -0.002848 -0.022912"/><mass value="0.01000"/><inertia ixx="2.1894e-06" ixy="0" ixz="0" iyy="2.1894e-06" iyz="0" izz="2.1894e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010310"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010310"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1259e-07" ixy="0" ixz="0" iyy="2.1259e-07" iyz="0" izz="2.1259e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.031653 0.012559 0.003777" rpy="-1.460319 0.011946 1.194390"/><geometry><cylinder radius="0.010310" length="0.068524"/></geometry></visual>
    <collision><origin xyz="-0.031653 0.012559 0.003777" rpy="-1.460319 0.011946 1.194390"/><geometry><cylinder radius="0.010310" length="0.068524"/></geometry></collision>
    <inertial><origin xyz="-0.031653 0.012559 0.003777"/><mass value="0.01000"/><inertia ixx="1.8782e-05" ixy="0" ixz="0" iyy="1.8782e-05" iyz="0" izz="1.8782e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.012241 -0.015528 0.004168" rpy="-1.352449 -0.310523 -2.541731"/><geometry><cylinder radius="0.009485" length="0.040414"/></geometry></visual>
    <collision><origin xyz="0.012241 -0.015528 0.004168" rpy="-1.352449 -0.310523 -2.541731"/><geometry><cylinder radius="0.009485" length="0.040414"/></geometry></collision>
    <inertial><origin xyz="0.012241 -0.015528 0.004168"/><mass value="0.01000"/><inertia ixx="6.5332e-06" ixy="0" ixz="0" iyy="6.5332e-06" iyz="0" izz="6.5332e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.001198 0.001556 0.000381" rpy="1.315309 -0.717170 2.655435"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.033944 -0.034499 0.052855" rpy="-0.082704 -0.000000 2.364302"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.45963" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73041" upper="0.21459" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.028896" rpy="-1.459198 -1.030520 -2.968318"/>
    <axis xyz="0.506670 0.820270 -0.265411"/>
    <limit lower="-0.79110" upper="-0.05214" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.022965 -0.013689 0.001534" rpy="-2.276760 0.646568 2.958630"/>
    <axis xyz="-0.118636 0.904284 -0.410117"/>
    <limit lower="-0.68303" upper="-0.00136" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.012679 0.002750 0.009731" rpy="0.852748 -0.422583 -1.440348"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63670" upper="0.13662" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.004905" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.018976 -0.044523 0.052855" rpy="-1.731416 -0.092952 0.826260"/>
    <axis xyz="0.027243 -0.953569 -0.299939"/>
    <limit lower="0.00000" upper="0.49404" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.902902 -0.402814 -2.978650"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.28515" upper="0.64860" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.038810" rpy="2.113425 -0.051243 -2.757866"/>
    <axis xyz="0.926059 0.152652 0.345127"/>
    <limit lower="-0.77817" upper="0.42780" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.18444" offset="0.04005"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.001820 0.030387 -0.018323" rpy="2.152530 0.352374 -2.978221"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.32335" upper="0.68455" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.97232" offset="0.00391"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.022677" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.047736 0.007978 0.052855" rpy="-0.194023 -0.000000 -1.405197"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.24706" upper="0.24706" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.993235 0.277457 0.821215"/>
    <axis xyz="-0.655275 -0.751519 0.076378"/>
    <limit lower="-1.52407" upper="0.35980" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.011897 0.006174 -0.041313" rpy="-2.837026 0.076453 0.853706"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.76827" upper="0.18492" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.98372" offset="-0.21902"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.021845" rpy="-1.849873 -0.047618 1.982954"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.013278 0.046541 0.052855" rpy="-0.206909 -0.000000 -0.277907"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.33934" upper="0.33934" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.587427 0.667614 1.661460"/>
    <axis xyz="-0.071101 -0.860017 0.505287"/>
    <limit lower="-0.24100" upper="1.30735" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.030375 0.021353 0.032069" rpy="-2.195724 0.565672 -2.483403"/>
    <axis xyz="0.220776 -0.971671 0.084345"/>
    <limit lower="-0.11681" upper="1.41909" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.007562 -0.005696 -0.045823" rpy="2.955956 -0.084445 -1.347377"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="-0.041745 0.024490 0.052855" rpy="-0.254266 -0.000000 1.040252"/>
    <axis xyz="-0.000000 -0.000000 -1.000000"/>
    <limit lower="-0.41389" upper="0.41389" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.278651 1.177989 -0.283028"/>
    <axis xyz="-0.367554 -0.929925 0.011945"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.063305 0.025119 0.007554" rpy="0.275703 -0.200686 -2.591268"/>
    <axis xyz="-0.785937 -0.537529 0.305556"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
</robot>
