<?xml version="1.0"?>
<robot name="proc_circle_9000384">
  <link name="palm">
    <visual><origin xyz="-0.014554 0.001647 0.004199" rpy="1.291347 0.044885 -1.696373"/><geometry><box size="0.112421 0.112421 0.030474"/></geometry></visual>
    <collision><origin xyz="-0.014554 0.001647 0.004199" rpy="1.291347 0.044885 -1.696373"/><geometry><box size="0.112421 0.112421 0.030474"/></geometry></collision>
    <inertial><origin xyz="-0.014554 0.001647 0.004199"/><mass value="0.30000"/><inertia ixx="3.7916e-04" ixy="0" ixz="0" iyy="3.7916e-04" iyz="0" izz="3.7916e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.016237 -0.001810 0.019535" rpy="-0.695424 -0.042563 -1.732732"/><geometry><box size="0.018889 0.018889 0.050932"/></geometry></visual>
    <collision><origin xyz="0.016237 -0.001810 0.019535" rpy="-0.695424 -0.042563 -1.732732"/><geometry><box size="0.018889 0.018889 0.050932"/></geometry></collision>
    <inertial><origin xyz="0.016237 -0.001810 0.019535"/><mass value="0.01000"/><inertia ixx="2.5941e-06" ixy="0" ixz="0" iyy="2.5941e-06" iyz="0" izz="2.5941e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.022792" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017378 0.017378 0.045584"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.022792" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017378 0.017378 0.045584"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.022792"/><mass value="0.01000"/><inertia ixx="2.0779e-06" ixy="0" ixz="0" iyy="2.0779e-06" iyz="0" izz="2.0779e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.022661" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018889 0.018889 0.045322"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022661" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018889 0.018889 0.045322"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022661"/><mass value="0.01000"/><inertia ixx="2.0540e-06" ixy="0" ixz="0" iyy="2.0540e-06" iyz="0" izz="2.0540e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010971" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010971"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010971" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.010971"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010971"/><mass value="0.01000"/><inertia ixx="4.8147e-07" ixy="0" ixz="0" iyy="4.8147e-07" iyz="0" izz="4.8147e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.026714" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018889 0.018889 0.053428"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026714" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018889 0.018889 0.053428"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026714"/><mass value="0.01000"/><inertia ixx="2.8545e-06" ixy="0" ixz="0" iyy="2.8545e-06" iyz="0" izz="2.8545e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.026346" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017378 0.017378 0.052692"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.026346" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017378 0.017378 0.052692"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.026346"/><mass value="0.01000"/><inertia ixx="2.7765e-06" ixy="0" ixz="0" iyy="2.7765e-06" iyz="0" izz="2.7765e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.031974" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009444" length="0.063948"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031974" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009444" length="0.063948"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031974"/><mass value="0.01000"/><inertia ixx="1.6357e-05" ixy="0" ixz="0" iyy="1.6357e-05" iyz="0" izz="1.6357e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.001961 0.002054 -0.009286" rpy="2.897755 -0.170841 -2.978999"/><geometry><cylinder radius="0.008689" length="0.019422"/></geometry></visual>
    <collision><origin xyz="-0.001961 0.002054 -0.009286" rpy="2.897755 -0.170841 -2.978999"/><geometry><cylinder radius="0.008689" length="0.019422"/></geometry></collision>
    <inertial><origin xyz="-0.001961 0.002054 -0.009286"/><mass value="0.01000"/><inertia ixx="1.5088e-06" ixy="0" ixz="0" iyy="1.5088e-06" iyz="0" izz="1.5088e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="-0.013407 0.020033 0.002710" rpy="-1.402039 -0.843110 0.463242"/><geometry><box size="0.018889 0.018889 0.048515"/></geometry></visual>
    <collision><origin xyz="-0.013407 0.020033 0.002710" rpy="-1.402039 -0.843110 0.463242"/><geometry><box size="0.018889 0.018889 0.048515"/></geometry></collision>
    <inertial><origin xyz="-0.013407 0.020033 0.002710"/><mass value="0.01000"/><inertia ixx="2.3537e-06" ixy="0" ixz="0" iyy="2.3537e-06" iyz="0" izz="2.3537e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014094" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008689" length="0.028187"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014094" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008689" length="0.028187"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014094"/><mass value="0.01000"/><inertia ixx="3.1780e-06" ixy="0" ixz="0" iyy="3.1780e-06" iyz="0" izz="3.1780e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005827" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007933" length="0.011654"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005827" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007933" length="0.011654"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005827"/><mass value="0.01000"/><inertia ixx="5.4328e-07" ixy="0" ixz="0" iyy="5.4328e-07" iyz="0" izz="5.4328e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="-0.002482 -0.000857 -0.000189" rpy="-1.721300 1.072316 1.770967"/><geometry><box size="0.014356 0.014356 0.005265"/></geometry></visual>
    <collision><origin xyz="-0.002482 -0.000857 -0.000189" rpy="-1.721300 1.072316 1.770967"/><geometry><box size="0.014356 0.014356 0.005265"/></geometry></collision>
    <inertial><origin xyz="-0.002482 -0.000857 -0.000189"/><mass value="0.01000"/><inertia ixx="2.0608e-07" ixy="0" ixz="0" iyy="2.0608e-07" iyz="0" izz="2.0608e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.045297 0.032495 -0.017644" rpy="-0.737338 0.679998 2.369125"/>
    <axis xyz="0.161083 0.986023 -0.042550"/>
    <limit lower="-1.20004" upper="0.23653" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.032474 -0.003619 0.039070" rpy="-0.695424 -0.042563 -1.732732"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03275" upper="1.29535" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.050832 -0.025162 -0.014212" rpy="-1.390729 0.810125 1.764028"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.53432" upper="0.23616" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.045322" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.62181" upper="-0.05305" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.82958" offset="-0.29897"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.021942" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.039762 -0.033080 0.027272" rpy="0.886173 1.076999 -2.245080"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.40011" upper="1.13850" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.053428" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.54644" upper="-0.06431" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.028508 0.006946 0.050577" rpy="1.075620 -0.087252 -1.658421"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.47321" upper="1.06526" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.063948" rpy="2.923893 0.203285 -3.022273"/>
    <axis xyz="-0.972445 -0.159522 0.170011"/>
    <limit lower="-0.61952" upper="1.46486" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.28984" offset="0.04084"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.003921 0.004108 -0.018573" rpy="2.897755 -0.170841 -2.978999"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.033033 0.043687 0.020477" rpy="0.792567 -0.532010 0.346596"/>
    <axis xyz="-0.595043 -0.297220 -0.746715"/>
    <limit lower="-0.42156" upper="0.34876" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.026815 0.040067 0.005420" rpy="-1.402039 -0.843110 0.463242"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69920" upper="-0.09920" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.028187" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01698" upper="0.61647" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="-0.000000 0.000000 0.011654" rpy="-1.787465 1.230840 1.859896"/>
    <axis xyz="0.095062 -0.468545 0.878310"/>
    <limit lower="-0.68067" upper="0.09884" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_tip"/>
    <origin xyz="-0.004964 -0.001715 -0.000377" rpy="-2.193914 -0.168446 -1.073198"/>
  </joint>
</robot>
