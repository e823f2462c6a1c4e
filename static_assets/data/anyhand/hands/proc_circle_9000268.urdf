<?xml version="1.0"?>
<robot name="proc_circle_9000268">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.012318 0.019661 -0.006918" rpy="-1.871906 -0.271200 -0.476690"/><geometry><box size="0.116146 0.116146 0.048422"/></geometry></visual>
    <collision><origin xyz="0.012318 0.019661 -0.006918" rpy="-1.871906 -0.271200 -0.476690"/><geometry><box size="0.116146 0.116146 0.048422"/></geometry></collision>
    <inertial><origin xyz="0.012318 0.019661 -0.006918"/><mass value="0.30000"/><inertia ixx="4.0470e-04" ixy="0" ixz="0" iyy="4.0470e-04" iyz="0" izz="4.0470e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.038915" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007508" length="0.077829"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.038915" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007508" length="0.077829"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.038915"/><mass value="0.01000"/><inertia ixx="2.4230e-05" ixy="0" ixz="0" iyy="2.4230e-05" iyz="0" izz="2.4230e-05"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.031632" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007508" length="0.063264"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.031632" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007508" length="0.063264"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.031632"/><mass value="0.01000"/><inertia ixx="1.6010e-05" ixy="0" ixz="0" iyy="1.6010e-05" iyz="0" izz="1.6010e-05"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003191" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006382"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003191" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006382"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003191"/><mass value="0.00400"/><inertia ixx="6.5172e-08" ixy="0" ixz="0" iyy="6.5172e-08" iyz="0" izz="6.5172e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.021994 -0.005936 0.029133" rpy="0.600809 0.301136 0.898731"/><geometry><box size="0.015017 0.015017 0.073965"/></geometry></visual>
    <collision><origin xyz="0.021994 -0.005936 0.029133" rpy="0.600809 0.301136 0.898731"/><geometry><box size="0.015017 0.015017 0.073965"/></geometry></collision>
    <inertial><origin xyz="0.021994 -0.005936 0.029133"/><mass value="0.01000"/><inertia ixx="5.4709e-06" ixy="0" ixz="0" iyy="5.4709e-06" iyz="0" izz="5.4709e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009990" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006908" length="0.019980"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009990" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006908" length="0.019980"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009990"/><mass value="0.01000"/><inertia ixx="1.5968e-06" ixy="0" ixz="0" iyy="1.5968e-06" iyz="0" izz="1.5968e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016131" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015017 0.015017 0.032261"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016131" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015017 0.015017 0.032261"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016131"/><mass value="0.01000"/><inertia ixx="1.0408e-06" ixy="0" ixz="0" iyy="1.0408e-06" iyz="0" izz="1.0408e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000543 0.010140 -0.004185" rpy="2.018697 0.495258 -2.970623"/><geometry><cylinder radius="0.006908" length="0.021966"/></geometry></visual>
    <collision><origin xyz="0.000543 0.010140 -0.004185" rpy="2.018697 0.495258 -2.970623"/><geometry><cylinder radius="0.006908" length="0.021966"/></geometry></collision>
    <inertial><origin xyz="0.000543 0.010140 -0.004185"/><mass value="0.01000"/><inertia ixx="1.9301e-06" ixy="0" ixz="0" iyy="1.9301e-06" iyz="0" izz="1.9301e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008622" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012614 0.012614 0.017244"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008622" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012614 0.012614 0.017244"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008622"/><mass value="0.01000"/><inertia ixx="2.9736e-07" ixy="0" ixz="0" iyy="2.9736e-07" iyz="0" izz="2.9736e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.004485" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005706"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004485" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005706"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004485"/><mass value="0.01000"/><inertia ixx="1.3025e-07" ixy="0" ixz="0" iyy="1.3025e-07" iyz="0" izz="1.3025e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="-0.004181 -0.009010 0.014303" rpy="-0.463285 -0.407444 2.036479"/><geometry><cylinder radius="0.007508" length="0.034828"/></geometry></visual>
    <collision><origin xyz="-0.004181 -0.009010 0.014303" rpy="-0.463285 -0.407444 2.036479"/><geometry><cylinder radius="0.007508" length="0.034828"/></geometry></collision>
    <inertial><origin xyz="-0.004181 -0.009010 0.014303"/><mass value="0.01000"/><inertia ixx="4.8518e-06" ixy="0" ixz="0" iyy="4.8518e-06" iyz="0" izz="4.8518e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.003082 0.010099 -0.004492" rpy="2.187377 -0.827139 2.364616"/><geometry><box size="0.013816 0.013816 0.022949"/></geometry></visual>
    <collision><origin xyz="0.003082 0.010099 -0.004492" rpy="2.187377 -0.827139 2.364616"/><geometry><box size="0.013816 0.013816 0.022949"/></geometry></collision>
    <inertial><origin xyz="0.003082 0.010099 -0.004492"/><mass value="0.01000"/><inertia ixx="5.2665e-07" ixy="0" ixz="0" iyy="5.2665e-07" iyz="0" izz="5.2665e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.002107 0.004925 0.001128" rpy="-1.359800 -0.182059 -0.442973"/><geometry><cylinder radius="0.006307" length="0.010949"/></geometry></visual>
    <collision><origin xyz="0.002107 0.004925 0.001128" rpy="-1.359800 -0.182059 -0.442973"/><geometry><cylinder radius="0.006307" length="0.010949"/></geometry></collision>
    <inertial><origin xyz="0.002107 0.004925 0.001128"/><mass value="0.01000"/><inertia ixx="4.7951e-07" ixy="0" ixz="0" iyy="4.7951e-07" iyz="0" izz="4.7951e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.037057 0.083348 -0.068671" rpy="1.841614 0.813258 2.405131"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.030981 0.060985 0.025748" rpy="1.716170 0.132086 2.621526"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.43981" upper="1.53974" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.067021 0.029150 -0.000553" rpy="2.242436 -1.094083 1.966410"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.43981" upper="1.53974" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="-0.000000 0.000000 0.063264" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.051902 0.022540 -0.046261" rpy="2.936079 -0.550416 0.908970"/>
    <axis xyz="-0.594587 -0.747323 0.296605"/>
    <limit lower="-1.53974" upper="0.43981" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.043988 -0.011872 0.058267" rpy="0.600809 0.301136 0.898731"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.20688" upper="-0.01768" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.019980" rpy="2.790661 1.416697 0.575201"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.011029 0.044358 -0.057032" rpy="-1.981759 0.310426 -0.655491"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.53974" upper="0.43981" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.032261" rpy="1.962221 -0.049486 -2.622120"/>
    <axis xyz="0.867018 0.149695 0.475259"/>
    <limit lower="-0.91000" upper="-0.09416" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.001087 0.020280 -0.008370" rpy="2.018697 0.495258 -2.970623"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19694" upper="0.73470" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.017244" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11466" upper="0.72003" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="-0.000000 0.000000 0.008970" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.006596 0.072192 -0.009310" rpy="-2.325157 -0.251435 -0.511195"/>
    <axis xyz="0.412273 -0.820369 -0.396264"/>
    <limit lower="-1.53974" upper="0.43981" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.008363 -0.018020 0.028606" rpy="1.844240 0.318058 -2.251899"/>
    <axis xyz="0.482715 -0.474652 -0.735997"/>
    <limit lower="-1.07000" upper="0.16540" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.006163 0.020198 -0.008984" rpy="-2.244153 -0.696109 1.724386"/>
    <axis xyz="-0.888549 0.421544 -0.181055"/>
    <limit lower="-1.44832" upper="0.05263" effort="2" velocity="4"/>
    <mimic joint="f4_j2" multiplier="1.13400" offset="-0.18493"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_tip"/>
    <origin xyz="0.004214 0.009851 0.002255" rpy="-1.359800 -0.182059 -0.442973"/>
  </joint>
</robot>
