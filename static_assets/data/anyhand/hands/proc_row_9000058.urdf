<?xml version="1.0"?>
<robot name="proc_row_9000058">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.023144 0.001390 -0.024127" rpy="2.586903 0.558183 2.338085"/><geometry><box size="0.066100 0.033050 0.066923"/></geometry></visual>
    <collision><origin xyz="0.023144 0.001390 -0.024127" rpy="2.586903 0.558183 2.338085"/><geometry><box size="0.066100 0.033050 0.066923"/></geometry></collision>
    <inertial><origin xyz="0.023144 0.001390 -0.024127"/><mass value="0.30000"/><inertia ixx="1.3436e-04" ixy="0" ixz="0" iyy="1.3436e-04" iyz="0" izz="1.3436e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.013467 0.012607 -0.005640" rpy="-1.907276 -0.483218 -0.657256"/><geometry><box size="0.019013 0.019013 0.038580"/></geometry></visual>
    <collision><origin xyz="0.013467 0.012607 -0.005640" rpy="-1.907276 -0.483218 -0.657256"/><geometry><box size="0.019013 0.019013 0.038580"/></geometry></collision>
    <inertial><origin xyz="0.013467 0.012607 -0.005640"/><mass value="0.01000"/><inertia ixx="1.4884e-06" ixy="0" ixz="0" iyy="1.4884e-06" iyz="0" izz="1.4884e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012618" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017492 0.017492 0.025236"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012618" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017492 0.017492 0.025236"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012618"/><mass value="0.01000"/><inertia ixx="6.3685e-07" ixy="0" ixz="0" iyy="6.3685e-07" iyz="0" izz="6.3685e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="1.858699 0.708510 -2.804231"/><geometry><sphere radius="0.008642"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="1.858699 0.708510 -2.804231"/><geometry><sphere radius="0.008642"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4938e-07" ixy="0" ixz="0" iyy="1.4938e-07" iyz="0" izz="1.4938e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.025595 -0.003959 -0.029372" rpy="2.591839 -0.495613 -2.077341"/><geometry><box size="0.017285 0.017285 0.078319"/></geometry></visual>
    <collision><origin xyz="-0.025595 -0.003959 -0.029372" rpy="2.591839 -0.495613 -2.077341"/><geometry><box size="0.017285 0.017285 0.078319"/></geometry></collision>
    <inertial><origin xyz="-0.025595 -0.003959 -0.029372"/><mass value="0.01000"/><inertia ixx="6.1338e-06" ixy="0" ixz="0" iyy="6.1338e-06" iyz="0" izz="6.1338e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.012038 0.007040 0.004015" rpy="0.842685 1.142016 -2.781265"/><geometry><sphere radius="0.014511"/></geometry></visual>
    <collision><origin xyz="-0.012038 0.007040 0.004015" rpy="0.842685 1.142016 -2.781265"/><geometry><sphere radius="0.014511"/></geometry></collision>
    <inertial><origin xyz="-0.012038 0.007040 0.004015"/><mass value="0.01000"/><inertia ixx="8.4232e-07" ixy="0" ixz="0" iyy="8.4232e-07" iyz="0" izz="8.4232e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000073 -0.003038 0.002063" rpy="0.919912 0.384373 -0.302221"/><geometry><sphere radius="0.007346"/></geometry></visual>
    <collision><origin xyz="-0.000073 -0.003038 0.002063" rpy="0.919912 0.384373 -0.302221"/><geometry><sphere radius="0.007346"/></geometry></collision>
    <inertial><origin xyz="-0.000073 -0.003038 0.002063"/><mass value="0.00400"/><inertia ixx="8.6341e-08" ixy="0" ixz="0" iyy="8.6341e-08" iyz="0" izz="8.6341e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.326465 -0.785636 -2.016810"/><geometry><sphere radius="0.008642"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.326465 -0.785636 -2.016810"/><geometry><sphere radius="0.008642"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4938e-07" ixy="0" ixz="0" iyy="1.4938e-07" iyz="0" izz="1.4938e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.020073 0.029757 -0.028415" rpy="2.690572 0.809789 -1.566833"/><geometry><box size="0.017285 0.017285 0.091561"/></geometry></visual>
    <collision><origin xyz="-0.020073 0.029757 -0.028415" rpy="2.690572 0.809789 -1.566833"/><geometry><box size="0.017285 0.017285 0.091561"/></geometry></collision>
    <inertial><origin xyz="-0.020073 0.029757 -0.028415"/><mass value="0.01000"/><inertia ixx="8.3834e-06" ixy="0" ixz="0" iyy="8.3834e-06" iyz="0" izz="8.3834e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003673" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007346"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003673" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007346"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003673"/><mass value="0.00400"/><inertia ixx="8.6341e-08" ixy="0" ixz="0" iyy="8.6341e-08" iyz="0" izz="8.6341e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="2.541659 -0.501625 -2.582697"/><geometry><sphere radius="0.008642"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="2.541659 -0.501625 -2.582697"/><geometry><sphere radius="0.008642"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4938e-07" ixy="0" ixz="0" iyy="1.4938e-07" iyz="0" izz="1.4938e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.017615 0.004914 0.039624" rpy="-0.187664 -0.391880 0.189347"/><geometry><box size="0.017285 0.017285 0.087281"/></geometry></visual>
    <collision><origin xyz="-0.017615 0.004914 0.039624" rpy="-0.187664 -0.391880 0.189347"/><geometry><box size="0.017285 0.017285 0.087281"/></geometry></collision>
    <inertial><origin xyz="-0.017615 0.004914 0.039624"/><mass value="0.01000"/><inertia ixx="7.6180e-06" ixy="0" ixz="0" iyy="7.6180e-06" iyz="0" izz="7.6180e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.073170 0.063636 0.061144" rpy="-0.938184 -0.302738 2.954446"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.019281 -0.043912 -0.020816" rpy="-1.907227 -0.603854 -1.029732"/>
    <axis xyz="-0.701029 0.540996 -0.464631"/>
    <limit lower="-1.27827" upper="0.10126" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.026934 0.025214 -0.011279" rpy="-1.907276 -0.483218 -0.657256"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.80011" upper="-0.22247" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.07111" offset="-0.38093"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.025236" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.065202 -0.006593 -0.045410" rpy="-0.574059 -0.179625 -1.534110"/>
    <axis xyz="-0.682736 0.061419 0.728079"/>
    <limit lower="-0.48816" upper="0.48816" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.382669 0.036452 -0.597815"/>
    <axis xyz="-0.426783 -0.769213 0.475571"/>
    <limit lower="0.08009" upper="1.02134" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.051189 -0.007917 -0.058744" rpy="-2.110797 -0.255815 0.135147"/>
    <axis xyz="-0.389063 -0.146590 -0.909473"/>
    <limit lower="0.06146" upper="1.11177" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.00962" offset="0.03060"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.024075 0.014079 0.008030" rpy="0.235525 0.728908 -2.331367"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.049673 -0.004295 -0.060174" rpy="-2.817553 -0.049009 0.479006"/>
    <axis xyz="-0.756678 0.613220 0.226713"/>
    <limit lower="-0.23240" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="3.121677 0.088019 2.787880"/>
    <axis xyz="0.002733 -0.689646 -0.724142"/>
    <limit lower="-0.11157" upper="1.18364" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="-0.040146 0.059514 -0.056831" rpy="2.690572 0.809789 -1.566833"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.043504 0.015705 -0.064939" rpy="0.866354 -0.888257 -1.866938"/>
    <axis xyz="-0.207480 0.843739 0.495032"/>
    <limit lower="0.00000" upper="0.49007" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.425305 -0.736451 -2.131948"/>
    <axis xyz="-0.907675 -0.173950 -0.381926"/>
    <limit lower="-1.69807" upper="0.02068" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.035229 0.009828 0.079248" rpy="-0.187664 -0.391880 0.189347"/>
  </joint>
</robot>
