<?xml version="1.0"?>
<robot name="proc_opposed_9000504">
  <link name="post">
    <visual><origin xyz="0.051096 -0.014996 -0.000480" rpy="1.616430 -1.371970 1.240590"/><geometry><cylinder radius="0.019556" length="0.106507"/></geometry></visual>
    <collision><origin xyz="0.051096 -0.014996 -0.000480" rpy="1.616430 -1.371970 1.240590"/><geometry><cylinder radius="0.019556" length="0.106507"/></geometry></collision>
    <inertial><origin xyz="0.051096 -0.014996 -0.000480"/><mass value="0.50000"/><inertia ixx="2.2688e-03" ixy="0" ixz="0" iyy="2.2688e-03" iyz="0" izz="2.2688e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020330" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.085078 0.093805 0.040661"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020330" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.085078 0.093805 0.040661"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020330"/><mass value="0.30000"/><inertia ixx="2.6398e-04" ixy="0" ixz="0" iyy="2.6398e-04" iyz="0" izz="2.6398e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007156"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007156"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0242e-07" ixy="0" ixz="0" iyy="1.0242e-07" iyz="0" izz="1.0242e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.020889 0.016853 -0.013595" rpy="2.218454 -0.724325 1.785000"/><geometry><box size="0.014312 0.014312 0.060172"/></geometry></visual>
    <collision><origin xyz="0.020889 0.016853 -0.013595" rpy="2.218454 -0.724325 1.785000"/><geometry><box size="0.014312 0.014312 0.060172"/></geometry></collision>
    <inertial><origin xyz="0.020889 0.016853 -0.013595"/><mass value="0.01000"/><inertia ixx="3.6207e-06" ixy="0" ixz="0" iyy="3.6207e-06" iyz="0" izz="3.6207e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.024497" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006584" length="0.048994"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.024497" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006584" length="0.048994"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.024497"/><mass value="0.01000"/><inertia ixx="9.6017e-06" ixy="0" ixz="0" iyy="9.6017e-06" iyz="0" izz="9.6017e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007156"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007156"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0242e-07" ixy="0" ixz="0" iyy="1.0242e-07" iyz="0" izz="1.0242e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.023431" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014312 0.014312 0.046861"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.023431" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014312 0.014312 0.046861"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.023431"/><mass value="0.01000"/><inertia ixx="2.1960e-06" ixy="0" ixz="0" iyy="2.1960e-06" iyz="0" izz="2.1960e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.022953" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006584" length="0.045906"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022953" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006584" length="0.045906"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022953"/><mass value="0.01000"/><inertia ixx="8.4294e-06" ixy="0" ixz="0" iyy="8.4294e-06" iyz="0" izz="8.4294e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.616430 -1.371970 1.240590"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.012479 0.060007 -1.608521"/>
    <axis xyz="0.997490 -0.070299 0.008479"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000120 0.001805 0.000853" rpy="-1.129948 -0.008479 -0.070359"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.035746 0.049817" rpy="-0.128063 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.45450" upper="0.45450" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.249576 -0.767436 1.793851"/>
    <axis xyz="-0.159203 0.731831 0.662630"/>
    <limit lower="-0.22781" upper="1.07063" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.041777 0.033707 -0.027189" rpy="2.218454 -0.724325 1.785000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.15528" upper="-0.00148" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.048994" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.035746 0.049817" rpy="-0.224270 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.33335" upper="0.33335" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.45228" upper="0.46888" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.046861" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.83985" upper="0.17003" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.99413" offset="-0.34609"/>
  </joint>
</robot>
