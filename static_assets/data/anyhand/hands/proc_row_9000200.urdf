<?xml version="1.0"?>
<robot name="proc_row_9000200">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.039191 -0.003692 0.034575" rpy="-0.826579 0.227649 -1.459812"/><geometry><box size="0.089034 0.019092 0.104785"/></geometry></visual>
    <collision><origin xyz="0.039191 -0.003692 0.034575" rpy="-0.826579 0.227649 -1.459812"/><geometry><box size="0.089034 0.019092 0.104785"/></geometry></collision>
    <inertial><origin xyz="0.039191 -0.003692 0.034575"/><mass value="0.30000"/><inertia ixx="3.2940e-04" ixy="0" ixz="0" iyy="3.2940e-04" iyz="0" izz="3.2940e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.017262 -0.002111 0.011248" rpy="-0.026821 -0.996468 0.153630"/><geometry><cylinder radius="0.007355" length="0.041422"/></geometry></visual>
    <collision><origin xyz="-0.017262 -0.002111 0.011248" rpy="-0.026821 -0.996468 0.153630"/><geometry><cylinder radius="0.007355" length="0.041422"/></geometry></collision>
    <inertial><origin xyz="-0.017262 -0.002111 0.011248"/><mass value="0.01000"/><inertia ixx="6.8632e-06" ixy="0" ixz="0" iyy="6.8632e-06" iyz="0" izz="6.8632e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.019312" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006767" length="0.038624"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019312" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006767" length="0.038624"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019312"/><mass value="0.01000"/><inertia ixx="5.9672e-06" ixy="0" ixz="0" iyy="5.9672e-06" iyz="0" izz="5.9672e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.004685 0.019016 0.010226" rpy="-0.958324 0.634924 0.153289"/><geometry><box size="0.013373 0.013373 0.044188"/></geometry></visual>
    <collision><origin xyz="0.004685 0.019016 0.010226" rpy="-0.958324 0.634924 0.153289"/><geometry><box size="0.013373 0.013373 0.044188"/></geometry></collision>
    <inertial><origin xyz="0.004685 0.019016 0.010226"/><mass value="0.01000"/><inertia ixx="1.9526e-06" ixy="0" ixz="0" iyy="1.9526e-06" iyz="0" izz="1.9526e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.006197 0.006989 0.001791" rpy="-1.120071 -1.123674 -1.136868"/><geometry><cylinder radius="0.006151" length="0.019021"/></geometry></visual>
    <collision><origin xyz="0.006197 0.006989 0.001791" rpy="-1.120071 -1.123674 -1.136868"/><geometry><cylinder radius="0.006151" length="0.019021"/></geometry></collision>
    <inertial><origin xyz="0.006197 0.006989 0.001791"/><mass value="0.01000"/><inertia ixx="1.4472e-06" ixy="0" ixz="0" iyy="1.4472e-06" iyz="0" izz="1.4472e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.021367 0.005057 -0.016252" rpy="-2.444004 -0.682084 -0.693545"/><geometry><box size="0.013373 0.013373 0.054635"/></geometry></visual>
    <collision><origin xyz="0.021367 0.005057 -0.016252" rpy="-2.444004 -0.682084 -0.693545"/><geometry><box size="0.013373 0.013373 0.054635"/></geometry></collision>
    <inertial><origin xyz="0.021367 0.005057 -0.016252"/><mass value="0.01000"/><inertia ixx="2.9849e-06" ixy="0" ixz="0" iyy="2.9849e-06" iyz="0" izz="2.9849e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.009110" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006151" length="0.018220"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009110" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006151" length="0.018220"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009110"/><mass value="0.01000"/><inertia ixx="1.3279e-06" ixy="0" ixz="0" iyy="1.3279e-06" iyz="0" izz="1.3279e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.121222 -0.020723 -0.035390" rpy="2.868033 1.159259 -0.738255"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.001036 0.027874 0.046740" rpy="-1.233723 0.664110 0.337385"/>
    <axis xyz="0.536873 0.083135 0.839557"/>
    <limit lower="-0.15297" upper="1.51163" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.034524 -0.004222 0.022495" rpy="-0.026821 -0.996468 0.153630"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.10547" upper="1.32628" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.67332" offset="0.25846"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.038624" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.082266 0.021730 0.081019" rpy="0.206605 -0.384739 -1.699300"/>
    <axis xyz="0.795676 0.122933 -0.593116"/>
    <limit lower="-0.01438" upper="1.30950" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.009370 0.038032 0.020453" rpy="1.772073 0.295711 1.712477"/>
    <axis xyz="0.181786 -0.392301 0.901695"/>
    <limit lower="0.04909" upper="1.31227" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.012393 0.013977 0.003583" rpy="-1.120071 -1.123674 -1.136868"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.088491 -0.037356 0.067653" rpy="1.755095 -0.588630 -0.831633"/>
    <axis xyz="0.596933 -0.496238 0.630412"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.042734 0.010114 -0.032503" rpy="-2.444004 -0.682084 -0.693545"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.018220" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
