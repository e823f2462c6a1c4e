<?xml version="1.0"?>
<robot name="proc_row_9000163">
  <link name="post">
    <visual><origin xyz="0.028421 0.053702 -0.025179" rpy="2.043875 -0.573071 2.384122"/><geometry><cylinder radius="0.015775" length="0.131539"/></geometry></visual>
    <collision><origin xyz="0.028421 0.053702 -0.025179" rpy="2.043875 -0.573071 2.384122"/><geometry><cylinder radius="0.015775" length="0.131539"/></geometry></collision>
    <inertial><origin xyz="0.028421 0.053702 -0.025179"/><mass value="0.50000"/><inertia ixx="3.4605e-03" ixy="0" ixz="0" iyy="3.4605e-03" iyz="0" izz="3.4605e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.030846" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.064776 0.026852 0.061693"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030846" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.064776 0.026852 0.061693"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030846"/><mass value="0.30000"/><inertia ixx="1.2588e-04" ixy="0" ixz="0" iyy="1.2588e-04" iyz="0" izz="1.2588e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000780 0.000697 0.003861" rpy="-0.264524 0.007901 -0.812265"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000780 0.000697 0.003861" rpy="-0.264524 0.007901 -0.812265"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000780 0.000697 0.003861"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010709"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010709"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2939e-07" ixy="0" ixz="0" iyy="2.2939e-07" iyz="0" izz="2.2939e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.002952 -0.006409 -0.010792" rpy="-2.563272 -0.032074 -2.660826"/><geometry><box size="0.021419 0.021419 0.025788"/></geometry></visual>
    <collision><origin xyz="0.002952 -0.006409 -0.010792" rpy="-2.563272 -0.032074 -2.660826"/><geometry><box size="0.021419 0.021419 0.025788"/></geometry></collision>
    <inertial><origin xyz="0.002952 -0.006409 -0.010792"/><mass value="0.01000"/><inertia ixx="6.6501e-07" ixy="0" ixz="0" iyy="6.6501e-07" iyz="0" izz="6.6501e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012464" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009853" length="0.024928"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012464" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009853" length="0.024928"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012464"/><mass value="0.01000"/><inertia ixx="2.4856e-06" ixy="0" ixz="0" iyy="2.4856e-06" iyz="0" izz="2.4856e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.012003 0.001706 -0.002013" rpy="1.742345 0.285979 1.760779"/><geometry><sphere radius="0.012290"/></geometry></visual>
    <collision><origin xyz="0.012003 0.001706 -0.002013" rpy="1.742345 0.285979 1.760779"/><geometry><sphere radius="0.012290"/></geometry></collision>
    <inertial><origin xyz="0.012003 0.001706 -0.002013"/><mass value="0.01000"/><inertia ixx="6.0415e-07" ixy="0" ixz="0" iyy="6.0415e-07" iyz="0" izz="6.0415e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="3.070458 0.802217 -1.801719"/><geometry><sphere radius="0.009736"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="3.070458 0.802217 -1.801719"/><geometry><sphere radius="0.009736"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8957e-07" ixy="0" ixz="0" iyy="1.8957e-07" iyz="0" izz="1.8957e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025185" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019472 0.019472 0.050371"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025185" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019472 0.019472 0.050371"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025185"/><mass value="0.01000"/><inertia ixx="2.5372e-06" ixy="0" ixz="0" iyy="2.5372e-06" iyz="0" izz="2.5372e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012341" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008957" length="0.024683"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012341" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008957" length="0.024683"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012341"/><mass value="0.01000"/><inertia ixx="2.4370e-06" ixy="0" ixz="0" iyy="2.4370e-06" iyz="0" izz="2.4370e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007843" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008178" length="0.015686"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007843" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008178" length="0.015686"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007843"/><mass value="0.01000"/><inertia ixx="9.8422e-07" ixy="0" ixz="0" iyy="9.8422e-07" iyz="0" izz="9.8422e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004138" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008275"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004138" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008275"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004138"/><mass value="0.00400"/><inertia ixx="1.0957e-07" ixy="0" ixz="0" iyy="1.0957e-07" iyz="0" izz="1.0957e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009736"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009736"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8957e-07" ixy="0" ixz="0" iyy="1.8957e-07" iyz="0" izz="1.8957e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.005972 0.005067 -0.020799" rpy="2.985157 0.325686 -1.161589"/><geometry><cylinder radius="0.009736" length="0.044450"/></geometry></visual>
    <collision><origin xyz="-0.005972 0.005067 -0.020799" rpy="2.985157 0.325686 -1.161589"/><geometry><cylinder radius="0.009736" length="0.044450"/></geometry></collision>
    <inertial><origin xyz="-0.005972 0.005067 -0.020799"/><mass value="0.01000"/><inertia ixx="7.9031e-06" ixy="0" ixz="0" iyy="7.9031e-06" iyz="0" izz="7.9031e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.003485 -0.011508 -0.001811" rpy="2.938397 -1.418124 -1.659324"/><geometry><box size="0.017914 0.017914 0.024320"/></geometry></visual>
    <collision><origin xyz="-0.003485 -0.011508 -0.001811" rpy="2.938397 -1.418124 -1.659324"/><geometry><box size="0.017914 0.017914 0.024320"/></geometry></collision>
    <inertial><origin xyz="-0.003485 -0.011508 -0.001811"/><mass value="0.01000"/><inertia ixx="5.9148e-07" ixy="0" ixz="0" iyy="5.9148e-07" iyz="0" izz="5.9148e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="2.713318 0.840213 1.403871"/><geometry><sphere radius="0.009736"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="2.713318 0.840213 1.403871"/><geometry><sphere radius="0.009736"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.8957e-07" ixy="0" ixz="0" iyy="1.8957e-07" iyz="0" izz="1.8957e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.036081" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019472 0.019472 0.072163"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036081" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019472 0.019472 0.072163"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036081"/><mass value="0.01000"/><inertia ixx="5.2074e-06" ixy="0" ixz="0" iyy="5.2074e-06" iyz="0" izz="5.2074e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.626053 -0.298271 2.412234"/>
    <axis xyz="0.962162 0.139920 0.233810"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.006231 0.017811 0.014981" rpy="2.959493 -0.235994 0.144410"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.013426 0.018508" rpy="-1.196433 0.774248 0.276275"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.027580 -0.033083 0.021887" rpy="-1.570796 -0.000000 2.338910"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.22315" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.605664 -0.231029 -2.714979"/>
    <axis xyz="0.886185 0.462221 -0.032068"/>
    <limit lower="-0.82774" upper="0.19101" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.005905 -0.012818 -0.021583" rpy="-2.563272 -0.032074 -2.660826"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03963" upper="0.14330" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.024928" rpy="2.438623 -1.354445 2.575428"/>
    <axis xyz="-0.181172 0.942124 -0.282097"/>
    <limit lower="-0.18355" upper="1.30802" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.024007 0.003411 -0.004026" rpy="-0.140528 0.991659 -2.332498"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.016787 -0.006598 0.073429" rpy="2.274723 -0.105581 -1.724630"/>
    <axis xyz="-0.982688 0.178558 0.049405"/>
    <limit lower="-0.45809" upper="0.45809" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="3.070458 0.802217 -1.801719"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00677" upper="1.16099" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.050371" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04657" upper="0.01047" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.024683" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89703" upper="0.05642" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.015686" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.005700 0.073429" rpy="0.000000 0.042051 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.36630" upper="0.36630" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.902654 0.272029 -1.168691"/>
    <axis xyz="0.376966 -0.869208 -0.319959"/>
    <limit lower="-0.13477" upper="1.31062" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.011943 0.010133 -0.041599" rpy="1.745494 -0.131492 0.378854"/>
    <axis xyz="0.013446 0.151484 -0.988368"/>
    <limit lower="-1.11236" upper="0.02258" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.016787 0.000159 0.073429" rpy="-2.373114 -0.312278 1.488710"/>
    <axis xyz="-0.948432 -0.153866 -0.277133"/>
    <limit lower="0.00000" upper="0.33543" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="2.713318 0.840213 1.403871"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.40857" upper="0.09999" effort="2" velocity="4"/>
  </joint>
</robot>
