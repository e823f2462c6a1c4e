<?xml version="1.0"?>
<robot name="proc_circle_9000486">
  <link name="post">
    <visual><origin xyz="0.051697 0.009587 0.028744" rpy="-0.667555 0.913734 -0.599808"/><geometry><cylinder radius="0.019165" length="0.119846"/></geometry></visual>
    <collision><origin xyz="0.051697 0.009587 0.028744" rpy="-0.667555 0.913734 -0.599808"/><geometry><cylinder radius="0.019165" length="0.119846"/></geometry></collision>
    <inertial><origin xyz="0.051697 0.009587 0.028744"/><mass value="0.50000"/><inertia ixx="2.8726e-03" ixy="0" ixz="0" iyy="2.8726e-03" iyz="0" izz="2.8726e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.023992 -0.012596 -0.008091" rpy="2.097677 -0.965510 -1.533549"/><geometry><box size="0.081063 0.081063 0.056559"/></geometry></visual>
    <collision><origin xyz="-0.023992 -0.012596 -0.008091" rpy="2.097677 -0.965510 -1.533549"/><geometry><box size="0.081063 0.081063 0.056559"/></geometry></collision>
    <inertial><origin xyz="-0.023992 -0.012596 -0.008091"/><mass value="0.30000"/><inertia ixx="1.9714e-04" ixy="0" ixz="0" iyy="1.9714e-04" iyz="0" izz="1.9714e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.047386 -0.606049 -2.785864"/><geometry><sphere radius="0.008082"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.047386 -0.606049 -2.785864"/><geometry><sphere radius="0.008082"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3062e-07" ixy="0" ixz="0" iyy="1.3062e-07" iyz="0" izz="1.3062e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.052327" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016163 0.016163 0.104653"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.052327" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016163 0.016163 0.104653"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.052327"/><mass value="0.01000"/><inertia ixx="1.0952e-05" ixy="0" ixz="0" iyy="1.0952e-05" iyz="0" izz="1.0952e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="3.091235 0.164139 -1.063515"/><geometry><sphere radius="0.008082"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="3.091235 0.164139 -1.063515"/><geometry><sphere radius="0.008082"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3062e-07" ixy="0" ixz="0" iyy="1.3062e-07" iyz="0" izz="1.3062e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.011704" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008082" length="0.023408"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011704" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008082" length="0.023408"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011704"/><mass value="0.01000"/><inertia ixx="2.1917e-06" ixy="0" ixz="0" iyy="2.1917e-06" iyz="0" izz="2.1917e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.009288" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007435" length="0.018576"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009288" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007435" length="0.018576"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009288"/><mass value="0.01000"/><inertia ixx="1.3803e-06" ixy="0" ixz="0" iyy="1.3803e-06" iyz="0" izz="1.3803e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.001349 -0.008017 -0.001754" rpy="1.798813 0.367504 0.249894"/><geometry><box size="0.013577 0.013577 0.016633"/></geometry></visual>
    <collision><origin xyz="0.001349 -0.008017 -0.001754" rpy="1.798813 0.367504 0.249894"/><geometry><box size="0.013577 0.013577 0.016633"/></geometry></collision>
    <inertial><origin xyz="0.001349 -0.008017 -0.001754"/><mass value="0.01000"/><inertia ixx="2.7666e-07" ixy="0" ixz="0" iyy="2.7666e-07" iyz="0" izz="2.7666e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.002578 0.002175 0.005401" rpy="-0.335204 0.455200 0.030932"/><geometry><box size="0.012284 0.012284 0.012735"/></geometry></visual>
    <collision><origin xyz="0.002578 0.002175 0.005401" rpy="-0.335204 0.455200 0.030932"/><geometry><box size="0.012284 0.012284 0.012735"/></geometry></collision>
    <inertial><origin xyz="0.002578 0.002175 0.005401"/><mass value="0.01000"/><inertia ixx="1.6218e-07" ixy="0" ixz="0" iyy="1.6218e-07" iyz="0" izz="1.6218e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001725 -0.000320 -0.000959" rpy="0.577884 0.003862 -0.066286"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.069528 -0.017498 0.000487" rpy="0.262254 0.185069 1.258011"/>
    <axis xyz="-0.554419 0.741925 -0.377050"/>
    <limit lower="-0.49971" upper="0.49971" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.047386 -0.606049 -2.785864"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49235" upper="1.62253" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.104653" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.043937 -0.040434 -0.039688" rpy="1.066825 -0.431594 2.187977"/>
    <axis xyz="0.123278 -0.118191 0.985309"/>
    <limit lower="-0.49971" upper="0.49971" effort="2" velocity="4"/>
    <mimic joint="f0_spread_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="3.091235 0.164139 -1.063515"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.62253" upper="0.49235" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.023408" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14699" upper="0.65267" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 -0.000000 0.018576" rpy="-1.786243 -0.162928 0.411866"/>
    <axis xyz="0.904239 0.230789 -0.359288"/>
    <limit lower="-0.12123" upper="0.82891" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.002698 -0.016033 -0.003509" rpy="1.929665 0.601529 -0.195299"/>
    <axis xyz="0.897744 0.027778 -0.439642"/>
    <limit lower="0.03434" upper="0.93819" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.005155 0.004351 0.010802" rpy="-0.335204 0.455200 0.030932"/>
  </joint>
</robot>
