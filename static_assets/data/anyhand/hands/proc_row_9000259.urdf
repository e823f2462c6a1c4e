<?xml version="1.0"?>
<robot name="proc_row_9000259">
  <link name="post">
    <visual><origin xyz="-0.042807 -0.092961 -0.003223" rpy="-1.614473 -0.765776 2.740337"/><geometry><cylinder radius="0.022973" length="0.204787"/></geometry></visual>
    <collision><origin xyz="-0.042807 -0.092961 -0.003223" rpy="-1.614473 -0.765776 2.740337"/><geometry><cylinder radius="0.022973" length="0.204787"/></geometry></collision>
    <inertial><origin xyz="-0.042807 -0.092961 -0.003223"/><mass value="0.50000"/><inertia ixx="8.3876e-03" ixy="0" ixz="0" iyy="8.3876e-03" iyz="0" izz="8.3876e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.018984 -0.009484 0.048047" rpy="-0.415080 0.027084 2.095478"/><geometry><box size="0.062229 0.034581 0.105049"/></geometry></visual>
    <collision><origin xyz="-0.018984 -0.009484 0.048047" rpy="-0.415080 0.027084 2.095478"/><geometry><box size="0.062229 0.034581 0.105049"/></geometry></collision>
    <inertial><origin xyz="-0.018984 -0.009484 0.048047"/><mass value="0.30000"/><inertia ixx="3.3106e-04" ixy="0" ixz="0" iyy="3.3106e-04" iyz="0" izz="3.3106e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.690073 0.132981 1.063299"/><geometry><sphere radius="0.006741"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.690073 0.132981 1.063299"/><geometry><sphere radius="0.006741"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.0885e-08" ixy="0" ixz="0" iyy="9.0885e-08" iyz="0" izz="9.0885e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.018422 0.005118 0.005484" rpy="1.233009 0.588174 -2.034242"/><geometry><box size="0.013482 0.013482 0.039780"/></geometry></visual>
    <collision><origin xyz="-0.018422 0.005118 0.005484" rpy="1.233009 0.588174 -2.034242"/><geometry><box size="0.013482 0.013482 0.039780"/></geometry></collision>
    <inertial><origin xyz="-0.018422 0.005118 0.005484"/><mass value="0.01000"/><inertia ixx="1.5825e-06" ixy="0" ixz="0" iyy="1.5825e-06" iyz="0" izz="1.5825e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.005526 -0.007036 0.006881" rpy="-0.910634 0.108365 -2.392106"/><geometry><box size="0.012404 0.012404 0.022573"/></geometry></visual>
    <collision><origin xyz="0.005526 -0.007036 0.006881" rpy="-0.910634 0.108365 -2.392106"/><geometry><box size="0.012404 0.012404 0.022573"/></geometry></collision>
    <inertial><origin xyz="0.005526 -0.007036 0.006881"/><mass value="0.01000"/><inertia ixx="5.0955e-07" ixy="0" ixz="0" iyy="5.0955e-07" iyz="0" izz="5.0955e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.019460" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006128" length="0.038920"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019460" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006128" length="0.038920"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019460"/><mass value="0.01000"/><inertia ixx="6.0590e-06" ixy="0" ixz="0" iyy="6.0590e-06" iyz="0" izz="6.0590e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015502" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005638" length="0.031004"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015502" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005638" length="0.031004"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015502"/><mass value="0.01000"/><inertia ixx="3.8449e-06" ixy="0" ixz="0" iyy="3.8449e-06" iyz="0" izz="3.8449e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.013550" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010296 0.010296 0.027100"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013550" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010296 0.010296 0.027100"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013550"/><mass value="0.01000"/><inertia ixx="7.3442e-07" ixy="0" ixz="0" iyy="7.3442e-07" iyz="0" izz="7.3442e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.029000" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012257 0.012257 0.058001"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029000" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012257 0.012257 0.058001"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029000"/><mass value="0.01000"/><inertia ixx="3.3641e-06" ixy="0" ixz="0" iyy="3.3641e-06" iyz="0" izz="3.3641e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.011912 -0.008801 0.019296" rpy="0.144472 -0.640790 2.266572"/><geometry><cylinder radius="0.005638" length="0.048648"/></geometry></visual>
    <collision><origin xyz="0.011912 -0.008801 0.019296" rpy="0.144472 -0.640790 2.266572"/><geometry><cylinder radius="0.005638" length="0.048648"/></geometry></collision>
    <inertial><origin xyz="0.011912 -0.008801 0.019296"/><mass value="0.01000"/><inertia ixx="9.4666e-06" ixy="0" ixz="0" iyy="9.4666e-06" iyz="0" izz="9.4666e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.011487 0.027303 -0.022088" rpy="0.638407 0.621927 1.003289"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.026513 -0.016290 0.040531" rpy="0.460418 1.235820 2.953725"/>
    <axis xyz="0.758263 -0.487850 -0.432481"/>
    <limit lower="-0.75256" upper="0.75256" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.882233 -1.012779 -1.024552"/>
    <axis xyz="0.371911 0.744198 0.554843"/>
    <limit lower="-1.16488" upper="0.09154" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.036843 0.010235 0.010968" rpy="-2.882785 -1.157461 1.961000"/>
    <axis xyz="0.727745 0.677267 0.108153"/>
    <limit lower="-1.06456" upper="-0.08895" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.032955 -0.037673 0.103267" rpy="-0.415942 0.068101 2.077362"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91197" upper="0.02315" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.038920" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72875" upper="-0.08820" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.031004" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.60041" upper="0.13708" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.027100" rpy="-2.662505 1.050014 0.585124"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.046903 -0.002036 0.104791" rpy="-0.418899 0.133887 2.048046"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.058001" rpy="-0.427909 -0.511757 -2.201021"/>
    <axis xyz="0.513825 -0.615292 -0.597829"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.023824 -0.017601 0.038591" rpy="-0.618257 0.370280 -1.532653"/>
  </joint>
</robot>
