<?xml version="1.0"?>
<robot name="proc_row_9000126">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.084531" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019982" length="0.169063"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.084531" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019982" length="0.169063"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.084531"/><mass value="0.50000"/><inertia ixx="5.7164e-03" ixy="0" ixz="0" iyy="5.7164e-03" iyz="0" izz="5.7164e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.020028 -0.017389 0.028239" rpy="-0.527161 0.567227 3.031158"/><geometry><cylinder radius="0.037802" length="0.077483"/></geometry></visual>
    <collision><origin xyz="-0.020028 -0.017389 0.028239" rpy="-0.527161 0.567227 3.031158"/><geometry><cylinder radius="0.037802" length="0.077483"/></geometry></collision>
    <inertial><origin xyz="-0.020028 -0.017389 0.028239"/><mass value="0.30000"/><inertia ixx="7.2044e-04" ixy="0" ixz="0" iyy="7.2044e-04" iyz="0" izz="7.2044e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010480"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010480"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.1965e-07" ixy="0" ixz="0" iyy="2.1965e-07" iyz="0" izz="2.1965e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.019176 0.007097 -0.005444" rpy="1.924411 -0.733261 1.683043"/><geometry><cylinder radius="0.010480" length="0.042318"/></geometry></visual>
    <collision><origin xyz="0.019176 0.007097 -0.005444" rpy="1.924411 -0.733261 1.683043"/><geometry><cylinder radius="0.010480" length="0.042318"/></geometry></collision>
    <inertial><origin xyz="0.019176 0.007097 -0.005444"/><mass value="0.01000"/><inertia ixx="7.1632e-06" ixy="0" ixz="0" iyy="7.1632e-06" iyz="0" izz="7.1632e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.015401" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019283 0.019283 0.030803"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015401" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019283 0.019283 0.030803"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015401"/><mass value="0.01000"/><inertia ixx="9.4882e-07" ixy="0" ixz="0" iyy="9.4882e-07" iyz="0" izz="9.4882e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.008944 0.001665 0.018827" rpy="-0.297114 -0.343277 0.554112"/><geometry><box size="0.019054 0.019054 0.041820"/></geometry></visual>
    <collision><origin xyz="-0.008944 0.001665 0.018827" rpy="-0.297114 -0.343277 0.554112"/><geometry><box size="0.019054 0.019054 0.041820"/></geometry></collision>
    <inertial><origin xyz="-0.008944 0.001665 0.018827"/><mass value="0.01000"/><inertia ixx="1.7489e-06" ixy="0" ixz="0" iyy="1.7489e-06" iyz="0" izz="1.7489e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012493" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008765" length="0.024986"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012493" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008765" length="0.024986"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012493"/><mass value="0.01000"/><inertia ixx="2.4971e-06" ixy="0" ixz="0" iyy="2.4971e-06" iyz="0" izz="2.4971e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000590 0.009440 -0.000518" rpy="-1.635619 0.567024 0.027580"/><geometry><box size="0.016006 0.016006 0.018945"/></geometry></visual>
    <collision><origin xyz="-0.000590 0.009440 -0.000518" rpy="-1.635619 0.567024 0.027580"/><geometry><box size="0.016006 0.016006 0.018945"/></geometry></collision>
    <inertial><origin xyz="-0.000590 0.009440 -0.000518"/><mass value="0.01000"/><inertia ixx="3.5891e-07" ixy="0" ixz="0" iyy="3.5891e-07" iyz="0" izz="3.5891e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.013035 0.007192 -0.010055" rpy="-2.294656 0.564018 0.625159"/><geometry><box size="0.019054 0.019054 0.035930"/></geometry></visual>
    <collision><origin xyz="-0.013035 0.007192 -0.010055" rpy="-2.294656 0.564018 0.625159"/><geometry><box size="0.019054 0.019054 0.035930"/></geometry></collision>
    <inertial><origin xyz="-0.013035 0.007192 -0.010055"/><mass value="0.01000"/><inertia ixx="1.2910e-06" ixy="0" ixz="0" iyy="1.2910e-06" iyz="0" izz="1.2910e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.015088" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008765" length="0.030177"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015088" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008765" length="0.030177"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015088"/><mass value="0.01000"/><inertia ixx="3.6426e-06" ixy="0" ixz="0" iyy="3.6426e-06" iyz="0" izz="3.6426e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.023245 -0.039802" rpy="-2.016201 -0.174289 2.588971"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.007647 0.041592 0.053885" rpy="-0.838938 -0.201417 -0.636682"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.27362" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.225176 -1.134357 1.768970"/>
    <axis xyz="0.083224 -0.738320 -0.669296"/>
    <limit lower="-1.35303" upper="0.06813" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.038351 0.014193 -0.010888" rpy="1.924411 -0.733261 1.683043"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17684" upper="1.10279" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.83005" offset="-0.07030"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.031839 -0.041184 0.074175" rpy="-0.833063 0.624747 2.193843"/>
    <axis xyz="-0.800755 -0.495489 -0.336575"/>
    <limit lower="-1.08807" upper="0.16806" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.017887 0.003329 0.037654" rpy="-0.297114 -0.343277 0.554112"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06168" upper="0.86720" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.024986" rpy="1.625570 0.062339 -0.564561"/>
    <axis xyz="-0.843182 -0.023261 0.537124"/>
    <limit lower="-1.21231" upper="0.11932" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.001180 0.018880 -0.001035" rpy="-1.635619 0.567024 0.027580"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.060833 -0.035432 0.057153" rpy="1.136816 1.182077 2.043355"/>
    <axis xyz="0.685278 0.494583 -0.534586"/>
    <limit lower="0.05158" upper="1.46567" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.026070 0.014385 -0.020110" rpy="-2.294656 0.564018 0.625159"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.15455" upper="1.28507" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.72875" offset="0.16697"/>
  </joint>
</robot>
