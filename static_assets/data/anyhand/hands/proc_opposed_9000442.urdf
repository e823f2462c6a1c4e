<?xml version="1.0"?>
<robot name="proc_opposed_9000442">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.001829 -0.009165 -0.008098" rpy="3.083834 0.855353 1.297362"/><geometry><box size="0.040183 0.103853 0.024733"/></geometry></visual>
    <collision><origin xyz="-0.001829 -0.009165 -0.008098" rpy="3.083834 0.855353 1.297362"/><geometry><box size="0.040183 0.103853 0.024733"/></geometry></collision>
    <inertial><origin xyz="-0.001829 -0.009165 -0.008098"/><mass value="0.30000"/><inertia ixx="3.2356e-04" ixy="0" ixz="0" iyy="3.2356e-04" iyz="0" izz="3.2356e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.001058 -0.003495 0.001632" rpy="1.150502 -0.001710 0.294654"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.001058 -0.003495 0.001632" rpy="1.150502 -0.001710 0.294654"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.001058 -0.003495 0.001632"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008297"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008297"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3769e-07" ixy="0" ixz="0" iyy="1.3769e-07" iyz="0" izz="1.3769e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.006224 -0.020067 0.013116" rpy="-0.965995 0.372651 3.087356"/><geometry><box size="0.016595 0.016595 0.049536"/></geometry></visual>
    <collision><origin xyz="-0.006224 -0.020067 0.013116" rpy="-0.965995 0.372651 3.087356"/><geometry><box size="0.016595 0.016595 0.049536"/></geometry></collision>
    <inertial><origin xyz="-0.006224 -0.020067 0.013116"/><mass value="0.01000"/><inertia ixx="2.4538e-06" ixy="0" ixz="0" iyy="2.4538e-06" iyz="0" izz="2.4538e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.006341 -0.014269 -0.009589" rpy="2.160835 0.346636 -0.194461"/><geometry><box size="0.015267 0.015267 0.036648"/></geometry></visual>
    <collision><origin xyz="-0.006341 -0.014269 -0.009589" rpy="2.160835 0.346636 -0.194461"/><geometry><box size="0.015267 0.015267 0.036648"/></geometry></collision>
    <inertial><origin xyz="-0.006341 -0.014269 -0.009589"/><mass value="0.01000"/><inertia ixx="1.3431e-06" ixy="0" ixz="0" iyy="1.3431e-06" iyz="0" izz="1.3431e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.010128" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006970" length="0.020256"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010128" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006970" length="0.020256"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010128"/><mass value="0.01000"/><inertia ixx="1.6413e-06" ixy="0" ixz="0" iyy="1.6413e-06" iyz="0" izz="1.6413e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.657590 -0.944970 1.161406"/><geometry><sphere radius="0.008297"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.657590 -0.944970 1.161406"/><geometry><sphere radius="0.008297"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3769e-07" ixy="0" ixz="0" iyy="1.3769e-07" iyz="0" izz="1.3769e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.022920 0.023711 -0.012291" rpy="-1.943704 -0.288821 0.879390"/><geometry><cylinder radius="0.008297" length="0.070388"/></geometry></visual>
    <collision><origin xyz="-0.022920 0.023711 -0.012291" rpy="-1.943704 -0.288821 0.879390"/><geometry><cylinder radius="0.008297" length="0.070388"/></geometry></collision>
    <inertial><origin xyz="-0.022920 0.023711 -0.012291"/><mass value="0.01000"/><inertia ixx="1.9818e-05" ixy="0" ixz="0" iyy="1.9818e-05" iyz="0" izz="1.9818e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.223974 -0.288571 -2.486847"/><geometry><sphere radius="0.008297"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.223974 -0.288571 -2.486847"/><geometry><sphere radius="0.008297"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3769e-07" ixy="0" ixz="0" iyy="1.3769e-07" iyz="0" izz="1.3769e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.017366" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016595 0.016595 0.034732"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017366" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016595 0.016595 0.034732"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017366"/><mass value="0.01000"/><inertia ixx="1.2063e-06" ixy="0" ixz="0" iyy="1.2063e-06" iyz="0" izz="1.2063e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.008184 -0.008029 0.012096" rpy="-0.753553 -0.097685 -2.450234"/><geometry><cylinder radius="0.007634" length="0.033333"/></geometry></visual>
    <collision><origin xyz="0.008184 -0.008029 0.012096" rpy="-0.753553 -0.097685 -2.450234"/><geometry><cylinder radius="0.007634" length="0.033333"/></geometry></collision>
    <inertial><origin xyz="0.008184 -0.008029 0.012096"/><mass value="0.01000"/><inertia ixx="4.4443e-06" ixy="0" ixz="0" iyy="4.4443e-06" iyz="0" izz="4.4443e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.014112" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006970" length="0.028225"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014112" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006970" length="0.028225"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014112"/><mass value="0.01000"/><inertia ixx="3.1865e-06" ixy="0" ixz="0" iyy="3.1865e-06" iyz="0" izz="3.1865e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.001237 0.001793 -0.000360" rpy="1.746333 0.365317 -2.474335"/><geometry><box size="0.012612 0.012612 0.004416"/></geometry></visual>
    <collision><origin xyz="-0.001237 0.001793 -0.000360" rpy="1.746333 0.365317 -2.474335"/><geometry><box size="0.012612 0.012612 0.004416"/></geometry></collision>
    <inertial><origin xyz="-0.001237 0.001793 -0.000360"/><mass value="0.01000"/><inertia ixx="1.5906e-07" ixy="0" ixz="0" iyy="1.5906e-07" iyz="0" izz="1.5906e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003526" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007053"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003526" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007053"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003526"/><mass value="0.00400"/><inertia ixx="7.9586e-08" ixy="0" ixz="0" iyy="7.9586e-08" iyz="0" izz="7.9586e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.000230 -0.093328 0.065752" rpy="-0.788237 -0.219595 -0.410572"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.293363 -0.046403 2.629339"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.031998 -0.039906 -0.015556" rpy="2.976581 0.855353 1.297362"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.48695" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.991862 0.254032 2.860784"/>
    <axis xyz="0.929996 -0.050490 0.364086"/>
    <limit lower="-0.83726" upper="0.25434" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.012449 -0.040133 0.026233" rpy="2.991413 0.706339 2.837239"/>
    <axis xyz="0.922794 -0.181744 -0.339735"/>
    <limit lower="-0.02498" upper="1.19094" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.012681 -0.028539 -0.019178" rpy="2.160835 0.346636 -0.194461"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04055" upper="0.95111" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.020256" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.034759 -0.030061 -0.027322" rpy="-3.022680 -0.312406 2.027329"/>
    <axis xyz="0.816039 0.345167 -0.463616"/>
    <limit lower="-0.44146" upper="0.44146" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.171525 -0.032418 1.119316"/>
    <axis xyz="-0.611211 -0.738443 -0.284822"/>
    <limit lower="-1.23234" upper="0.44617" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.045839 0.047423 -0.024582" rpy="-1.943704 -0.288821 0.879390"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.043741 -0.016941 -0.024440" rpy="-1.489984 0.217697 1.666261"/>
    <axis xyz="-0.495970 0.804880 0.325856"/>
    <limit lower="-0.28504" upper="0.28504" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.223974 -0.288571 -2.486847"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.57151" upper="0.46786" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.034732" rpy="-0.586011 -0.513295 2.646929"/>
    <axis xyz="-0.766708 -0.634545 0.097529"/>
    <limit lower="0.01832" upper="0.61832" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.016368 -0.016059 0.024192" rpy="-0.753553 -0.097685 -2.450234"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09748" upper="0.71819" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.028225" rpy="1.769022 0.594769 -2.659002"/>
    <axis xyz="0.733685 0.577998 0.357246"/>
    <limit lower="-0.78417" upper="-0.27440" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-0.66018" offset="-0.26004"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="-0.002475 0.003586 -0.000720" rpy="1.746333 0.365317 -2.474335"/>
  </joint>
</robot>
