<?xml version="1.0"?>
<robot name="proc_opposed_9000166">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.079325" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015448" length="0.158651"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.079325" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015448" length="0.158651"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.079325"/><mass value="0.50000"/><inertia ixx="5.0340e-03" ixy="0" ixz="0" iyy="5.0340e-03" iyz="0" izz="5.0340e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.010167 0.012536 0.003553" rpy="1.331170 -0.437631 -2.357006"/><geometry><box size="0.077600 0.099610 0.033055"/></geometry></visual>
    <collision><origin xyz="-0.010167 0.012536 0.003553" rpy="1.331170 -0.437631 -2.357006"/><geometry><box size="0.077600 0.099610 0.033055"/></geometry></collision>
    <inertial><origin xyz="-0.010167 0.012536 0.003553"/><mass value="0.30000"/><inertia ixx="2.9767e-04" ixy="0" ixz="0" iyy="2.9767e-04" iyz="0" izz="2.9767e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.985134 0.051930 -3.028660"/><geometry><sphere radius="0.010777"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.985134 0.051930 -3.028660"/><geometry><sphere radius="0.010777"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3230e-07" ixy="0" ixz="0" iyy="2.3230e-07" iyz="0" izz="2.3230e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.018153 -0.021341 -0.017565" rpy="2.233456 -0.528837 0.329777"/><geometry><cylinder radius="0.010777" length="0.066136"/></geometry></visual>
    <collision><origin xyz="0.018153 -0.021341 -0.017565" rpy="2.233456 -0.528837 0.329777"/><geometry><cylinder radius="0.010777" length="0.066136"/></geometry></collision>
    <inertial><origin xyz="0.018153 -0.021341 -0.017565"/><mass value="0.01000"/><inertia ixx="1.7496e-05" ixy="0" ixz="0" iyy="1.7496e-05" iyz="0" izz="1.7496e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.021813" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009915" length="0.043627"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021813" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009915" length="0.043627"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021813"/><mass value="0.01000"/><inertia ixx="7.6132e-06" ixy="0" ixz="0" iyy="7.6132e-06" iyz="0" izz="7.6132e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010777"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010777"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3230e-07" ixy="0" ixz="0" iyy="2.3230e-07" iyz="0" izz="2.3230e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.036332" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021555 0.021555 0.072664"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036332" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021555 0.021555 0.072664"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036332"/><mass value="0.01000"/><inertia ixx="5.2801e-06" ixy="0" ixz="0" iyy="5.2801e-06" iyz="0" izz="5.2801e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010777"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010777"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3230e-07" ixy="0" ixz="0" iyy="2.3230e-07" iyz="0" izz="2.3230e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.023270" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010777" length="0.046539"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023270" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010777" length="0.046539"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023270"/><mass value="0.01000"/><inertia ixx="8.6636e-06" ixy="0" ixz="0" iyy="8.6636e-06" iyz="0" izz="8.6636e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.009568 -0.001083 0.010945" rpy="-0.655440 0.326868 -1.287905"/><geometry><cylinder radius="0.009915" length="0.029155"/></geometry></visual>
    <collision><origin xyz="0.009568 -0.001083 0.010945" rpy="-0.655440 0.326868 -1.287905"/><geometry><cylinder radius="0.009915" length="0.029155"/></geometry></collision>
    <inertial><origin xyz="0.009568 -0.001083 0.010945"/><mass value="0.01000"/><inertia ixx="3.4000e-06" ixy="0" ixz="0" iyy="3.4000e-06" iyz="0" izz="3.4000e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010777"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010777"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3230e-07" ixy="0" ixz="0" iyy="2.3230e-07" iyz="0" izz="2.3230e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.011598" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010777" length="0.023196"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011598" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010777" length="0.023196"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011598"/><mass value="0.01000"/><inertia ixx="2.1522e-06" ixy="0" ixz="0" iyy="2.1522e-06" iyz="0" izz="2.1522e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.011370" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019830 0.019830 0.022740"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011370" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019830 0.019830 0.022740"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011370"/><mass value="0.01000"/><inertia ixx="5.1712e-07" ixy="0" ixz="0" iyy="5.1712e-07" iyz="0" izz="5.1712e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000327 0.005210 0.003391" rpy="-0.811494 -0.657939 -0.463216"/><geometry><box size="0.018106 0.018106 0.012450"/></geometry></visual>
    <collision><origin xyz="-0.000327 0.005210 0.003391" rpy="-0.811494 -0.657939 -0.463216"/><geometry><box size="0.018106 0.018106 0.012450"/></geometry></collision>
    <inertial><origin xyz="-0.000327 0.005210 0.003391"/><mass value="0.01000"/><inertia ixx="3.2782e-07" ixy="0" ixz="0" iyy="3.2782e-07" iyz="0" izz="3.2782e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.002031 -0.000787 -0.003312" rpy="-2.642214 -0.311931 -1.428207"/><geometry><sphere radius="0.008191"/></geometry></visual>
    <collision><origin xyz="0.002031 -0.000787 -0.003312" rpy="-2.642214 -0.311931 -1.428207"/><geometry><sphere radius="0.008191"/></geometry></collision>
    <inertial><origin xyz="0.002031 -0.000787 -0.003312"/><mass value="0.01000"/><inertia ixx="2.6835e-07" ixy="0" ixz="0" iyy="2.6835e-07" iyz="0" izz="2.6835e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.209923 1.288132 0.705549"/>
    <axis xyz="0.180863 0.851401 -0.492346"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.001921 -0.000522 -0.000197" rpy="-2.428415 0.710191 2.426078"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.003283 0.054443 0.030492" rpy="3.083237 0.395204 0.912314"/>
    <axis xyz="-0.123920 0.907197 0.402041"/>
    <limit lower="0.00000" upper="0.49764" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.023178 0.101393 -2.413892"/>
    <axis xyz="0.816870 0.279594 0.504530"/>
    <limit lower="-0.41844" upper="1.22686" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.036307 -0.042682 -0.035130" rpy="2.233456 -0.528837 0.329777"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.43783" upper="0.04411" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.043627" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.027514 0.023697 0.050853" rpy="1.297045 -0.437631 -2.357006"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.47456" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.48680" upper="0.18757" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.072664" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.028875 0.045833 -0.031148" rpy="-1.570634 0.437631 0.784586"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.30010" upper="0.30010" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.046539" rpy="-0.098630 -0.715949 1.212816"/>
    <axis xyz="0.264354 -0.909409 -0.321078"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.019135 -0.002166 0.021890" rpy="-0.655440 0.326868 -1.287905"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.059671 0.015086 -0.010787" rpy="-1.468970 0.437631 0.784586"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.27151" upper="0.27151" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.28455" upper="0.58998" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.023196" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12562" upper="0.55440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.022740" rpy="0.993853 0.052530 0.782931"/>
    <axis xyz="-0.707872 0.353554 -0.611488"/>
    <limit lower="-0.67247" upper="-0.07247" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.000654 0.010420 0.006781" rpy="-1.581909 -1.013120 3.091059"/>
    <axis xyz="0.135249 -0.942084 0.306897"/>
    <limit lower="-0.06453" upper="0.57946" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.004062 -0.001575 -0.006625" rpy="-2.642214 -0.311931 -1.428207"/>
  </joint>
</robot>
