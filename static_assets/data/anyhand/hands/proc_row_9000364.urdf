<?xml version="1.0"?>
<robot name="proc_row_9000364">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.075164" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016017" length="0.150328"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.075164" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016017" length="0.150328"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.075164"/><mass value="0.50000"/><inertia ixx="4.5197e-03" ixy="0" ixz="0" iyy="4.5197e-03" iyz="0" izz="4.5197e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="-0.006574 -0.030967 0.040854" rpy="0.432053 0.514684 -1.027236"/><geometry><box size="0.086354 0.033861 0.103366"/></geometry></visual>
    <collision><origin xyz="-0.006574 -0.030967 0.040854" rpy="0.432053 0.514684 -1.027236"/><geometry><box size="0.086354 0.033861 0.103366"/></geometry></collision>
    <inertial><origin xyz="-0.006574 -0.030967 0.040854"/><mass value="0.30000"/><inertia ixx="3.2054e-04" ixy="0" ixz="0" iyy="3.2054e-04" iyz="0" izz="3.2054e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-3.003732 -0.077007 1.683977"/><geometry><sphere radius="0.008155"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-3.003732 -0.077007 1.683977"/><geometry><sphere radius="0.008155"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3301e-07" ixy="0" ixz="0" iyy="1.3301e-07" iyz="0" izz="1.3301e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.003946 -0.007197 -0.021968" rpy="-2.805042 -0.123049 -2.302668"/><geometry><cylinder radius="0.008155" length="0.046903"/></geometry></visual>
    <collision><origin xyz="0.003946 -0.007197 -0.021968" rpy="-2.805042 -0.123049 -2.302668"/><geometry><cylinder radius="0.008155" length="0.046903"/></geometry></collision>
    <inertial><origin xyz="0.003946 -0.007197 -0.021968"/><mass value="0.01000"/><inertia ixx="8.7996e-06" ixy="0" ixz="0" iyy="8.7996e-06" iyz="0" izz="8.7996e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010952" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015006 0.015006 0.021905"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010952" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015006 0.015006 0.021905"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010952"/><mass value="0.01000"/><inertia ixx="4.7981e-07" ixy="0" ixz="0" iyy="4.7981e-07" iyz="0" izz="4.7981e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.007855" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013701 0.013701 0.015709"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007855" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013701 0.013701 0.015709"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007855"/><mass value="0.01000"/><inertia ixx="2.4677e-07" ixy="0" ixz="0" iyy="2.4677e-07" iyz="0" izz="2.4677e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.022016" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007414" length="0.044031"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022016" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007414" length="0.044031"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022016"/><mass value="0.01000"/><inertia ixx="7.7550e-06" ixy="0" ixz="0" iyy="7.7550e-06" iyz="0" izz="7.7550e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013610" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006821" length="0.027221"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013610" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006821" length="0.027221"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013610"/><mass value="0.01000"/><inertia ixx="2.9639e-06" ixy="0" ixz="0" iyy="2.9639e-06" iyz="0" izz="2.9639e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000454 -0.003018 -0.002646" rpy="-2.999143 0.847655 1.610442"/><geometry><cylinder radius="0.006228" length="0.008079"/></geometry></visual>
    <collision><origin xyz="-0.000454 -0.003018 -0.002646" rpy="-2.999143 0.847655 1.610442"/><geometry><cylinder radius="0.006228" length="0.008079"/></geometry></collision>
    <inertial><origin xyz="-0.000454 -0.003018 -0.002646"/><mass value="0.01000"/><inertia ixx="2.6110e-07" ixy="0" ixz="0" iyy="2.6110e-07" iyz="0" izz="2.6110e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.053634" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014828 0.014828 0.107269"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.053634" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014828 0.014828 0.107269"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.053634"/><mass value="0.01000"/><inertia ixx="1.1507e-05" ixy="0" ixz="0" iyy="1.1507e-05" iyz="0" izz="1.1507e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.011110 0.007065 0.013320" rpy="-0.744070 0.258765 -0.733253"/><geometry><cylinder radius="0.007414" length="0.037458"/></geometry></visual>
    <collision><origin xyz="0.011110 0.007065 0.013320" rpy="-0.744070 0.258765 -0.733253"/><geometry><cylinder radius="0.007414" length="0.037458"/></geometry></collision>
    <inertial><origin xyz="0.011110 0.007065 0.013320"/><mass value="0.01000"/><inertia ixx="5.6124e-06" ixy="0" ixz="0" iyy="5.6124e-06" iyz="0" izz="5.6124e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.013055" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013641 0.013641 0.026111"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013055" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013641 0.013641 0.026111"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013055"/><mass value="0.01000"/><inertia ixx="6.8176e-07" ixy="0" ixz="0" iyy="6.8176e-07" iyz="0" izz="6.8176e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.001941 -0.005331 0.004767" rpy="-0.154700 -0.861852 1.424185"/><geometry><cylinder radius="0.006228" length="0.014821"/></geometry></visual>
    <collision><origin xyz="-0.001941 -0.005331 0.004767" rpy="-0.154700 -0.861852 1.424185"/><geometry><cylinder radius="0.006228" length="0.014821"/></geometry></collision>
    <inertial><origin xyz="-0.001941 -0.005331 0.004767"/><mass value="0.01000"/><inertia ixx="8.7864e-07" ixy="0" ixz="0" iyy="8.7864e-07" iyz="0" izz="8.7864e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.004150 0.000921 0.002315" rpy="0.843876 0.767699 1.235922"/><geometry><cylinder radius="0.005635" length="0.009681"/></geometry></visual>
    <collision><origin xyz="0.004150 0.000921 0.002315" rpy="0.843876 0.767699 1.235922"/><geometry><cylinder radius="0.005635" length="0.009681"/></geometry></collision>
    <inertial><origin xyz="0.004150 0.000921 0.002315"/><mass value="0.01000"/><inertia ixx="3.7487e-07" ixy="0" ixz="0" iyy="3.7487e-07" iyz="0" izz="3.7487e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.044779 0.025335 0.007196" rpy="-1.077195 1.274091 -0.580729"/><geometry><cylinder radius="0.007414" length="0.103899"/></geometry></visual>
    <collision><origin xyz="0.044779 0.025335 0.007196" rpy="-1.077195 1.274091 -0.580729"/><geometry><cylinder radius="0.007414" length="0.103899"/></geometry></collision>
    <inertial><origin xyz="0.044779 0.025335 0.007196"/><mass value="0.01000"/><inertia ixx="4.3180e-05" ixy="0" ixz="0" iyy="4.3180e-05" iyz="0" izz="4.3180e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.031010 -0.018930" rpy="0.677500 -1.083989 0.275350"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.011019 -0.013615 0.030683" rpy="-1.138744 0.514684 -1.027236"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.049884 0.007311 0.019283" rpy="1.312513 1.013978 1.091026"/>
    <axis xyz="-0.982981 -0.122372 0.137017"/>
    <limit lower="-0.84270" upper="0.84270" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.165861 0.117527 -2.306672"/>
    <axis xyz="-0.663211 -0.738300 0.122738"/>
    <limit lower="0.02896" upper="0.81692" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.007891 -0.014393 -0.043937" rpy="-2.805042 -0.123049 -2.302668"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09307" upper="0.89504" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.021905" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.28682" upper="-0.04967" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-1.15084" offset="-0.20677"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.033917 -0.048501 0.100456" rpy="0.462652 0.615220 -0.970165"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.13868" upper="0.19574" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.044031" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05722" upper="1.33104" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.027221" rpy="-2.290578 0.112680 1.597195"/>
    <axis xyz="0.026228 -0.661223 0.749731"/>
    <limit lower="-1.83494" upper="-0.36841" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-1.07278" offset="-0.35702"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.027181 -0.063310 0.090314" rpy="0.448311 0.571832 -0.995799"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.55457" upper="-0.08115" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.107269" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.008808 -0.074259 0.084972" rpy="1.082267 -0.269006 -0.948718"/>
    <axis xyz="-0.718264 0.647007 0.255886"/>
    <limit lower="-0.84567" upper="0.03640" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.022219 0.014130 0.026641" rpy="-0.744070 0.258765 -0.733253"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82534" upper="-0.08363" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.026111" rpy="-0.841238 0.265087 -1.472087"/>
    <axis xyz="-0.095107 -0.644049 -0.759049"/>
    <limit lower="-0.76818" upper="0.13261" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.003883 -0.010663 0.009534" rpy="2.020118 -0.889687 -1.185150"/>
    <axis xyz="-0.236468 -0.679543 0.694482"/>
    <limit lower="-1.25067" upper="-0.02666" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="1.24780" offset="-0.24213"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.004496 -0.089873 0.073830" rpy="1.090635 -0.480046 -2.085796"/>
    <axis xyz="0.244440 -0.160404 -0.956305"/>
    <limit lower="-0.00083" upper="1.67700" effort="2" velocity="4"/>
  </joint>
</robot>
