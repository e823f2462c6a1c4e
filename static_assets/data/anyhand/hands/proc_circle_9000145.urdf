<?xml version="1.0"?>
<robot name="proc_circle_9000145">
  <link name="palm">
    <visual><origin xyz="-0.020843 0.005223 -0.012578" rpy="2.287063 0.692838 -1.308913"/><geometry><cylinder radius="0.041125" length="0.049796"/></geometry></visual>
    <collision><origin xyz="-0.020843 0.005223 -0.012578" rpy="2.287063 0.692838 -1.308913"/><geometry><cylinder radius="0.041125" length="0.049796"/></geometry></collision>
    <inertial><origin xyz="-0.020843 0.005223 -0.012578"/><mass value="0.30000"/><inertia ixx="2.9756e-04" ixy="0" ixz="0" iyy="2.9756e-04" iyz="0" izz="2.9756e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="1.109508 0.155527 -1.347999"/><geometry><sphere radius="0.007608"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="1.109508 0.155527 -1.347999"/><geometry><sphere radius="0.007608"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1577e-07" ixy="0" ixz="0" iyy="1.1577e-07" iyz="0" izz="1.1577e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.024998" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007608" length="0.049996"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.024998" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007608" length="0.049996"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.024998"/><mass value="0.01000"/><inertia ixx="9.9983e-06" ixy="0" ixz="0" iyy="9.9983e-06" iyz="0" izz="9.9983e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.016790" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007000" length="0.033580"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016790" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007000" length="0.033580"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016790"/><mass value="0.01000"/><inertia ixx="4.5103e-06" ixy="0" ixz="0" iyy="4.5103e-06" iyz="0" izz="4.5103e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.012580" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006391" length="0.025160"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012580" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006391" length="0.025160"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012580"/><mass value="0.01000"/><inertia ixx="2.5320e-06" ixy="0" ixz="0" iyy="2.5320e-06" iyz="0" izz="2.5320e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007608"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007608"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1577e-07" ixy="0" ixz="0" iyy="1.1577e-07" iyz="0" izz="1.1577e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.029572 0.011834 0.000141" rpy="-1.564246 -0.829059 -1.194962"/><geometry><cylinder radius="0.007608" length="0.063705"/></geometry></visual>
    <collision><origin xyz="0.029572 0.011834 0.000141" rpy="-1.564246 -0.829059 -1.194962"/><geometry><cylinder radius="0.007608" length="0.063705"/></geometry></collision>
    <inertial><origin xyz="0.029572 0.011834 0.000141"/><mass value="0.01000"/><inertia ixx="1.6233e-05" ixy="0" ixz="0" iyy="1.6233e-05" iyz="0" izz="1.6233e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.006703" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006703" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006703"/><mass value="0.01000"/><inertia ixx="1.9598e-07" ixy="0" ixz="0" iyy="1.9598e-07" iyz="0" izz="1.9598e-07"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.041108 -0.003310 -0.050845" rpy="2.543269 -0.002806 -0.271624"/>
    <axis xyz="0.858112 0.265107 -0.439730"/>
    <limit lower="0.00000" upper="0.22946" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="1.109508 0.155527 -1.347999"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.25671" upper="0.79466" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.049996" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73833" upper="-0.04531" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.033580" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.09418" upper="0.95316" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.025160" rpy="3.006896 -0.352247 1.230483"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.058431 0.028090 -0.009101" rpy="2.045467 -0.421442 -2.081889"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.28511" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.558887 -1.190108 0.840127"/>
    <axis xyz="0.247967 -0.628416 0.737296"/>
    <limit lower="-0.26550" upper="1.17669" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.059145 0.023669 0.000282" rpy="-1.564246 -0.829059 -1.194962"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01712" upper="1.54503" effort="2" velocity="4"/>
  </joint>
</robot>
