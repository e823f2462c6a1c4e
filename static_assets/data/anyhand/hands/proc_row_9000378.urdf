<?xml version="1.0"?>
<robot name="proc_row_9000378">
  <link name="palm">
    <visual><origin xyz="0.020396 -0.022993 -0.006298" rpy="1.778244 0.225899 0.772721"/><geometry><cylinder radius="0.049334" length="0.062748"/></geometry></visual>
    <collision><origin xyz="0.020396 -0.022993 -0.006298" rpy="1.778244 0.225899 0.772721"/><geometry><cylinder radius="0.049334" length="0.062748"/></geometry></collision>
    <inertial><origin xyz="0.020396 -0.022993 -0.006298"/><mass value="0.30000"/><inertia ixx="4.7248e-04" ixy="0" ixz="0" iyy="4.7248e-04" iyz="0" izz="4.7248e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008374"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008374"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4023e-07" ixy="0" ixz="0" iyy="1.4023e-07" iyz="0" izz="1.4023e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024097" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008374" length="0.048194"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024097" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008374" length="0.048194"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024097"/><mass value="0.01000"/><inertia ixx="9.2906e-06" ixy="0" ixz="0" iyy="9.2906e-06" iyz="0" izz="9.2906e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.009480 0.004004 0.012300" rpy="0.656963 0.251323 1.658532"/><geometry><cylinder radius="0.007704" length="0.032074"/></geometry></visual>
    <collision><origin xyz="0.009480 0.004004 0.012300" rpy="0.656963 0.251323 1.658532"/><geometry><cylinder radius="0.007704" length="0.032074"/></geometry></collision>
    <inertial><origin xyz="0.009480 0.004004 0.012300"/><mass value="0.01000"/><inertia ixx="4.1149e-06" ixy="0" ixz="0" iyy="4.1149e-06" iyz="0" izz="4.1149e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007612"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007612"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1589e-07" ixy="0" ixz="0" iyy="1.1589e-07" iyz="0" izz="1.1589e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.014358 -0.002520 0.043051" rpy="0.308802 -0.107763 1.722242"/><geometry><box size="0.015225 0.015225 0.090904"/></geometry></visual>
    <collision><origin xyz="0.014358 -0.002520 0.043051" rpy="0.308802 -0.107763 1.722242"/><geometry><box size="0.015225 0.015225 0.090904"/></geometry></collision>
    <inertial><origin xyz="0.014358 -0.002520 0.043051"/><mass value="0.01000"/><inertia ixx="8.2635e-06" ixy="0" ixz="0" iyy="8.2635e-06" iyz="0" izz="8.2635e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.007230" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007003" length="0.014460"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007230" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007003" length="0.014460"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007230"/><mass value="0.01000"/><inertia ixx="8.3636e-07" ixy="0" ixz="0" iyy="8.3636e-07" iyz="0" izz="8.3636e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007612"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007612"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1589e-07" ixy="0" ixz="0" iyy="1.1589e-07" iyz="0" izz="1.1589e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.013633" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007612" length="0.027266"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013633" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007612" length="0.027266"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013633"/><mass value="0.01000"/><inertia ixx="2.9737e-06" ixy="0" ixz="0" iyy="2.9737e-06" iyz="0" izz="2.9737e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.005175 0.009019 -0.005617" rpy="2.222504 0.670450 3.063289"/><geometry><box size="0.014007 0.014007 0.023636"/></geometry></visual>
    <collision><origin xyz="0.005175 0.009019 -0.005617" rpy="2.222504 0.670450 3.063289"/><geometry><box size="0.014007 0.014007 0.023636"/></geometry></collision>
    <inertial><origin xyz="0.005175 0.009019 -0.005617"/><mass value="0.01000"/><inertia ixx="5.5867e-07" ixy="0" ixz="0" iyy="5.5867e-07" iyz="0" izz="5.5867e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.011621" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012789 0.012789 0.023243"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011621" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012789 0.012789 0.023243"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011621"/><mass value="0.01000"/><inertia ixx="5.4023e-07" ixy="0" ixz="0" iyy="5.4023e-07" iyz="0" izz="5.4023e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.005657" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005785"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005657" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005785"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005657"/><mass value="0.01000"/><inertia ixx="1.3388e-07" ixy="0" ixz="0" iyy="1.3388e-07" iyz="0" izz="1.3388e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.036115 -0.049628 -0.054290" rpy="2.006343 -1.347546 -1.290421"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.00369" upper="1.00369" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01684" upper="1.42092" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.048194" rpy="0.314716 -0.632435 -1.676213"/>
    <axis xyz="-0.084871 0.964859 -0.248685"/>
    <limit lower="-0.10076" upper="1.12050" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.018959 0.008008 0.024600" rpy="1.539825 -0.283504 0.898591"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.026476 -0.071035 -0.015395" rpy="1.760360 0.241027 0.695454"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.37489" upper="0.37489" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.058469 -0.321403 -1.729550"/>
    <axis xyz="-0.149993 0.982819 0.107555"/>
    <limit lower="-0.02270" upper="1.46390" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.028716 -0.005040 0.086101" rpy="0.308802 -0.107763 1.722242"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.31226" upper="2.10493" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.13862" offset="0.38811"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.014460" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.065605 -0.035064 -0.020002" rpy="1.802818 0.200550 0.888715"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.39214" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61380" upper="-0.01380" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.027266" rpy="2.127787 -0.453268 -2.623732"/>
    <axis xyz="0.781141 -0.061291 0.621338"/>
    <limit lower="-0.79558" upper="0.02991" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.010350 0.018038 -0.011233" rpy="2.222504 0.670450 3.063289"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81294" upper="-0.06804" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.023243" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.26258" upper="0.82655" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.62286" offset="0.27021"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.011315" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
