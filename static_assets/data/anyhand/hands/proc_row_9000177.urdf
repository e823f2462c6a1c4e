<?xml version="1.0"?>
<robot name="proc_row_9000177">
  <link name="post">
    <visual><origin xyz="0.051404 -0.062131 -0.066422" rpy="-3.064618 0.879324 2.361785"/><geometry><cylinder radius="0.020692" length="0.208945"/></geometry></visual>
    <collision><origin xyz="0.051404 -0.062131 -0.066422" rpy="-3.064618 0.879324 2.361785"/><geometry><cylinder radius="0.020692" length="0.208945"/></geometry></collision>
    <inertial><origin xyz="0.051404 -0.062131 -0.066422"/><mass value="0.50000"/><inertia ixx="8.7316e-03" ixy="0" ixz="0" iyy="8.7316e-03" iyz="0" izz="8.7316e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.053192" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.079202 0.033500 0.106384"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.053192" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.079202 0.033500 0.106384"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.053192"/><mass value="0.30000"/><inertia ixx="3.3952e-04" ixy="0" ixz="0" iyy="3.3952e-04" iyz="0" izz="3.3952e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009731"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009731"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8937e-07" ixy="0" ixz="0" iyy="1.8937e-07" iyz="0" izz="1.8937e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.014504" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009731" length="0.029009"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014504" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009731" length="0.029009"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014504"/><mass value="0.01000"/><inertia ixx="3.3660e-06" ixy="0" ixz="0" iyy="3.3660e-06" iyz="0" izz="3.3660e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.001771 0.002620 -0.011022" rpy="3.035889 -0.259132 2.557932"/><geometry><box size="0.017904 0.017904 0.022933"/></geometry></visual>
    <collision><origin xyz="-0.001771 0.002620 -0.011022" rpy="3.035889 -0.259132 2.557932"/><geometry><box size="0.017904 0.017904 0.022933"/></geometry></collision>
    <inertial><origin xyz="-0.001771 0.002620 -0.011022"/><mass value="0.01000"/><inertia ixx="5.2593e-07" ixy="0" ixz="0" iyy="5.2593e-07" iyz="0" izz="5.2593e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.002902 -0.008681 -0.005753" rpy="2.818835 -0.975052 -1.509374"/><geometry><cylinder radius="0.008174" length="0.021621"/></geometry></visual>
    <collision><origin xyz="-0.002902 -0.008681 -0.005753" rpy="2.818835 -0.975052 -1.509374"/><geometry><cylinder radius="0.008174" length="0.021621"/></geometry></collision>
    <inertial><origin xyz="-0.002902 -0.008681 -0.005753"/><mass value="0.01000"/><inertia ixx="1.8699e-06" ixy="0" ixz="0" iyy="1.8699e-06" iyz="0" izz="1.8699e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023357" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017692 0.017692 0.046713"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023357" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017692 0.017692 0.046713"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023357"/><mass value="0.01000"/><inertia ixx="2.1821e-06" ixy="0" ixz="0" iyy="2.1821e-06" iyz="0" izz="2.1821e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004435 -0.003896 0.006549" rpy="-0.482410 -0.576322 -3.096829"/><geometry><cylinder radius="0.008138" length="0.017633"/></geometry></visual>
    <collision><origin xyz="0.004435 -0.003896 0.006549" rpy="-0.482410 -0.576322 -3.096829"/><geometry><cylinder radius="0.008138" length="0.017633"/></geometry></collision>
    <inertial><origin xyz="0.004435 -0.003896 0.006549"/><mass value="0.01000"/><inertia ixx="1.2437e-06" ixy="0" ixz="0" iyy="1.2437e-06" iyz="0" izz="1.2437e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.005291" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007431" length="0.010581"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005291" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007431" length="0.010581"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005291"/><mass value="0.01000"/><inertia ixx="4.4784e-07" ixy="0" ixz="0" iyy="4.4784e-07" iyz="0" izz="4.4784e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.002956 -0.001698 -0.001585" rpy="2.091164 0.558730 -0.754395"/><geometry><sphere radius="0.007519"/></geometry></visual>
    <collision><origin xyz="-0.002956 -0.001698 -0.001585" rpy="2.091164 0.558730 -0.754395"/><geometry><sphere radius="0.007519"/></geometry></collision>
    <inertial><origin xyz="-0.002956 -0.001698 -0.001585"/><mass value="0.00400"/><inertia ixx="9.0457e-08" ixy="0" ixz="0" iyy="9.0457e-08" iyz="0" izz="9.0457e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.014271 -0.021533 0.026943" rpy="0.375957 0.682456 -0.426303"/><geometry><box size="0.017692 0.017692 0.074653"/></geometry></visual>
    <collision><origin xyz="0.014271 -0.021533 0.026943" rpy="0.375957 0.682456 -0.426303"/><geometry><box size="0.017692 0.017692 0.074653"/></geometry></collision>
    <inertial><origin xyz="0.014271 -0.021533 0.026943"/><mass value="0.01000"/><inertia ixx="5.5730e-06" ixy="0" ixz="0" iyy="5.5730e-06" iyz="0" izz="5.5730e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="-3.064618 0.879324 2.361785"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="0.000000 0.031915 -0.018750" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.035657 -0.034406 0.027333" rpy="-1.570796 -0.000000 2.204940"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-1.07968" upper="1.07968" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11385" upper="1.23141" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.029009" rpy="2.908242 0.155106 2.525931"/>
    <axis xyz="0.806591 -0.532683 -0.256242"/>
    <limit lower="-0.90531" upper="0.14922" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.003543 0.005239 -0.022044" rpy="0.718884 -0.169446 -2.145254"/>
    <axis xyz="0.034444 -0.560067 0.827731"/>
    <limit lower="-0.16869" upper="0.83048" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.005803 -0.017362 -0.011506" rpy="-1.752579 -0.686086 1.812364"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.024080 -0.007799 0.117229" rpy="0.000000 -0.046388 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69668" upper="0.09906" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.046713" rpy="-0.536627 -0.527101 -2.892680"/>
    <axis xyz="-0.837633 -0.037520 0.544943"/>
    <limit lower="-0.07064" upper="0.94830" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.008870 -0.007791 0.013098" rpy="-0.482410 -0.576322 -3.096829"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86977" upper="-0.04066" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.010581" rpy="-2.321697 0.904731 -0.008662"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.024080 0.002658 0.117229" rpy="-0.686127 -0.405228 0.704886"/>
    <axis xyz="-0.706572 0.320893 0.630701"/>
    <limit lower="-1.25444" upper="0.11444" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.028541 -0.043066 0.053886" rpy="2.146305 0.919720 2.013211"/>
  </joint>
</robot>
