<?xml version="1.0"?>
<robot name="proc_circle_9000171">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018227" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.048148" length="0.036455"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018227" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.048148" length="0.036455"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018227"/><mass value="0.30000"/><inertia ixx="2.7819e-04" ixy="0" ixz="0" iyy="2.7819e-04" iyz="0" izz="2.7819e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.020501" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007706" length="0.041002"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020501" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007706" length="0.041002"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020501"/><mass value="0.01000"/><inertia ixx="6.7247e-06" ixy="0" ixz="0" iyy="6.7247e-06" iyz="0" izz="6.7247e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017427" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007089" length="0.034853"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017427" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007089" length="0.034853"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017427"/><mass value="0.01000"/><inertia ixx="4.8589e-06" ixy="0" ixz="0" iyy="4.8589e-06" iyz="0" izz="4.8589e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.030009" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007706" length="0.060018"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030009" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007706" length="0.060018"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030009"/><mass value="0.01000"/><inertia ixx="1.4408e-05" ixy="0" ixz="0" iyy="1.4408e-05" iyz="0" izz="1.4408e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.021428 0.003516 0.000099" rpy="1.566114 0.222134 1.732403"/><geometry><cylinder radius="0.007706" length="0.043430"/></geometry></visual>
    <collision><origin xyz="0.021428 0.003516 0.000099" rpy="1.566114 0.222134 1.732403"/><geometry><cylinder radius="0.007706" length="0.043430"/></geometry></collision>
    <inertial><origin xyz="0.021428 0.003516 0.000099"/><mass value="0.01000"/><inertia ixx="7.5448e-06" ixy="0" ixz="0" iyy="7.5448e-06" iyz="0" izz="7.5448e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.006161" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014179 0.014179 0.012322"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006161" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014179 0.014179 0.012322"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006161"/><mass value="0.01000"/><inertia ixx="2.0104e-07" ixy="0" ixz="0" iyy="2.0104e-07" iyz="0" izz="2.0104e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.005819" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012946 0.012946 0.011638"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.005819" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.012946 0.012946 0.011638"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.005819"/><mass value="0.01000"/><inertia ixx="1.6759e-07" ixy="0" ixz="0" iyy="1.6759e-07" iyz="0" izz="1.6759e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.002615 -0.001379 0.013656" rpy="0.090603 0.193225 -0.043321"/><geometry><box size="0.015412 0.015412 0.027945"/></geometry></visual>
    <collision><origin xyz="0.002615 -0.001379 0.013656" rpy="0.090603 0.193225 -0.043321"/><geometry><box size="0.015412 0.015412 0.027945"/></geometry></collision>
    <inertial><origin xyz="0.002615 -0.001379 0.013656"/><mass value="0.01000"/><inertia ixx="7.8095e-07" ixy="0" ixz="0" iyy="7.8095e-07" iyz="0" izz="7.8095e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.013589" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007089" length="0.027178"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013589" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007089" length="0.027178"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013589"/><mass value="0.01000"/><inertia ixx="2.9545e-06" ixy="0" ixz="0" iyy="2.9545e-06" iyz="0" izz="2.9545e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.004881" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.012946 0.012946 0.009762"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004881" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.012946 0.012946 0.009762"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004881"/><mass value="0.01000"/><inertia ixx="1.6759e-07" ixy="0" ixz="0" iyy="1.6759e-07" iyz="0" izz="1.6759e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.011952" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007706" length="0.023903"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011952" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007706" length="0.023903"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011952"/><mass value="0.01000"/><inertia ixx="2.2854e-06" ixy="0" ixz="0" iyy="2.2854e-06" iyz="0" izz="2.2854e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.002542 -0.001229 -0.009991" rpy="2.887977 -0.108639 0.724161"/><geometry><box size="0.014179 0.014179 0.020764"/></geometry></visual>
    <collision><origin xyz="0.002542 -0.001229 -0.009991" rpy="2.887977 -0.108639 0.724161"/><geometry><box size="0.014179 0.014179 0.020764"/></geometry></collision>
    <inertial><origin xyz="0.002542 -0.001229 -0.009991"/><mass value="0.01000"/><inertia ixx="4.3116e-07" ixy="0" ixz="0" iyy="4.3116e-07" iyz="0" izz="4.3116e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.009446" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012946 0.012946 0.018891"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.009446" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012946 0.012946 0.018891"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.009446"/><mass value="0.01000"/><inertia ixx="3.5689e-07" ixy="0" ixz="0" iyy="3.5689e-07" iyz="0" izz="3.5689e-07"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="-0.004195 -0.000250 -0.005511" rpy="2.654728 -0.451631 -2.200640"/><geometry><box size="0.011713 0.011713 0.013860"/></geometry></visual>
    <collision><origin xyz="-0.004195 -0.000250 -0.005511" rpy="2.654728 -0.451631 -2.200640"/><geometry><box size="0.011713 0.011713 0.013860"/></geometry></collision>
    <inertial><origin xyz="-0.004195 -0.000250 -0.005511"/><mass value="0.01000"/><inertia ixx="1.9210e-07" ixy="0" ixz="0" iyy="1.9210e-07" iyz="0" izz="1.9210e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.049421 0.064310 -0.016905" rpy="-1.766312 -0.646680 -1.335412"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.032220 0.012171 0.046161" rpy="-0.058372 -0.000000 1.209612"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.33948" upper="1.41508" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.041002" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.08127" upper="1.21034" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.022810 -0.025806 0.046161" rpy="-0.137792 0.000000 2.417762"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.41508" upper="0.33948" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.060018" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.014206 -0.031376 0.046161" rpy="1.730700 -1.412865 0.489401"/>
    <axis xyz="0.156951 -0.962720 0.220312"/>
    <limit lower="-1.41508" upper="0.33948" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.042857 0.007032 0.000198" rpy="1.566114 0.222134 1.732403"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68149" upper="-0.07179" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.012322" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01958" upper="0.78271" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.011638" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.033763 0.006807 0.046161" rpy="-0.356022 -0.166892 -1.264876"/>
    <axis xyz="-0.980469 0.042501 0.192025"/>
    <limit lower="-1.41508" upper="0.33948" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.005230 -0.002758 0.027313" rpy="0.090603 0.193225 -0.043321"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87580" upper="0.07888" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 -0.000000 0.027178" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.15623" upper="-0.13241" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="0.96767" offset="-0.25874"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="-0.000000 -0.000000 0.009762" rpy="-0.257163 0.018746 1.347032"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.008524 0.033370 0.046161" rpy="-0.109277 -0.000000 -0.250095"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.41508" upper="0.33948" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.023903" rpy="-3.019162 -0.247360 0.695059"/>
    <axis xyz="0.744639 0.658602 0.108425"/>
    <limit lower="-0.11640" upper="0.79560" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.005084 -0.002459 -0.019982" rpy="2.887977 -0.108639 0.724161"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.88226" upper="-0.05747" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="-0.000000 0.000000 0.018891" rpy="-3.096185 0.650120 -2.299323"/>
    <axis xyz="0.529961 0.727095 -0.436433"/>
    <limit lower="-1.23914" upper="-0.32513" effort="2" velocity="4"/>
    <mimic joint="f4_j3" multiplier="0.98693" offset="-0.31842"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_tip"/>
    <origin xyz="-0.008389 -0.000501 -0.011021" rpy="2.654728 -0.451631 -2.200640"/>
  </joint>
</robot>
