<?xml version="1.0"?>
<robot name="proc_circle_9000537">
  <link name="palm">
    <visual><origin xyz="0.007421 0.005489 -0.017920" rpy="-2.763822 0.296215 -1.568173"/><geometry><cylinder radius="0.062903" length="0.040315"/></geometry></visual>
    <collision><origin xyz="0.007421 0.005489 -0.017920" rpy="-2.763822 0.296215 -1.568173"/><geometry><cylinder radius="0.062903" length="0.040315"/></geometry></collision>
    <inertial><origin xyz="0.007421 0.005489 -0.017920"/><mass value="0.30000"/><inertia ixx="4.7481e-04" ixy="0" ixz="0" iyy="4.7481e-04" iyz="0" izz="4.7481e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003087 0.002498 -0.000477" rpy="1.690655 -0.062520 2.243588"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003087 0.002498 -0.000477" rpy="1.690655 -0.062520 2.243588"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003087 0.002498 -0.000477"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.032101" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009254" length="0.064201"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.032101" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009254" length="0.064201"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.032101"/><mass value="0.01000"/><inertia ixx="1.6487e-05" ixy="0" ixz="0" iyy="1.6487e-05" iyz="0" izz="1.6487e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.022573" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008514" length="0.045147"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022573" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008514" length="0.045147"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022573"/><mass value="0.01000"/><inertia ixx="8.1529e-06" ixy="0" ixz="0" iyy="8.1529e-06" iyz="0" izz="8.1529e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000181 -0.003926 -0.000145" rpy="-1.683447 -1.236826 -3.081182"/><geometry><sphere radius="0.007866"/></geometry></visual>
    <collision><origin xyz="-0.000181 -0.003926 -0.000145" rpy="-1.683447 -1.236826 -3.081182"/><geometry><sphere radius="0.007866"/></geometry></collision>
    <inertial><origin xyz="-0.000181 -0.003926 -0.000145"/><mass value="0.00400"/><inertia ixx="9.9003e-08" ixy="0" ixz="0" iyy="9.9003e-08" iyz="0" izz="9.9003e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.016698" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018509 0.018509 0.033395"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.016698" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.018509 0.018509 0.033395"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.016698"/><mass value="0.01000"/><inertia ixx="1.1152e-06" ixy="0" ixz="0" iyy="1.1152e-06" iyz="0" izz="1.1152e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.008991 0.005015 -0.000992" rpy="1.698223 0.715394 -1.995736"/><geometry><cylinder radius="0.008514" length="0.020686"/></geometry></visual>
    <collision><origin xyz="-0.008991 0.005015 -0.000992" rpy="1.698223 0.715394 -1.995736"/><geometry><cylinder radius="0.008514" length="0.020686"/></geometry></collision>
    <inertial><origin xyz="-0.008991 0.005015 -0.000992"/><mass value="0.01000"/><inertia ixx="1.7117e-06" ixy="0" ixz="0" iyy="1.7117e-06" iyz="0" izz="1.7117e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008882" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007774" length="0.017763"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008882" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007774" length="0.017763"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008882"/><mass value="0.01000"/><inertia ixx="1.2621e-06" ixy="0" ixz="0" iyy="1.2621e-06" iyz="0" izz="1.2621e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.006032 0.003962 -0.000804" rpy="1.710567 -0.651728 2.066873"/><geometry><sphere radius="0.007262"/></geometry></visual>
    <collision><origin xyz="0.006032 0.003962 -0.000804" rpy="1.710567 -0.651728 2.066873"/><geometry><sphere radius="0.007262"/></geometry></collision>
    <inertial><origin xyz="0.006032 0.003962 -0.000804"/><mass value="0.01000"/><inertia ixx="2.1094e-07" ixy="0" ixz="0" iyy="2.1094e-07" iyz="0" izz="2.1094e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.003809 -0.028230 0.002789" rpy="1.448030 -0.650769 0.208710"/><geometry><cylinder radius="0.009254" length="0.057243"/></geometry></visual>
    <collision><origin xyz="0.003809 -0.028230 0.002789" rpy="1.448030 -0.650769 0.208710"/><geometry><cylinder radius="0.009254" length="0.057243"/></geometry></collision>
    <inertial><origin xyz="0.003809 -0.028230 0.002789"/><mass value="0.01000"/><inertia ixx="1.3107e-05" ixy="0" ixz="0" iyy="1.3107e-05" iyz="0" izz="1.3107e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.022962" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017028 0.017028 0.045925"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022962" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017028 0.017028 0.045925"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022962"/><mass value="0.01000"/><inertia ixx="2.1091e-06" ixy="0" ixz="0" iyy="2.1091e-06" iyz="0" izz="2.1091e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.001321 0.012946 -0.002654" rpy="-1.780449 -0.283273 0.161065"/><geometry><cylinder radius="0.009254" length="0.026562"/></geometry></visual>
    <collision><origin xyz="-0.001321 0.012946 -0.002654" rpy="-1.780449 -0.283273 0.161065"/><geometry><cylinder radius="0.009254" length="0.026562"/></geometry></collision>
    <inertial><origin xyz="-0.001321 0.012946 -0.002654"/><mass value="0.01000"/><inertia ixx="2.8221e-06" ixy="0" ixz="0" iyy="2.8221e-06" iyz="0" izz="2.8221e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.011669" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017028 0.017028 0.023338"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011669" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017028 0.017028 0.023338"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011669"/><mass value="0.01000"/><inertia ixx="5.4467e-07" ixy="0" ixz="0" iyy="5.4467e-07" iyz="0" izz="5.4467e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.010236" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015547 0.015547 0.020472"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010236" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015547 0.015547 0.020472"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010236"/><mass value="0.01000"/><inertia ixx="4.1911e-07" ixy="0" ixz="0" iyy="4.1911e-07" iyz="0" izz="4.1911e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.004305 0.004949 -0.042422" rpy="-3.074368 0.137998 -1.831518"/><geometry><box size="0.018509 0.018509 0.085852"/></geometry></visual>
    <collision><origin xyz="0.004305 0.004949 -0.042422" rpy="-3.074368 0.137998 -1.831518"/><geometry><box size="0.018509 0.018509 0.085852"/></geometry></collision>
    <inertial><origin xyz="0.004305 0.004949 -0.042422"/><mass value="0.01000"/><inertia ixx="7.3706e-06" ixy="0" ixz="0" iyy="7.3706e-06" iyz="0" izz="7.3706e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.330713 -0.529751 -3.120391"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.024349 0.009592 -0.065153" rpy="-2.772680 0.214902 -1.371579"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.064201" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.045147" rpy="-1.607692 0.046033 -1.904501"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.004115 0.055597 -0.042684" rpy="2.832783 0.470190 -2.668059"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.26419" upper="0.71001" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.033395" rpy="1.766114 1.053809 -2.251847"/>
    <axis xyz="-0.311193 -0.687702 -0.655915"/>
    <limit lower="0.05102" upper="0.70570" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.017983 0.010030 -0.001984" rpy="1.698223 0.715394 -1.995736"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69845" upper="-0.09845" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.017763" rpy="1.771063 -0.980289 2.318091"/>
    <axis xyz="0.378421 -0.699200 -0.606561"/>
    <limit lower="-0.78349" upper="0.15874" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.012064 0.007925 -0.001609" rpy="1.710567 -0.651728 2.066873"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.052076 0.040496 -0.024040" rpy="1.186732 0.471650 2.760874"/>
    <axis xyz="0.778352 0.164851 0.605798"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.007617 -0.056460 0.005577" rpy="1.448030 -0.650769 0.208710"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.045925" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.057877 -0.012284 -0.037804" rpy="-1.506809 -0.603030 0.731573"/>
    <axis xyz="-0.947719 -0.153978 -0.279500"/>
    <limit lower="-1.24743" upper="0.16233" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.002641 0.025892 -0.005308" rpy="-1.780449 -0.283273 0.161065"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.05479" upper="-0.06994" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.023338" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.00016" upper="0.98789" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.014077 -0.030668 -0.061572" rpy="-0.451194 0.099380 1.583676"/>
    <axis xyz="0.255327 0.957019 0.137560"/>
    <limit lower="-1.14441" upper="0.28208" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_tip"/>
    <origin xyz="0.008610 0.009898 -0.084844" rpy="-3.074368 0.137998 -1.831518"/>
  </joint>
</robot>
