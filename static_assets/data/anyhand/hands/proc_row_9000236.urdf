<?xml version="1.0"?>
<robot name="proc_row_9000236">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.045494 0.012106 -0.021581" rpy="2.002088 -0.079806 1.794195"/><geometry><box size="0.077329 0.015806 0.103576"/></geometry></visual>
    <collision><origin xyz="0.045494 0.012106 -0.021581" rpy="2.002088 -0.079806 1.794195"/><geometry><box size="0.077329 0.015806 0.103576"/></geometry></collision>
    <inertial><origin xyz="0.045494 0.012106 -0.021581"/><mass value="0.30000"/><inertia ixx="3.2184e-04" ixy="0" ixz="0" iyy="3.2184e-04" iyz="0" izz="3.2184e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.018352" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010602" length="0.036703"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018352" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010602" length="0.036703"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018352"/><mass value="0.01000"/><inertia ixx="5.3884e-06" ixy="0" ixz="0" iyy="5.3884e-06" iyz="0" izz="5.3884e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012485" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009754" length="0.024970"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012485" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009754" length="0.024970"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012485"/><mass value="0.01000"/><inertia ixx="2.4940e-06" ixy="0" ixz="0" iyy="2.4940e-06" iyz="0" izz="2.4940e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.002863 -0.002298 -0.000573" rpy="1.733859 -0.320365 -0.946132"/><geometry><cylinder radius="0.008906" length="0.007431"/></geometry></visual>
    <collision><origin xyz="-0.002863 -0.002298 -0.000573" rpy="1.733859 -0.320365 -0.946132"/><geometry><cylinder radius="0.008906" length="0.007431"/></geometry></collision>
    <inertial><origin xyz="-0.002863 -0.002298 -0.000573"/><mass value="0.01000"/><inertia ixx="3.1725e-07" ixy="0" ixz="0" iyy="3.1725e-07" iyz="0" izz="3.1725e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009638"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009638"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.8579e-07" ixy="0" ixz="0" iyy="1.8579e-07" iyz="0" izz="1.8579e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.042950" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009638" length="0.085900"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042950" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009638" length="0.085900"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042950"/><mass value="0.01000"/><inertia ixx="2.9515e-05" ixy="0" ixz="0" iyy="2.9515e-05" iyz="0" izz="2.9515e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009638"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009638"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8579e-07" ixy="0" ixz="0" iyy="1.8579e-07" iyz="0" izz="1.8579e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.021100" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019277 0.019277 0.042200"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021100" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019277 0.019277 0.042200"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021100"/><mass value="0.01000"/><inertia ixx="1.7808e-06" ixy="0" ixz="0" iyy="1.7808e-06" iyz="0" izz="1.7808e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.009594 0.005489 0.005898" rpy="-1.080477 0.025429 1.064683"/><geometry><box size="0.017734 0.017734 0.025057"/></geometry></visual>
    <collision><origin xyz="-0.009594 0.005489 0.005898" rpy="-1.080477 0.025429 1.064683"/><geometry><box size="0.017734 0.017734 0.025057"/></geometry></collision>
    <inertial><origin xyz="-0.009594 0.005489 0.005898"/><mass value="0.01000"/><inertia ixx="6.2787e-07" ixy="0" ixz="0" iyy="6.2787e-07" iyz="0" izz="6.2787e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.011868" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.011868"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011868" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.011868"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011868"/><mass value="0.01000"/><inertia ixx="5.6343e-07" ixy="0" ixz="0" iyy="5.6343e-07" iyz="0" izz="5.6343e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009638"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009638"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8579e-07" ixy="0" ixz="0" iyy="1.8579e-07" iyz="0" izz="1.8579e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.005687 -0.010543 0.003254" rpy="-0.425140 -1.278894 2.507097"/><geometry><box size="0.019277 0.019277 0.024826"/></geometry></visual>
    <collision><origin xyz="0.005687 -0.010543 0.003254" rpy="-0.425140 -1.278894 2.507097"/><geometry><box size="0.019277 0.019277 0.024826"/></geometry></collision>
    <inertial><origin xyz="0.005687 -0.010543 0.003254"/><mass value="0.01000"/><inertia ixx="6.1632e-07" ixy="0" ixz="0" iyy="6.1632e-07" iyz="0" izz="6.1632e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.004035 0.002867 0.011045" rpy="0.001416 0.421300 2.527371"/><geometry><cylinder radius="0.008867" length="0.024206"/></geometry></visual>
    <collision><origin xyz="-0.004035 0.002867 0.011045" rpy="0.001416 0.421300 2.527371"/><geometry><cylinder radius="0.008867" length="0.024206"/></geometry></collision>
    <inertial><origin xyz="-0.004035 0.002867 0.011045"/><mass value="0.01000"/><inertia ixx="2.3438e-06" ixy="0" ixz="0" iyy="2.3438e-06" iyz="0" izz="2.3438e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.004549 -0.004852 -0.009749" rpy="2.911689 0.557904 0.401389"/><geometry><cylinder radius="0.008096" length="0.023603"/></geometry></visual>
    <collision><origin xyz="-0.004549 -0.004852 -0.009749" rpy="2.911689 0.557904 0.401389"/><geometry><cylinder radius="0.008096" length="0.023603"/></geometry></collision>
    <inertial><origin xyz="-0.004549 -0.004852 -0.009749"/><mass value="0.01000"/><inertia ixx="2.2284e-06" ixy="0" ixz="0" iyy="2.2284e-06" iyz="0" izz="2.2284e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.004096" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008193"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004096" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008193"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004096"/><mass value="0.00400"/><inertia ixx="1.0739e-07" ixy="0" ixz="0" iyy="1.0739e-07" iyz="0" izz="1.0739e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="1.219462 0.930452 -0.487912"/><geometry><sphere radius="0.009638"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="1.219462 0.930452 -0.487912"/><geometry><sphere radius="0.009638"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8579e-07" ixy="0" ixz="0" iyy="1.8579e-07" iyz="0" izz="1.8579e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.004115 -0.014395 0.012679" rpy="0.363686 -0.807248 0.807415"/><geometry><cylinder radius="0.009638" length="0.039237"/></geometry></visual>
    <collision><origin xyz="-0.004115 -0.014395 0.012679" rpy="0.363686 -0.807248 0.807415"/><geometry><cylinder radius="0.009638" length="0.039237"/></geometry></collision>
    <inertial><origin xyz="-0.004115 -0.014395 0.012679"/><mass value="0.01000"/><inertia ixx="6.1582e-06" ixy="0" ixz="0" iyy="6.1582e-06" iyz="0" izz="6.1582e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.013607" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008867" length="0.027213"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013607" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008867" length="0.027213"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013607"/><mass value="0.01000"/><inertia ixx="2.9622e-06" ixy="0" ixz="0" iyy="2.9622e-06" iyz="0" izz="2.9622e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.003782 -0.004000 0.007453" rpy="-0.631911 -0.078721 -2.491133"/><geometry><box size="0.016192 0.016192 0.018532"/></geometry></visual>
    <collision><origin xyz="0.003782 -0.004000 0.007453" rpy="-0.631911 -0.078721 -2.491133"/><geometry><box size="0.016192 0.016192 0.018532"/></geometry></collision>
    <inertial><origin xyz="0.003782 -0.004000 0.007453"/><mass value="0.01000"/><inertia ixx="3.4342e-07" ixy="0" ixz="0" iyy="3.4342e-07" iyz="0" izz="3.4342e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.005456 -0.004257 0.001727" rpy="0.524649 1.287330 -0.120020"/><geometry><cylinder radius="0.007325" length="0.014265"/></geometry></visual>
    <collision><origin xyz="0.005456 -0.004257 0.001727" rpy="0.524649 1.287330 -0.120020"/><geometry><cylinder radius="0.007325" length="0.014265"/></geometry></collision>
    <inertial><origin xyz="0.005456 -0.004257 0.001727"/><mass value="0.01000"/><inertia ixx="8.1398e-07" ixy="0" ixz="0" iyy="8.1398e-07" iyz="0" izz="8.1398e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.093434 -0.076438 0.084169" rpy="-0.752335 1.146458 -0.584556"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.017097 -0.030295 -0.034041" rpy="2.351488 -0.943981 -0.625371"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08227" upper="0.69290" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.036703" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.95805" upper="-0.04592" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.024970" rpy="-1.814933 0.879627 -0.514008"/>
    <axis xyz="0.555069 -0.769888 0.314913"/>
    <limit lower="-0.06147" upper="0.85398" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="-0.89401" offset="-0.05253"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.005726 -0.004597 -0.001145" rpy="2.252559 0.862262 1.886304"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.104981 0.004976 -0.052383" rpy="1.998025 -0.100391 1.839342"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.36000" upper="0.36000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.26177" upper="0.12141" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.085900" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.102921 0.019637 -0.048500" rpy="1.994174 -0.116419 1.874933"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.34162" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11787" upper="1.09972" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.042200" rpy="0.749527 0.872258 -0.717308"/>
    <axis xyz="-0.484625 -0.874352 0.025427"/>
    <limit lower="-0.73958" upper="-0.05033" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.019189 0.010979 0.011796" rpy="-1.080477 0.025429 1.064683"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82650" upper="0.05324" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.13128" offset="0.06018"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.100187 0.034263 -0.046059" rpy="2.004593 -0.063719 1.759267"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.35058" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.271412 -0.475917 -1.834586"/>
    <axis xyz="-0.231765 0.170585 0.957698"/>
    <limit lower="-0.11890" upper="1.21430" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.011374 -0.021085 0.006508" rpy="1.797066 0.822948 0.711511"/>
    <axis xyz="0.745763 -0.525928 0.408947"/>
    <limit lower="-1.13688" upper="-0.01042" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.008070 0.005733 0.022090" rpy="-2.380218 0.734876 -3.030763"/>
    <axis xyz="-0.780938 -0.331455 0.529409"/>
    <limit lower="-1.47046" upper="-0.09703" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="1.13047" offset="-0.13525"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="-0.009098 -0.009705 -0.019497" rpy="2.911689 0.557904 0.401389"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.094423 0.048732 -0.050094" rpy="0.739337 -1.036929 1.403878"/>
    <axis xyz="0.826384 -0.048956 0.560975"/>
    <limit lower="0.00000" upper="0.40092" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.381506 1.131265 2.882654"/>
    <axis xyz="0.478074 0.499602 0.722387"/>
    <limit lower="-0.02410" upper="0.60572" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.008230 -0.028789 0.025357" rpy="0.363686 -0.807248 0.807415"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.59476" upper="0.14433" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.01471" offset="0.06987"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.027213" rpy="-0.492503 -0.420470 2.624048"/>
    <axis xyz="0.793341 0.603677 -0.078640"/>
    <limit lower="-0.53559" upper="0.15668" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.94038" offset="0.08402"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.007564 -0.007999 0.014907" rpy="-1.532355 -0.299487 -1.190775"/>
    <axis xyz="0.277674 -0.033487 -0.960092"/>
    <limit lower="0.01888" upper="0.67869" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.88883" offset="0.09030"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.010913 -0.008513 0.003453" rpy="2.413606 -0.239431 2.927076"/>
  </joint>
</robot>
