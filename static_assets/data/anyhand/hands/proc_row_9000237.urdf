<?xml version="1.0"?>
<robot name="proc_row_9000237">
  <link name="post">
    <visual><origin xyz="0.018545 0.070069 -0.070068" rpy="2.614154 -0.636227 2.087529"/><geometry><cylinder radius="0.014612" length="0.201625"/></geometry></visual>
    <collision><origin xyz="0.018545 0.070069 -0.070068" rpy="2.614154 -0.636227 2.087529"/><geometry><cylinder radius="0.014612" length="0.201625"/></geometry></collision>
    <inertial><origin xyz="0.018545 0.070069 -0.070068"/><mass value="0.50000"/><inertia ixx="8.1305e-03" ixy="0" ixz="0" iyy="8.1305e-03" iyz="0" izz="8.1305e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.037482" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.083923 0.020186 0.074963"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037482" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.083923 0.020186 0.074963"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037482"/><mass value="0.30000"/><inertia ixx="2.1129e-04" ixy="0" ixz="0" iyy="2.1129e-04" iyz="0" izz="2.1129e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.439911 0.334799 0.528924"/><geometry><sphere radius="0.007128"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.439911 0.334799 0.528924"/><geometry><sphere radius="0.007128"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0161e-07" ixy="0" ixz="0" iyy="1.0161e-07" iyz="0" izz="1.0161e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.027021" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014255 0.014255 0.054041"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027021" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014255 0.014255 0.054041"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027021"/><mass value="0.01000"/><inertia ixx="2.9204e-06" ixy="0" ixz="0" iyy="2.9204e-06" iyz="0" izz="2.9204e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.006194" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006557" length="0.012387"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006194" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006557" length="0.012387"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006194"/><mass value="0.01000"/><inertia ixx="6.1380e-07" ixy="0" ixz="0" iyy="6.1380e-07" iyz="0" izz="6.1380e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.002442 -0.011320 -0.001722" rpy="1.718759 -0.067016 0.202465"/><geometry><cylinder radius="0.006480" length="0.023415"/></geometry></visual>
    <collision><origin xyz="0.002442 -0.011320 -0.001722" rpy="1.718759 -0.067016 0.202465"/><geometry><cylinder radius="0.006480" length="0.023415"/></geometry></collision>
    <inertial><origin xyz="0.002442 -0.011320 -0.001722"/><mass value="0.01000"/><inertia ixx="2.1931e-06" ixy="0" ixz="0" iyy="2.1931e-06" iyz="0" izz="2.1931e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.003470 -0.005184 -0.005053" rpy="-2.441065 -0.603630 -1.959186"/><geometry><cylinder radius="0.005961" length="0.016057"/></geometry></visual>
    <collision><origin xyz="0.003470 -0.005184 -0.005053" rpy="-2.441065 -0.603630 -1.959186"/><geometry><cylinder radius="0.005961" length="0.016057"/></geometry></collision>
    <inertial><origin xyz="0.003470 -0.005184 -0.005053"/><mass value="0.01000"/><inertia ixx="1.0313e-06" ixy="0" ixz="0" iyy="1.0313e-06" iyz="0" izz="1.0313e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.006915" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010886 0.010886 0.013831"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006915" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010886 0.010886 0.013831"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006915"/><mass value="0.01000"/><inertia ixx="1.9128e-07" ixy="0" ixz="0" iyy="1.9128e-07" iyz="0" izz="1.9128e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.004116" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.004925" length="0.008231"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004116" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.004925" length="0.008231"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004116"/><mass value="0.01000"/><inertia ixx="2.7100e-07" ixy="0" ixz="0" iyy="2.7100e-07" iyz="0" izz="2.7100e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.006236 -0.016358 -0.000333" rpy="1.590441 -0.251828 0.359326"/><geometry><box size="0.012959 0.012959 0.035020"/></geometry></visual>
    <collision><origin xyz="0.006236 -0.016358 -0.000333" rpy="1.590441 -0.251828 0.359326"/><geometry><box size="0.012959 0.012959 0.035020"/></geometry></collision>
    <inertial><origin xyz="0.006236 -0.016358 -0.000333"/><mass value="0.01000"/><inertia ixx="1.2264e-06" ixy="0" ixz="0" iyy="1.2264e-06" iyz="0" izz="1.2264e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.001414 0.003493 -0.008052" rpy="-2.952255 0.397092 -1.495252"/><geometry><box size="0.011923 0.011923 0.017780"/></geometry></visual>
    <collision><origin xyz="0.001414 0.003493 -0.008052" rpy="-2.952255 0.397092 -1.495252"/><geometry><box size="0.011923 0.011923 0.017780"/></geometry></collision>
    <inertial><origin xyz="0.001414 0.003493 -0.008052"/><mass value="0.01000"/><inertia ixx="3.1614e-07" ixy="0" ixz="0" iyy="3.1614e-07" iyz="0" izz="3.1614e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.005329" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005443" length="0.010659"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005329" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005443" length="0.010659"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005329"/><mass value="0.01000"/><inertia ixx="4.5443e-07" ixy="0" ixz="0" iyy="4.5443e-07" iyz="0" izz="4.5443e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.004524" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.009849 0.009849 0.009048"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004524" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.009849 0.009849 0.009048"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004524"/><mass value="0.01000"/><inertia ixx="9.7006e-08" ixy="0" ixz="0" iyy="9.7006e-08" iyz="0" izz="9.7006e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.030303" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006480" length="0.060606"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030303" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006480" length="0.060606"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030303"/><mass value="0.01000"/><inertia ixx="1.4692e-05" ixy="0" ixz="0" iyy="1.4692e-05" iyz="0" izz="1.4692e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.024362" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011923 0.011923 0.048723"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024362" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011923 0.011923 0.048723"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024362"/><mass value="0.01000"/><inertia ixx="2.3739e-06" ixy="0" ixz="0" iyy="2.3739e-06" iyz="0" izz="2.3739e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.025688" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006480" length="0.051376"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025688" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006480" length="0.051376"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025688"/><mass value="0.01000"/><inertia ixx="1.0558e-05" ixy="0" ixz="0" iyy="1.0558e-05" iyz="0" izz="1.0558e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.001944 0.008751 -0.015062" rpy="2.650278 0.225869 -2.526646"/><geometry><cylinder radius="0.005961" length="0.035055"/></geometry></visual>
    <collision><origin xyz="-0.001944 0.008751 -0.015062" rpy="2.650278 0.225869 -2.526646"/><geometry><cylinder radius="0.005961" length="0.035055"/></geometry></collision>
    <inertial><origin xyz="-0.001944 0.008751 -0.015062"/><mass value="0.01000"/><inertia ixx="4.9154e-06" ixy="0" ixz="0" iyy="4.9154e-06" iyz="0" izz="4.9154e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011048" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010886 0.010886 0.022095"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011048" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010886 0.010886 0.022095"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011048"/><mass value="0.01000"/><inertia ixx="4.8821e-07" ixy="0" ixz="0" iyy="4.8821e-07" iyz="0" izz="4.8821e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-2.988354 -0.659996 0.362466"/>
    <axis xyz="0.266653 -0.868691 -0.417458"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.022723 0.009913 -0.006113" rpy="1.797553 0.430646 -1.272967"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.034016 -0.028362 0.017608" rpy="0.898823 0.203686 2.137178"/>
    <axis xyz="0.202280 -0.766417 -0.609662"/>
    <limit lower="0.00000" upper="0.90483" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-2.439911 0.334799 0.528924"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.29280" upper="0.19564" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.054041" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92828" upper="-0.09853" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.028334 -0.001551 0.083443" rpy="-1.719104 -0.281179 -0.036686"/>
    <axis xyz="0.977375 0.200633 0.066966"/>
    <limit lower="-0.16955" upper="0.68090" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.004883 -0.022640 -0.003444" rpy="-3.130059 1.166730 -2.059993"/>
    <axis xyz="0.311775 0.761962 -0.567635"/>
    <limit lower="-0.65762" upper="-0.00900" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.006941 -0.010369 -0.010106" rpy="-2.441065 -0.603630 -1.959186"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67822" upper="0.01830" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.013831" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.55230" upper="0.19436" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.008231" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.009445 -0.002651 0.083443" rpy="-1.569737 -0.441726 -0.253028"/>
    <axis xyz="0.906607 0.340552 0.249175"/>
    <limit lower="-0.01697" upper="0.59893" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.012473 -0.032717 -0.000666" rpy="-2.374926 1.220460 -0.059654"/>
    <axis xyz="0.069600 -0.919559 -0.386738"/>
    <limit lower="-0.16453" upper="0.49544" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.90919" offset="-0.09910"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.002827 0.006987 -0.016104" rpy="-2.952255 0.397092 -1.495252"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84632" upper="-0.06617" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.10433" offset="-0.13491"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.010659" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.31049" upper="1.02280" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.99417" offset="0.37736"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.009445 -0.000111 0.083443" rpy="0.000000 -0.038539 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.39161" upper="0.09010" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.060606" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05932" upper="1.18977" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.048723" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.028334 -0.004161 0.083443" rpy="0.000000 0.041901 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12856" upper="1.10528" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.051376" rpy="2.615250 0.111120 -2.499756"/>
    <axis xyz="0.796057 0.562261 0.223954"/>
    <limit lower="-0.79123" upper="-0.01002" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.003887 0.017502 -0.030123" rpy="2.650278 0.225869 -2.526646"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.71767" upper="-0.06825" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.022095" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
