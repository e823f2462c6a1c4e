<?xml version="1.0"?>
<robot name="proc_circle_9000033">
  <link name="palm">
    <visual><origin xyz="0.022114 0.002952 0.000178" rpy="-1.556900 0.959471 -1.426728"/><geometry><box size="0.105971 0.105971 0.044622"/></geometry></visual>
    <collision><origin xyz="0.022114 0.002952 0.000178" rpy="-1.556900 0.959471 -1.426728"/><geometry><box size="0.105971 0.105971 0.044622"/></geometry></collision>
    <inertial><origin xyz="0.022114 0.002952 0.000178"/><mass value="0.30000"/><inertia ixx="3.3689e-04" ixy="0" ixz="0" iyy="3.3689e-04" iyz="0" izz="3.3689e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.037602" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016223 0.016223 0.075204"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037602" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016223 0.016223 0.075204"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037602"/><mass value="0.01000"/><inertia ixx="5.6556e-06" ixy="0" ixz="0" iyy="5.6556e-06" iyz="0" izz="5.6556e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.001693 0.007818 0.006578" rpy="-0.868558 -0.182988 0.060434"/><geometry><box size="0.014925 0.014925 0.020714"/></geometry></visual>
    <collision><origin xyz="-0.001693 0.007818 0.006578" rpy="-0.868558 -0.182988 0.060434"/><geometry><box size="0.014925 0.014925 0.020714"/></geometry></collision>
    <inertial><origin xyz="-0.001693 0.007818 0.006578"/><mass value="0.01000"/><inertia ixx="4.2906e-07" ixy="0" ixz="0" iyy="4.2906e-07" iyz="0" izz="4.2906e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000057 0.002026 0.002789" rpy="0.344152 -0.536919 -2.153941"/><geometry><sphere radius="0.006895"/></geometry></visual>
    <collision><origin xyz="-0.000057 0.002026 0.002789" rpy="0.344152 -0.536919 -2.153941"/><geometry><sphere radius="0.006895"/></geometry></collision>
    <inertial><origin xyz="-0.000057 0.002026 0.002789"/><mass value="0.00400"/><inertia ixx="7.6058e-08" ixy="0" ixz="0" iyy="7.6058e-08" iyz="0" izz="7.6058e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.021345 0.009957 0.022341" rpy="-0.807486 0.094964 -1.043845"/><geometry><cylinder radius="0.008111" length="0.064926"/></geometry></visual>
    <collision><origin xyz="0.021345 0.009957 0.022341" rpy="-0.807486 0.094964 -1.043845"/><geometry><cylinder radius="0.008111" length="0.064926"/></geometry></collision>
    <inertial><origin xyz="0.021345 0.009957 0.022341"/><mass value="0.01000"/><inertia ixx="1.6862e-05" ixy="0" ixz="0" iyy="1.6862e-05" iyz="0" izz="1.6862e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.006241 -0.013210 0.016223" rpy="0.360500 0.653210 -1.456931"/><geometry><box size="0.016223 0.016223 0.043665"/></geometry></visual>
    <collision><origin xyz="-0.006241 -0.013210 0.016223" rpy="0.360500 0.653210 -1.456931"/><geometry><box size="0.016223 0.016223 0.043665"/></geometry></collision>
    <inertial><origin xyz="-0.006241 -0.013210 0.016223"/><mass value="0.01000"/><inertia ixx="1.9066e-06" ixy="0" ixz="0" iyy="1.9066e-06" iyz="0" izz="1.9066e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014772" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014925 0.014925 0.029544"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014772" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014925 0.014925 0.029544"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014772"/><mass value="0.01000"/><inertia ixx="8.7283e-07" ixy="0" ixz="0" iyy="8.7283e-07" iyz="0" izz="8.7283e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.007431 -0.004051 -0.006424" rpy="-2.457501 0.675937 -2.724371"/><geometry><cylinder radius="0.006814" length="0.021250"/></geometry></visual>
    <collision><origin xyz="0.007431 -0.004051 -0.006424" rpy="-2.457501 0.675937 -2.724371"/><geometry><cylinder radius="0.006814" length="0.021250"/></geometry></collision>
    <inertial><origin xyz="0.007431 -0.004051 -0.006424"/><mass value="0.01000"/><inertia ixx="1.8062e-06" ixy="0" ixz="0" iyy="1.8062e-06" iyz="0" izz="1.8062e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.005377 -0.001065 0.001582" rpy="1.240778 0.543647 1.199905"/><geometry><cylinder radius="0.006165" length="0.011411"/></geometry></visual>
    <collision><origin xyz="0.005377 -0.001065 0.001582" rpy="1.240778 0.543647 1.199905"/><geometry><cylinder radius="0.006165" length="0.011411"/></geometry></collision>
    <inertial><origin xyz="0.005377 -0.001065 0.001582"/><mass value="0.01000"/><inertia ixx="5.2083e-07" ixy="0" ixz="0" iyy="5.2083e-07" iyz="0" izz="5.2083e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.021658" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008111" length="0.043316"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021658" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008111" length="0.043316"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021658"/><mass value="0.01000"/><inertia ixx="7.5051e-06" ixy="0" ixz="0" iyy="7.5051e-06" iyz="0" izz="7.5051e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.014123" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014925 0.014925 0.028246"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014123" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.014925 0.014925 0.028246"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014123"/><mass value="0.01000"/><inertia ixx="7.9783e-07" ixy="0" ixz="0" iyy="7.9783e-07" iyz="0" izz="7.9783e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009255" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009255"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009255" rpy="-0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009255"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009255"/><mass value="0.01000"/><inertia ixx="3.4264e-07" ixy="0" ixz="0" iyy="3.4264e-07" iyz="0" izz="3.4264e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.059353 -0.031172 0.003530" rpy="1.410068 -1.490730 1.803049"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.075204" rpy="0.871343 0.164168 0.101179"/>
    <axis xyz="0.981509 0.059389 0.181969"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.003385 0.015637 0.013156" rpy="0.931694 0.859889 2.181063"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.055000 0.003956 -0.038291" rpy="-0.675433 0.620647 -0.615270"/>
    <axis xyz="-0.500635 0.860450 0.094822"/>
    <limit lower="-1.14049" upper="0.31499" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.042689 0.019914 0.044682" rpy="-0.807486 0.094964 -1.043845"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.049214 0.045333 -0.005464" rpy="0.992821 0.221865 2.294081"/>
    <axis xyz="-0.090229 0.788994 0.607739"/>
    <limit lower="-0.80134" upper="0.15141" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.012481 -0.026420 0.032447" rpy="0.360500 0.653210 -1.456931"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04718" upper="0.67435" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.029544" rpy="-2.578941 -0.774493 3.075204"/>
    <axis xyz="0.713201 0.316122 0.625628"/>
    <limit lower="-0.75221" upper="0.17199" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.014861 -0.008102 -0.012847" rpy="-1.919544 0.778774 -0.918642"/>
    <axis xyz="-0.310191 -0.797636 0.517261"/>
    <limit lower="-0.78081" upper="-0.07295" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.010754 -0.002130 0.003165" rpy="1.240778 0.543647 1.199905"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.052557 0.017671 0.037847" rpy="1.481786 0.275159 1.701233"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.29451" upper="0.82808" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.043316" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77371" upper="0.03101" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.028246" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15837" upper="0.66986" effort="2" velocity="4"/>
  </joint>
</robot>
