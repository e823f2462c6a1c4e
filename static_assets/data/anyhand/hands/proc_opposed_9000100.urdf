<?xml version="1.0"?>
<robot name="proc_opposed_9000100">
  <link name="palm">
    <visual><origin xyz="0.014077 -0.001618 0.000705" rpy="1.502966 0.747337 1.410191"/><geometry><box size="0.043051 0.094366 0.028374"/></geometry></visual>
    <collision><origin xyz="0.014077 -0.001618 0.000705" rpy="1.502966 0.747337 1.410191"/><geometry><box size="0.043051 0.094366 0.028374"/></geometry></collision>
    <inertial><origin xyz="0.014077 -0.001618 0.000705"/><mass value="0.30000"/><inertia ixx="2.6715e-04" ixy="0" ixz="0" iyy="2.6715e-04" iyz="0" izz="2.6715e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007091 0.014661 0.019187" rpy="-0.155631 -0.689273 -0.878405"/><geometry><cylinder radius="0.007612" length="0.050333"/></geometry></visual>
    <collision><origin xyz="-0.007091 0.014661 0.019187" rpy="-0.155631 -0.689273 -0.878405"/><geometry><cylinder radius="0.007612" length="0.050333"/></geometry></collision>
    <inertial><origin xyz="-0.007091 0.014661 0.019187"/><mass value="0.01000"/><inertia ixx="1.0134e-05" ixy="0" ixz="0" iyy="1.0134e-05" iyz="0" izz="1.0134e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013003" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014005 0.014005 0.026007"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013003" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014005 0.014005 0.026007"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013003"/><mass value="0.01000"/><inertia ixx="6.7636e-07" ixy="0" ixz="0" iyy="6.7636e-07" iyz="0" izz="6.7636e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 -0.000000 0.007461" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006394" length="0.014921"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.007461" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006394" length="0.014921"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.007461"/><mass value="0.01000"/><inertia ixx="8.9059e-07" ixy="0" ixz="0" iyy="8.9059e-07" iyz="0" izz="8.9059e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 -0.000000 0.005102" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.011570 0.011570 0.010203"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005102" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.011570 0.011570 0.010203"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005102"/><mass value="0.01000"/><inertia ixx="1.3386e-07" ixy="0" ixz="0" iyy="1.3386e-07" iyz="0" izz="1.3386e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019192" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015223 0.015223 0.038384"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019192" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015223 0.015223 0.038384"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019192"/><mass value="0.01000"/><inertia ixx="1.4734e-06" ixy="0" ixz="0" iyy="1.4734e-06" iyz="0" izz="1.4734e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012775" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014005 0.014005 0.025549"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012775" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014005 0.014005 0.025549"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012775"/><mass value="0.01000"/><inertia ixx="6.5277e-07" ixy="0" ixz="0" iyy="6.5277e-07" iyz="0" izz="6.5277e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007658" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007658"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007658" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007658"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007658"/><mass value="0.01000"/><inertia ixx="2.3456e-07" ixy="0" ixz="0" iyy="2.3456e-07" iyz="0" izz="2.3456e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.004073 -0.026600 0.030428" rpy="0.597649 0.436696 -0.404025"/><geometry><cylinder radius="0.007612" length="0.081241"/></geometry></visual>
    <collision><origin xyz="0.004073 -0.026600 0.030428" rpy="0.597649 0.436696 -0.404025"/><geometry><cylinder radius="0.007612" length="0.081241"/></geometry></collision>
    <inertial><origin xyz="0.004073 -0.026600 0.030428"/><mass value="0.01000"/><inertia ixx="2.6400e-05" ixy="0" ixz="0" iyy="2.6400e-05" iyz="0" izz="2.6400e-05"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.027131" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015223 0.015223 0.054262"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027131" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015223 0.015223 0.054262"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027131"/><mass value="0.01000"/><inertia ixx="2.9444e-06" ixy="0" ixz="0" iyy="2.9444e-06" iyz="0" izz="2.9444e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.012193" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014005 0.014005 0.024385"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012193" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014005 0.014005 0.024385"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012193"/><mass value="0.01000"/><inertia ixx="5.9465e-07" ixy="0" ixz="0" iyy="5.9465e-07" iyz="0" izz="5.9465e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 -0.000000 0.011392" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012787 0.012787 0.022784"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011392" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012787 0.012787 0.022784"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011392"/><mass value="0.01000"/><inertia ixx="5.1913e-07" ixy="0" ixz="0" iyy="5.1913e-07" iyz="0" izz="5.1913e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.038005 0.012686 0.034659" rpy="1.932520 -0.180205 1.962143"/>
    <axis xyz="0.492643 -0.594001 0.635977"/>
    <limit lower="-0.43194" upper="0.87046" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.014183 0.029322 0.038373" rpy="-0.155631 -0.689273 -0.878405"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.51892" upper="0.18567" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.23202" offset="-0.39650"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.026007" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.70693" upper="0.50731" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.85552" offset="0.08777"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.014921" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.47351" upper="1.15350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.17245" offset="0.08292"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.010203" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.040331 0.027042 0.021182" rpy="1.492628 0.747337 1.410191"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66182" upper="0.19711" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.038384" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09755" upper="1.02595" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.025549" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.97643" upper="-0.02510" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.015315" rpy="-0.362513 0.915503 -2.725645"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.035050 -0.035708 -0.017405" rpy="-2.306928 -0.168156 -1.629998"/>
    <axis xyz="-0.833196 0.356229 0.422948"/>
    <limit lower="-1.40819" upper="0.40647" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.037376 -0.021352 -0.030882" rpy="-1.622506 -0.747337 -1.731402"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.35304" upper="0.88585" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.054262" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29055" upper="1.18205" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.10792" offset="0.15060"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.024385" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77054" upper="0.11455" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.63370" offset="-0.15917"/>
  </joint>
</robot>
