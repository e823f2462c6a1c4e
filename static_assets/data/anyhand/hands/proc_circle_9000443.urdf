<?xml version="1.0"?>
<robot name="proc_circle_9000443">
  <link name="post">
    <visual><origin xyz="0.018737 -0.001711 0.031626" rpy="0.082660 0.530886 0.071124"/><geometry><cylinder radius="0.020850" length="0.073598"/></geometry></visual>
    <collision><origin xyz="0.018737 -0.001711 0.031626" rpy="0.082660 0.530886 0.071124"/><geometry><cylinder radius="0.020850" length="0.073598"/></geometry></collision>
    <inertial><origin xyz="0.018737 -0.001711 0.031626"/><mass value="0.50000"/><inertia ixx="1.0833e-03" ixy="0" ixz="0" iyy="1.0833e-03" iyz="0" izz="1.0833e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014362" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.088087 0.088087 0.028723"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014362" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.088087 0.088087 0.028723"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014362"/><mass value="0.30000"/><inertia ixx="2.3278e-04" ixy="0" ixz="0" iyy="2.3278e-04" iyz="0" izz="2.3278e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000526 -0.006091 0.011602" rpy="-0.195777 0.446654 -2.087332"/><geometry><cylinder radius="0.008557" length="0.026229"/></geometry></visual>
    <collision><origin xyz="-0.000526 -0.006091 0.011602" rpy="-0.195777 0.446654 -2.087332"/><geometry><cylinder radius="0.008557" length="0.026229"/></geometry></collision>
    <inertial><origin xyz="-0.000526 -0.006091 0.011602"/><mass value="0.01000"/><inertia ixx="2.7518e-06" ixy="0" ixz="0" iyy="2.7518e-06" iyz="0" izz="2.7518e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008996" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007873" length="0.017991"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008996" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007873" length="0.017991"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008996"/><mass value="0.01000"/><inertia ixx="1.2947e-06" ixy="0" ixz="0" iyy="1.2947e-06" iyz="0" izz="1.2947e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.005816" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007188" length="0.011632"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005816" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007188" length="0.011632"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005816"/><mass value="0.01000"/><inertia ixx="5.4124e-07" ixy="0" ixz="0" iyy="5.4124e-07" iyz="0" izz="5.4124e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.004470" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006504"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004470" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006504"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004470"/><mass value="0.01000"/><inertia ixx="1.6919e-07" ixy="0" ixz="0" iyy="1.6919e-07" iyz="0" izz="1.6919e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.016538 -0.007220 -0.006251" rpy="2.443070 1.129168 -0.336909"/><geometry><cylinder radius="0.008557" length="0.038194"/></geometry></visual>
    <collision><origin xyz="-0.016538 -0.007220 -0.006251" rpy="2.443070 1.129168 -0.336909"/><geometry><cylinder radius="0.008557" length="0.038194"/></geometry></collision>
    <inertial><origin xyz="-0.016538 -0.007220 -0.006251"/><mass value="0.01000"/><inertia ixx="5.8352e-06" ixy="0" ixz="0" iyy="5.8352e-06" iyz="0" izz="5.8352e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.007187" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015746 0.015746 0.014374"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007187" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015746 0.015746 0.014374"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007187"/><mass value="0.01000"/><inertia ixx="2.4793e-07" ixy="0" ixz="0" iyy="2.4793e-07" iyz="0" izz="2.4793e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.004519" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007188"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004519" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007188"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004519"/><mass value="0.01000"/><inertia ixx="2.0668e-07" ixy="0" ixz="0" iyy="2.0668e-07" iyz="0" izz="2.0668e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018751" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017115 0.017115 0.037503"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018751" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017115 0.017115 0.037503"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018751"/><mass value="0.01000"/><inertia ixx="1.4065e-06" ixy="0" ixz="0" iyy="1.4065e-06" iyz="0" izz="1.4065e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.008349 0.008580 -0.005754" rpy="2.718198 -1.075667 1.272372"/><geometry><box size="0.015746 0.015746 0.026566"/></geometry></visual>
    <collision><origin xyz="0.008349 0.008580 -0.005754" rpy="2.718198 -1.075667 1.272372"/><geometry><box size="0.015746 0.015746 0.026566"/></geometry></collision>
    <inertial><origin xyz="0.008349 0.008580 -0.005754"/><mass value="0.01000"/><inertia ixx="7.0577e-07" ixy="0" ixz="0" iyy="7.0577e-07" iyz="0" izz="7.0577e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.013158" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014376 0.014376 0.026317"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013158" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014376 0.014376 0.026317"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013158"/><mass value="0.01000"/><inertia ixx="6.9256e-07" ixy="0" ixz="0" iyy="6.9256e-07" iyz="0" izz="6.9256e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000000 0.000000 0.009301" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006504" length="0.018602"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009301" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006504" length="0.018602"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009301"/><mass value="0.01000"/><inertia ixx="1.3841e-06" ixy="0" ixz="0" iyy="1.3841e-06" iyz="0" izz="1.3841e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.006577 0.014949 -0.013138" rpy="2.256883 0.145868 2.845585"/><geometry><cylinder radius="0.008557" length="0.041920"/></geometry></visual>
    <collision><origin xyz="0.006577 0.014949 -0.013138" rpy="2.256883 0.145868 2.845585"/><geometry><cylinder radius="0.008557" length="0.041920"/></geometry></collision>
    <inertial><origin xyz="0.006577 0.014949 -0.013138"/><mass value="0.01000"/><inertia ixx="7.0293e-06" ixy="0" ixz="0" iyy="7.0293e-06" iyz="0" izz="7.0293e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017489" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007873" length="0.034977"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017489" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007873" length="0.034977"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017489"/><mass value="0.01000"/><inertia ixx="4.8936e-06" ixy="0" ixz="0" iyy="4.8936e-06" iyz="0" izz="4.8936e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008431" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014376 0.014376 0.016863"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008431" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014376 0.014376 0.016863"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008431"/><mass value="0.01000"/><inertia ixx="2.8435e-07" ixy="0" ixz="0" iyy="2.8435e-07" iyz="0" izz="2.8435e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 0.000000 0.001451" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006504" length="0.002901"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.001451" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006504" length="0.002901"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.001451"/><mass value="0.01000"/><inertia ixx="1.6919e-07" ixy="0" ixz="0" iyy="1.6919e-07" iyz="0" izz="1.6919e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001018 0.000093 -0.001719" rpy="2.609212 0.071262 -1.541594"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.029120 -0.004630 0.039281" rpy="-0.473151 0.060823 0.304886"/>
    <axis xyz="0.445421 0.784232 0.431950"/>
    <limit lower="-0.86330" upper="0.48444" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.001052 -0.012183 0.023204" rpy="-0.195777 0.446654 -2.087332"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.52980" upper="0.86832" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.96318" offset="-0.01319"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.017991" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.40653" upper="1.06625" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.01857" offset="0.13691"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.011632" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.12300" upper="0.43094" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.07880" offset="-0.14167"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.008939" rpy="-0.549706 -0.135396 -0.587245"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.011012 0.027353 0.039281" rpy="-2.403331 1.084882 0.145417"/>
    <axis xyz="-0.403384 0.141290 0.904057"/>
    <limit lower="-0.84392" upper="0.37357" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.033076 -0.014440 -0.012501" rpy="2.443070 1.129168 -0.336909"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74017" upper="0.17835" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.014374" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78744" upper="0.25710" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.02833" offset="0.02370"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.009038" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.028777 0.006430 0.039281" rpy="-0.290312 -0.000000 1.350977"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.28665" upper="0.73854" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.037503" rpy="2.161530 -0.679700 1.390199"/>
    <axis xyz="-0.139700 -0.454145 -0.879907"/>
    <limit lower="-0.64291" upper="-0.04291" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.016699 0.017161 -0.011508" rpy="2.718198 -1.075667 1.272372"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66514" upper="0.12195" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 0.000000 0.026317" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73639" upper="-0.09996" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="0.68153" offset="-0.23307"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.010056 -0.027719 0.039281" rpy="2.450228 -0.303128 -0.478046"/>
    <axis xyz="0.946351 -0.288606 0.145351"/>
    <limit lower="-0.72525" upper="0.39929" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.013154 0.029898 -0.026275" rpy="2.256883 0.145868 2.845585"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.63505" upper="0.01953" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.034977" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07848" upper="0.78271" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.016863" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.84163" upper="0.04638" effort="2" velocity="4"/>
  </joint>
</robot>
