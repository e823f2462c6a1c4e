<?xml version="1.0"?>
<robot name="proc_row_9000533">
  <link name="post">
    <visual><origin xyz="0.001064 -0.028716 -0.037224" rpy="-2.927226 0.626441 1.963391"/><geometry><cylinder radius="0.016273" length="0.094049"/></geometry></visual>
    <collision><origin xyz="0.001064 -0.028716 -0.037224" rpy="-2.927226 0.626441 1.963391"/><geometry><cylinder radius="0.016273" length="0.094049"/></geometry></collision>
    <inertial><origin xyz="0.001064 -0.028716 -0.037224"/><mass value="0.50000"/><inertia ixx="1.7691e-03" ixy="0" ixz="0" iyy="1.7691e-03" iyz="0" izz="1.7691e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.038275 0.025706 -0.019596" rpy="-2.263991 0.912017 0.398175"/><geometry><box size="0.094737 0.020095 0.100195"/></geometry></visual>
    <collision><origin xyz="-0.038275 0.025706 -0.019596" rpy="-2.263991 0.912017 0.398175"/><geometry><box size="0.094737 0.020095 0.100195"/></geometry></collision>
    <inertial><origin xyz="-0.038275 0.025706 -0.019596"/><mass value="0.30000"/><inertia ixx="3.0117e-04" ixy="0" ixz="0" iyy="3.0117e-04" iyz="0" izz="3.0117e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.100808 0.559776 1.383921"/><geometry><sphere radius="0.009398"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.100808 0.559776 1.383921"/><geometry><sphere radius="0.009398"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7663e-07" ixy="0" ixz="0" iyy="1.7663e-07" iyz="0" izz="1.7663e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.018715" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009398" length="0.037431"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018715" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009398" length="0.037431"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018715"/><mass value="0.01000"/><inertia ixx="5.6042e-06" ixy="0" ixz="0" iyy="5.6042e-06" iyz="0" izz="5.6042e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.014591" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008646" length="0.029181"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014591" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008646" length="0.029181"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014591"/><mass value="0.01000"/><inertia ixx="3.4061e-06" ixy="0" ixz="0" iyy="3.4061e-06" iyz="0" izz="3.4061e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.006678" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007894"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006678" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007894"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006678"/><mass value="0.01000"/><inertia ixx="2.4926e-07" ixy="0" ixz="0" iyy="2.4926e-07" iyz="0" izz="2.4926e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.025427 0.337212 -0.445390"/><geometry><sphere radius="0.008543"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.025427 0.337212 -0.445390"/><geometry><sphere radius="0.008543"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4597e-07" ixy="0" ixz="0" iyy="1.4597e-07" iyz="0" izz="1.4597e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.025638 0.009180 0.013410" rpy="-0.022193 -1.113084 -2.773004"/><geometry><box size="0.017086 0.017086 0.060710"/></geometry></visual>
    <collision><origin xyz="0.025638 0.009180 0.013410" rpy="-0.022193 -1.113084 -2.773004"/><geometry><box size="0.017086 0.017086 0.060710"/></geometry></collision>
    <inertial><origin xyz="0.025638 0.009180 0.013410"/><mass value="0.01000"/><inertia ixx="3.6857e-06" ixy="0" ixz="0" iyy="3.6857e-06" iyz="0" izz="3.6857e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.028298 0.015130 0.004356" rpy="0.664414 0.216476 0.979769"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.044712 0.030473 0.032810" rpy="-1.988813 -1.296018 -1.196558"/>
    <axis xyz="-0.581860 -0.356243 -0.731115"/>
    <limit lower="-1.26367" upper="1.26367" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.100808 0.559776 1.383921"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.95658" upper="0.09283" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.037431" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.95809" upper="0.01537" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.83233" offset="-0.11190"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.029181" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91649" upper="-0.04952" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.73086" offset="-0.16736"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.013356" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.084574 0.056902 -0.043271" rpy="-0.450864 1.039365 1.413099"/>
    <axis xyz="-0.031791 0.589987 -0.806787"/>
    <limit lower="0.00000" upper="0.24760" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.646389 -0.277762 1.487529"/>
    <axis xyz="-0.412218 -0.159215 0.897066"/>
    <limit lower="-0.14170" upper="1.44956" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.051276 0.018361 0.026821" rpy="0.770439 1.331477 2.804922"/>
  </joint>
</robot>
