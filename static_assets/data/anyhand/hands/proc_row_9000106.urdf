<?xml version="1.0"?>
<robot name="proc_row_9000106">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.054308" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045717" length="0.108615"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054308" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.045717" length="0.108615"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054308"/><mass value="0.30000"/><inertia ixx="1.4157e-03" ixy="0" ixz="0" iyy="1.4157e-03" iyz="0" izz="1.4157e-03"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.007284 0.015278 0.013415" rpy="0.900582 -0.000264 -2.696528"/><geometry><cylinder radius="0.010173" length="0.043195"/></geometry></visual>
    <collision><origin xyz="-0.007284 0.015278 0.013415" rpy="0.900582 -0.000264 -2.696528"/><geometry><cylinder radius="0.010173" length="0.043195"/></geometry></collision>
    <inertial><origin xyz="-0.007284 0.015278 0.013415"/><mass value="0.01000"/><inertia ixx="7.4632e-06" ixy="0" ixz="0" iyy="7.4632e-06" iyz="0" izz="7.4632e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.016775" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009359" length="0.033549"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016775" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009359" length="0.033549"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016775"/><mass value="0.01000"/><inertia ixx="4.5022e-06" ixy="0" ixz="0" iyy="4.5022e-06" iyz="0" izz="4.5022e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009248"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009248"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7105e-07" ixy="0" ixz="0" iyy="1.7105e-07" iyz="0" izz="1.7105e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.016249" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018496 0.018496 0.032497"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016249" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018496 0.018496 0.032497"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016249"/><mass value="0.01000"/><inertia ixx="1.0561e-06" ixy="0" ixz="0" iyy="1.0561e-06" iyz="0" izz="1.0561e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015323" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008508" length="0.030645"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015323" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008508" length="0.030645"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015323"/><mass value="0.01000"/><inertia ixx="3.7565e-06" ixy="0" ixz="0" iyy="3.7565e-06" iyz="0" izz="3.7565e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.010839" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007768" length="0.021678"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010839" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007768" length="0.021678"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010839"/><mass value="0.01000"/><inertia ixx="1.8798e-06" ixy="0" ixz="0" iyy="1.8798e-06" iyz="0" izz="1.8798e-06"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.009172" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014057 0.014057 0.018343"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009172" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014057 0.014057 0.018343"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009172"/><mass value="0.01000"/><inertia ixx="3.3647e-07" ixy="0" ixz="0" iyy="3.3647e-07" iyz="0" izz="3.3647e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.003366 0.001509 -0.001357" rpy="1.925745 0.113458 2.034163"/><geometry><sphere radius="0.007861"/></geometry></visual>
    <collision><origin xyz="0.003366 0.001509 -0.001357" rpy="1.925745 0.113458 2.034163"/><geometry><sphere radius="0.007861"/></geometry></collision>
    <inertial><origin xyz="0.003366 0.001509 -0.001357"/><mass value="0.00400"/><inertia ixx="9.8867e-08" ixy="0" ixz="0" iyy="9.8867e-08" iyz="0" izz="9.8867e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="-1.438815 -0.246043 3.096466"/><geometry><sphere radius="0.009248"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="-1.438815 -0.246043 3.096466"/><geometry><sphere radius="0.009248"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7105e-07" ixy="0" ixz="0" iyy="1.7105e-07" iyz="0" izz="1.7105e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014552" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009248" length="0.029104"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014552" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009248" length="0.029104"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014552"/><mass value="0.01000"/><inertia ixx="3.3881e-06" ixy="0" ixz="0" iyy="3.3881e-06" iyz="0" izz="3.3881e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011858" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017016 0.017016 0.023715"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011858" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017016 0.017016 0.023715"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011858"/><mass value="0.01000"/><inertia ixx="5.6242e-07" ixy="0" ixz="0" iyy="5.6242e-07" iyz="0" izz="5.6242e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.001783 -0.003141 -0.004399" rpy="2.559924 0.389698 1.040138"/><geometry><sphere radius="0.007768"/></geometry></visual>
    <collision><origin xyz="0.001783 -0.003141 -0.004399" rpy="2.559924 0.389698 1.040138"/><geometry><sphere radius="0.007768"/></geometry></collision>
    <inertial><origin xyz="0.001783 -0.003141 -0.004399"/><mass value="0.01000"/><inertia ixx="2.4139e-07" ixy="0" ixz="0" iyy="2.4139e-07" iyz="0" izz="2.4139e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.045717 0.032585" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.037517 -0.067139 0.038355" rpy="2.520688 0.270905 -0.032298"/>
    <axis xyz="0.902583 0.430517 -0.000264"/>
    <limit lower="-1.53059" upper="0.10519" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.014567 0.030557 0.026831" rpy="0.900582 -0.000264 -2.696528"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02635" upper="1.58259" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.89024" offset="0.16999"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.022728 -0.000136 0.119863" rpy="0.000000 -0.004723 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.35693" upper="0.35693" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92707" upper="-0.04092" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.032497" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.11420" upper="1.11945" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.02156" offset="0.12240"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.030645" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.30555" upper="1.32484" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.03739" offset="0.31310"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.021678" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65100" upper="0.09989" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.73450" offset="0.07994"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.018343" rpy="2.303316 -1.028212 2.606167"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.022728 -0.007238 0.119863" rpy="-1.423759 0.087135 -2.890893"/>
    <axis xyz="0.247140 0.120572 0.961449"/>
    <limit lower="-0.24378" upper="0.24378" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="-1.438815 -0.246043 3.096466"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12987" upper="0.73074" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.029104" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67085" upper="0.04112" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.023715" rpy="-2.521544 -0.318569 1.055309"/>
    <axis xyz="-0.468155 -0.797809 0.379909"/>
    <limit lower="-1.04124" upper="-0.22962" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="0.99951" offset="-0.32072"/>
  </joint>
</robot>
