<?xml version="1.0"?>
<robot name="proc_circle_9000309">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010233" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.109618 0.109618 0.020467"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010233" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.109618 0.109618 0.020467"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010233"/><mass value="0.30000"/><inertia ixx="3.6049e-04" ixy="0" ixz="0" iyy="3.6049e-04" iyz="0" izz="3.6049e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.039194" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007580" length="0.078389"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039194" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007580" length="0.078389"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039194"/><mass value="0.01000"/><inertia ixx="2.4579e-05" ixy="0" ixz="0" iyy="2.4579e-05" iyz="0" izz="2.4579e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.001187 0.012962 -0.012038" rpy="3.057687 0.821149 -1.593877"/><geometry><box size="0.015160 0.015160 0.035459"/></geometry></visual>
    <collision><origin xyz="-0.001187 0.012962 -0.012038" rpy="3.057687 0.821149 -1.593877"/><geometry><box size="0.015160 0.015160 0.035459"/></geometry></collision>
    <inertial><origin xyz="-0.001187 0.012962 -0.012038"/><mass value="0.01000"/><inertia ixx="1.2573e-06" ixy="0" ixz="0" iyy="1.2573e-06" iyz="0" izz="1.2573e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.016201" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006973" length="0.032401"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016201" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006973" length="0.032401"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016201"/><mass value="0.01000"/><inertia ixx="4.1993e-06" ixy="0" ixz="0" iyy="4.1993e-06" iyz="0" izz="4.1993e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.014046" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012734 0.012734 0.028091"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014046" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012734 0.012734 0.028091"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014046"/><mass value="0.01000"/><inertia ixx="7.8912e-07" ixy="0" ixz="0" iyy="7.8912e-07" iyz="0" izz="7.8912e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.004451" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005761" length="0.008902"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004451" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005761" length="0.008902"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004451"/><mass value="0.01000"/><inertia ixx="3.1701e-07" ixy="0" ixz="0" iyy="3.1701e-07" iyz="0" izz="3.1701e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.016372 0.006706 -0.001180" rpy="1.717397 -1.097576 -2.090230"/><geometry><box size="0.015160 0.015160 0.035462"/></geometry></visual>
    <collision><origin xyz="-0.016372 0.006706 -0.001180" rpy="1.717397 -1.097576 -2.090230"/><geometry><box size="0.015160 0.015160 0.035462"/></geometry></collision>
    <inertial><origin xyz="-0.016372 0.006706 -0.001180"/><mass value="0.01000"/><inertia ixx="1.2576e-06" ixy="0" ixz="0" iyy="1.2576e-06" iyz="0" izz="1.2576e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013299" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013947 0.013947 0.026597"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013299" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013947 0.013947 0.026597"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013299"/><mass value="0.01000"/><inertia ixx="7.0742e-07" ixy="0" ixz="0" iyy="7.0742e-07" iyz="0" izz="7.0742e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.002496 -0.009833 0.002772" rpy="-1.296593 0.230708 -2.828725"/><geometry><cylinder radius="0.006367" length="0.021033"/></geometry></visual>
    <collision><origin xyz="0.002496 -0.009833 0.002772" rpy="-1.296593 0.230708 -2.828725"/><geometry><cylinder radius="0.006367" length="0.021033"/></geometry></collision>
    <inertial><origin xyz="0.002496 -0.009833 0.002772"/><mass value="0.01000"/><inertia ixx="1.7695e-06" ixy="0" ixz="0" iyy="1.7695e-06" iyz="0" izz="1.7695e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.025719 -0.019194 0.008499" rpy="1.172694 -0.849523 1.235569"/><geometry><box size="0.015160 0.015160 0.066396"/></geometry></visual>
    <collision><origin xyz="0.025719 -0.019194 0.008499" rpy="1.172694 -0.849523 1.235569"/><geometry><box size="0.015160 0.015160 0.066396"/></geometry></collision>
    <inertial><origin xyz="0.025719 -0.019194 0.008499"/><mass value="0.01000"/><inertia ixx="4.4084e-06" ixy="0" ixz="0" iyy="4.4084e-06" iyz="0" izz="4.4084e-06"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.027657" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015160 0.015160 0.055313"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027657" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015160 0.015160 0.055313"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027657"/><mass value="0.01000"/><inertia ixx="3.0595e-06" ixy="0" ixz="0" iyy="3.0595e-06" iyz="0" izz="3.0595e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000853 -0.008762 0.005479" rpy="-0.874115 -0.603345 2.601346"/><geometry><cylinder radius="0.006973" length="0.020739"/></geometry></visual>
    <collision><origin xyz="-0.000853 -0.008762 0.005479" rpy="-0.874115 -0.603345 2.601346"/><geometry><cylinder radius="0.006973" length="0.020739"/></geometry></collision>
    <inertial><origin xyz="-0.000853 -0.008762 0.005479"/><mass value="0.01000"/><inertia ixx="1.7205e-06" ixy="0" ixz="0" iyy="1.7205e-06" iyz="0" izz="1.7205e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.011656 0.093565 0.067247" rpy="2.623859 -0.071092 -0.851724"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.020151 0.035969 0.030047" rpy="-0.096964 -0.000000 -0.510671"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.45932" upper="0.46854" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.078389" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.020444 0.035804 0.030047" rpy="2.322456 -0.135544 -1.067837"/>
    <axis xyz="-0.015725 -0.681199 -0.731929"/>
    <limit lower="-0.43510" upper="0.87201" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.002374 0.025924 -0.024076" rpy="3.057687 0.821149 -1.593877"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.62516" upper="-0.02516" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.032401" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19175" upper="0.61092" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 -0.000000 0.028091" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.88300" upper="0.19639" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.008902" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.040428 -0.008091 0.030047" rpy="2.082443 1.288770 -1.994969"/>
    <axis xyz="-0.226231 -0.395641 0.890105"/>
    <limit lower="-0.44967" upper="0.90686" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.032743 0.013411 -0.002361" rpy="1.717397 -1.097576 -2.090230"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08473" upper="0.85414" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.026597" rpy="-1.295989 -0.239666 2.835437"/>
    <axis xyz="0.926246 0.299634 0.228667"/>
    <limit lower="-0.75627" upper="0.02850" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-0.88998" offset="0.05390"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.001760 -0.041192 0.030047" rpy="-1.161393 -0.898860 1.969988"/>
    <axis xyz="0.217242 0.623584 0.750965"/>
    <limit lower="-0.29681" upper="1.47736" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.040100 -0.009583 0.030047" rpy="-0.103559 0.000000 -1.805383"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.055313" rpy="-1.011984 0.082351 -2.358267"/>
    <axis xyz="-0.706169 0.423536 0.567400"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="-0.001706 -0.017525 0.010958" rpy="-0.874115 -0.603345 2.601346"/>
  </joint>
</robot>
