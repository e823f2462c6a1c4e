<?xml version="1.0"?>
<robot name="proc_row_9000343">
  <link name="post">
    <visual><origin xyz="-0.042825 0.039459 -0.021460" rpy="-2.397540 1.081510 0.061896"/><geometry><cylinder radius="0.024387" length="0.124122"/></geometry></visual>
    <collision><origin xyz="-0.042825 0.039459 -0.021460" rpy="-2.397540 1.081510 0.061896"/><geometry><cylinder radius="0.024387" length="0.124122"/></geometry></collision>
    <inertial><origin xyz="-0.042825 0.039459 -0.021460"/><mass value="0.50000"/><inertia ixx="3.0812e-03" ixy="0" ixz="0" iyy="3.0812e-03" iyz="0" izz="3.0812e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.042418" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.037134" length="0.084837"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042418" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.037134" length="0.084837"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042418"/><mass value="0.30000"/><inertia ixx="8.6367e-04" ixy="0" ixz="0" iyy="8.6367e-04" iyz="0" izz="8.6367e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.006073 -0.001733 -0.003020" rpy="2.017225 0.035441 -1.275895"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.006073 -0.001733 -0.003020" rpy="2.017225 0.035441 -1.275895"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.006073 -0.001733 -0.003020"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008347"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008347"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3934e-07" ixy="0" ixz="0" iyy="1.3934e-07" iyz="0" izz="1.3934e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.004332 -0.013456 0.012078" rpy="0.391581 0.791466 -1.356333"/><geometry><box size="0.016694 0.016694 0.037186"/></geometry></visual>
    <collision><origin xyz="-0.004332 -0.013456 0.012078" rpy="0.391581 0.791466 -1.356333"/><geometry><box size="0.016694 0.016694 0.037186"/></geometry></collision>
    <inertial><origin xyz="-0.004332 -0.013456 0.012078"/><mass value="0.01000"/><inertia ixx="1.3828e-06" ixy="0" ixz="0" iyy="1.3828e-06" iyz="0" izz="1.3828e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015602" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007679" length="0.031204"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015602" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007679" length="0.031204"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015602"/><mass value="0.01000"/><inertia ixx="3.8948e-06" ixy="0" ixz="0" iyy="3.8948e-06" iyz="0" izz="3.8948e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010582" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014023 0.014023 0.021163"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010582" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014023 0.014023 0.021163"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010582"/><mass value="0.01000"/><inertia ixx="4.4788e-07" ixy="0" ixz="0" iyy="4.4788e-07" iyz="0" izz="4.4788e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000012 0.006113 -0.013593" rpy="-2.818385 0.277218 -0.687017"/><geometry><cylinder radius="0.007588" length="0.029808"/></geometry></visual>
    <collision><origin xyz="0.000012 0.006113 -0.013593" rpy="-2.818385 0.277218 -0.687017"/><geometry><cylinder radius="0.007588" length="0.029808"/></geometry></collision>
    <inertial><origin xyz="0.000012 0.006113 -0.013593"/><mass value="0.01000"/><inertia ixx="3.5541e-06" ixy="0" ixz="0" iyy="3.5541e-06" iyz="0" izz="3.5541e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014828" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013962 0.013962 0.029657"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014828" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013962 0.013962 0.029657"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014828"/><mass value="0.01000"/><inertia ixx="8.7953e-07" ixy="0" ixz="0" iyy="8.7953e-07" iyz="0" izz="8.7953e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005457" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012748 0.012748 0.010913"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005457" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012748 0.012748 0.010913"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005457"/><mass value="0.01000"/><inertia ixx="1.6251e-07" ixy="0" ixz="0" iyy="1.6251e-07" iyz="0" izz="1.6251e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.005260" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005767" length="0.010520"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005260" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005767" length="0.010520"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005260"/><mass value="0.01000"/><inertia ixx="4.4266e-07" ixy="0" ixz="0" iyy="4.4266e-07" iyz="0" izz="4.4266e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.002697 -0.001678 -0.000557" rpy="1.747596 0.189377 1.047836"/><geometry><sphere radius="0.006450"/></geometry></visual>
    <collision><origin xyz="0.002697 -0.001678 -0.000557" rpy="1.747596 0.189377 1.047836"/><geometry><sphere radius="0.006450"/></geometry></collision>
    <inertial><origin xyz="0.002697 -0.001678 -0.000557"/><mass value="0.00400"/><inertia ixx="6.6561e-08" ixy="0" ixz="0" iyy="6.6561e-08" iyz="0" izz="6.6561e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.025806" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015176 0.015176 0.051611"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025806" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015176 0.015176 0.051611"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025806"/><mass value="0.01000"/><inertia ixx="2.6637e-06" ixy="0" ixz="0" iyy="2.6637e-06" iyz="0" izz="2.6637e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.022261" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006981" length="0.044521"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022261" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006981" length="0.044521"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022261"/><mass value="0.01000"/><inertia ixx="7.9286e-06" ixy="0" ixz="0" iyy="7.9286e-06" iyz="0" izz="7.9286e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.005606" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006374"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005606" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006374"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005606"/><mass value="0.01000"/><inertia ixx="1.6251e-07" ixy="0" ixz="0" iyy="1.6251e-07" iyz="0" izz="1.6251e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.024811 0.111223 -2.813176"/>
    <axis xyz="0.352630 0.887863 -0.295552"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.426395 -0.300034 -1.948858"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.025451 -0.039134" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.037134 0.025451" rpy="2.970160 -0.415689 -1.247703"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="0.075677 0.051794 0.035792" rpy="1.140035 0.126144 2.206812"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.77371" upper="0.77371" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.839297 0.235128 1.416379"/>
    <axis xyz="-0.149573 0.686703 0.711384"/>
    <limit lower="-1.21562" upper="0.12596" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.008663 -0.026912 0.024156" rpy="0.391581 0.791466 -1.356333"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07011" upper="1.19417" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.031204" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83694" upper="0.09887" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.021163" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.054850 0.037049 -0.045530" rpy="-0.004210 -0.203451 -0.574599"/>
    <axis xyz="-0.743623 0.610019 0.273681"/>
    <limit lower="-0.85731" upper="0.03529" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000024 0.012226 -0.027186" rpy="-2.818385 0.277218 -0.687017"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67582" upper="0.08767" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.029657" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05421" upper="0.65421" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.010913" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.22951" upper="1.01548" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="1.14328" offset="0.21754"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.010520" rpy="-1.891313 -0.990506 0.463105"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.065656 0.002969 -0.046589" rpy="-2.695150 0.036262 -1.275502"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02017" upper="0.91086" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.051611" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09579" upper="0.69579" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.044521" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.96335" upper="-0.12852" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-1.22471" offset="-0.06121"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.011212" rpy="-2.209785 -0.416280 1.684609"/>
  </joint>
</robot>
