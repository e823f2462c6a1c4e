<?xml version="1.0"?>
<robot name="proc_opposed_9000248">
  <link name="post">
    <visual><origin xyz="0.054055 0.033591 -0.103281" rpy="-3.104077 -0.551104 0.484460"/><geometry><cylinder radius="0.019753" length="0.242629"/></geometry></visual>
    <collision><origin xyz="0.054055 0.033591 -0.103281" rpy="-3.104077 -0.551104 0.484460"/><geometry><cylinder radius="0.019753" length="0.242629"/></geometry></collision>
    <inertial><origin xyz="0.054055 0.033591 -0.103281"/><mass value="0.50000"/><inertia ixx="1.1774e-02" ixy="0" ixz="0" iyy="1.1774e-02" iyz="0" izz="1.1774e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012649" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.048680 0.089268 0.025298"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012649" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.048680 0.089268 0.025298"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012649"/><mass value="0.30000"/><inertia ixx="2.3907e-04" ixy="0" ixz="0" iyy="2.3907e-04" iyz="0" izz="2.3907e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.005437 0.014436 0.020873" rpy="0.484745 0.430094 2.111725"/><geometry><cylinder radius="0.009666" length="0.051908"/></geometry></visual>
    <collision><origin xyz="0.005437 0.014436 0.020873" rpy="0.484745 0.430094 2.111725"/><geometry><cylinder radius="0.009666" length="0.051908"/></geometry></collision>
    <inertial><origin xyz="0.005437 0.014436 0.020873"/><mass value="0.01000"/><inertia ixx="1.0778e-05" ixy="0" ixz="0" iyy="1.0778e-05" iyz="0" izz="1.0778e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.001506 -0.003985 -0.019527" rpy="-2.985802 -0.148440 -2.747521"/><geometry><box size="0.017786 0.017786 0.039972"/></geometry></visual>
    <collision><origin xyz="-0.001506 -0.003985 -0.019527" rpy="-2.985802 -0.148440 -2.747521"/><geometry><box size="0.017786 0.017786 0.039972"/></geometry></collision>
    <inertial><origin xyz="-0.001506 -0.003985 -0.019527"/><mass value="0.01000"/><inertia ixx="1.5978e-06" ixy="0" ixz="0" iyy="1.5978e-06" iyz="0" izz="1.5978e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.031277" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019333 0.019333 0.062554"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031277" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019333 0.019333 0.062554"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031277"/><mass value="0.01000"/><inertia ixx="3.9130e-06" ixy="0" ixz="0" iyy="3.9130e-06" iyz="0" izz="3.9130e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.034713" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019333 0.019333 0.069426"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034713" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019333 0.019333 0.069426"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034713"/><mass value="0.01000"/><inertia ixx="4.8200e-06" ixy="0" ixz="0" iyy="4.8200e-06" iyz="0" izz="4.8200e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.763996 -1.178643 -2.662296"/>
    <axis xyz="0.158286 -0.359947 -0.919447"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.994540 1.166673 -1.156500"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.010673 0.030968 0.036965" rpy="0.672100 -0.327205 -2.087778"/>
    <axis xyz="0.468035 -0.779160 0.416956"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.010874 0.028871 0.041745" rpy="2.746386 -0.151131 -0.701045"/>
    <axis xyz="-0.913199 -0.379729 0.147896"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.010673 0.030968 0.036965" rpy="-0.122521 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23605" upper="0.33293" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.030968 0.036965" rpy="-0.111526 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.24150" upper="0.24743" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.069426" rpy="-1.489629 -0.244253 0.619327"/>
  </joint>
</robot>
