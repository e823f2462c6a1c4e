<?xml version="1.0"?>
<robot name="proc_row_9000001">
  <link name="palm">
    <visual><origin xyz="-0.009214 -0.033523 0.004134" rpy="1.299100 1.115223 -0.513379"/><geometry><box size="0.062695 0.016378 0.070022"/></geometry></visual>
    <collision><origin xyz="-0.009214 -0.033523 0.004134" rpy="1.299100 1.115223 -0.513379"/><geometry><box size="0.062695 0.016378 0.070022"/></geometry></collision>
    <inertial><origin xyz="-0.009214 -0.033523 0.004134"/><mass value="0.30000"/><inertia ixx="1.4709e-04" ixy="0" ixz="0" iyy="1.4709e-04" iyz="0" izz="1.4709e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.008791 0.320086 0.146601"/><geometry><sphere radius="0.009339"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.008791 0.320086 0.146601"/><geometry><sphere radius="0.009339"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7444e-07" ixy="0" ixz="0" iyy="1.7444e-07" iyz="0" izz="1.7444e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000938 -0.028756 -0.006509" rpy="-1.940707 0.914315 2.876168"/><geometry><box size="0.018678 0.018678 0.058997"/></geometry></visual>
    <collision><origin xyz="0.000938 -0.028756 -0.006509" rpy="-1.940707 0.914315 2.876168"/><geometry><box size="0.018678 0.018678 0.058997"/></geometry></collision>
    <inertial><origin xyz="0.000938 -0.028756 -0.006509"/><mass value="0.01000"/><inertia ixx="3.4807e-06" ixy="0" ixz="0" iyy="3.4807e-06" iyz="0" izz="3.4807e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.010638 0.004973 0.005062" rpy="1.132240 -0.370210 2.176186"/><geometry><cylinder radius="0.008592" length="0.025574"/></geometry></visual>
    <collision><origin xyz="0.010638 0.004973 0.005062" rpy="1.132240 -0.370210 2.176186"/><geometry><cylinder radius="0.008592" length="0.025574"/></geometry></collision>
    <inertial><origin xyz="0.010638 0.004973 0.005062"/><mass value="0.01000"/><inertia ixx="2.6162e-06" ixy="0" ixz="0" iyy="2.6162e-06" iyz="0" izz="2.6162e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007476 0.021621 0.014734" rpy="0.953880 0.359867 -3.053440"/><geometry><box size="0.016980 0.016980 0.054422"/></geometry></visual>
    <collision><origin xyz="-0.007476 0.021621 0.014734" rpy="0.953880 0.359867 -3.053440"/><geometry><box size="0.016980 0.016980 0.054422"/></geometry></collision>
    <inertial><origin xyz="-0.007476 0.021621 0.014734"/><mass value="0.01000"/><inertia ixx="2.9617e-06" ixy="0" ixz="0" iyy="2.9617e-06" iyz="0" izz="2.9617e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.026902" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015622 0.015622 0.053803"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026902" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015622 0.015622 0.053803"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026902"/><mass value="0.01000"/><inertia ixx="2.8948e-06" ixy="0" ixz="0" iyy="2.8948e-06" iyz="0" izz="2.8948e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014535" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016980 0.016980 0.029071"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014535" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016980 0.016980 0.029071"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014535"/><mass value="0.01000"/><inertia ixx="8.4511e-07" ixy="0" ixz="0" iyy="8.4511e-07" iyz="0" izz="8.4511e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.010508 -0.006725 0.007021" rpy="-0.568969 -0.949409 -3.044406"/><geometry><cylinder radius="0.007811" length="0.028631"/></geometry></visual>
    <collision><origin xyz="0.010508 -0.006725 0.007021" rpy="-0.568969 -0.949409 -3.044406"/><geometry><cylinder radius="0.007811" length="0.028631"/></geometry></collision>
    <inertial><origin xyz="0.010508 -0.006725 0.007021"/><mass value="0.01000"/><inertia ixx="3.2790e-06" ixy="0" ixz="0" iyy="3.2790e-06" iyz="0" izz="3.2790e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.009198" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007132" length="0.018396"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009198" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007132" length="0.018396"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009198"/><mass value="0.01000"/><inertia ixx="1.3536e-06" ixy="0" ixz="0" iyy="1.3536e-06" iyz="0" izz="1.3536e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000791 0.001962 0.008692" rpy="-0.072004 -0.227826 -0.878691"/><geometry><cylinder radius="0.006453" length="0.017891"/></geometry></visual>
    <collision><origin xyz="-0.000791 0.001962 0.008692" rpy="-0.072004 -0.227826 -0.878691"/><geometry><cylinder radius="0.006453" length="0.017891"/></geometry></collision>
    <inertial><origin xyz="-0.000791 0.001962 0.008692"/><mass value="0.01000"/><inertia ixx="1.2804e-06" ixy="0" ixz="0" iyy="1.2804e-06" iyz="0" izz="1.2804e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.030371" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008490" length="0.060742"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030371" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008490" length="0.060742"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030371"/><mass value="0.01000"/><inertia ixx="1.4758e-05" ixy="0" ixz="0" iyy="1.4758e-05" iyz="0" izz="1.4758e-05"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.001721 -0.021678 0.005951" rpy="-0.271697 1.115223 -0.513379"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.037094 -0.009117 0.018177" rpy="0.054798 -1.159492 -0.370630"/>
    <axis xyz="-0.148807 0.988831 -0.008345"/>
    <limit lower="-0.94799" upper="0.94799" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.525221 -0.210289 2.316253"/>
    <axis xyz="-0.588960 0.160102 -0.792145"/>
    <limit lower="0.09709" upper="1.31373" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.001875 -0.057513 -0.013018" rpy="-2.701502 -0.335570 -1.349263"/>
    <axis xyz="-0.530528 0.766572 0.361811"/>
    <limit lower="0.08383" upper="1.32998" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.94206" offset="0.04237"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.026694 -0.073638 0.025226" rpy="-0.127567 -0.784612 2.344813"/>
    <axis xyz="-0.932309 -0.082399 -0.352150"/>
    <limit lower="-0.16911" upper="1.43089" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.014952 0.043242 0.029468" rpy="0.953880 0.359867 -3.053440"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17281" upper="1.21913" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.019818 -0.077386 0.010163" rpy="1.197197 1.098154 -0.627307"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04694" upper="0.97983" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.029071" rpy="-0.763851 -0.824228 -2.592853"/>
    <axis xyz="-0.579416 -0.056489 0.813072"/>
    <limit lower="-0.00722" upper="0.81234" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.021016 -0.013450 0.014042" rpy="-0.568969 -0.949409 -3.044406"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74688" upper="0.11048" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.018396" rpy="0.222032 0.088488 0.896803"/>
    <axis xyz="0.621669 -0.750010 0.225860"/>
    <limit lower="0.13330" upper="1.23373" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-1.16688" offset="0.31222"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.017137 -0.080228 -0.006908" rpy="1.446148 1.129456 -0.350267"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14425" upper="0.07405" effort="2" velocity="4"/>
  </joint>
</robot>
