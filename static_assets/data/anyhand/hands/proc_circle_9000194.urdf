<?xml version="1.0"?>
<robot name="proc_circle_9000194">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.048024" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012522" length="0.096047"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.048024" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012522" length="0.096047"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.048024"/><mass value="0.50000"/><inertia ixx="1.8450e-03" ixy="0" ixz="0" iyy="1.8450e-03" iyz="0" izz="1.8450e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.011670 0.010912 0.002966" rpy="1.387033 0.049805 -2.331895"/><geometry><cylinder radius="0.040291" length="0.032501"/></geometry></visual>
    <collision><origin xyz="-0.011670 0.010912 0.002966" rpy="1.387033 0.049805 -2.331895"/><geometry><cylinder radius="0.040291" length="0.032501"/></geometry></collision>
    <inertial><origin xyz="-0.011670 0.010912 0.002966"/><mass value="0.30000"/><inertia ixx="1.9480e-04" ixy="0" ixz="0" iyy="1.9480e-04" iyz="0" izz="1.9480e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.021669 -0.004874 0.007945" rpy="1.205390 -0.340601 -1.222446"/><geometry><box size="0.020194 0.020194 0.047176"/></geometry></visual>
    <collision><origin xyz="-0.021669 -0.004874 0.007945" rpy="1.205390 -0.340601 -1.222446"/><geometry><box size="0.020194 0.020194 0.047176"/></geometry></collision>
    <inertial><origin xyz="-0.021669 -0.004874 0.007945"/><mass value="0.01000"/><inertia ixx="2.2256e-06" ixy="0" ixz="0" iyy="2.2256e-06" iyz="0" izz="2.2256e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.022009" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009289" length="0.044017"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022009" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009289" length="0.044017"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022009"/><mass value="0.01000"/><inertia ixx="7.7501e-06" ixy="0" ixz="0" iyy="7.7501e-06" iyz="0" izz="7.7501e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.001379 0.000090 0.001512" rpy="-0.670999 0.340824 -1.106907"/><geometry><sphere radius="0.008482"/></geometry></visual>
    <collision><origin xyz="0.001379 0.000090 0.001512" rpy="-0.670999 0.340824 -1.106907"/><geometry><sphere radius="0.008482"/></geometry></collision>
    <inertial><origin xyz="0.001379 0.000090 0.001512"/><mass value="0.01000"/><inertia ixx="2.8775e-07" ixy="0" ixz="0" iyy="2.8775e-07" iyz="0" izz="2.8775e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.026202 -0.010247 -0.008066" rpy="-2.071412 -0.959159 2.364711"/><geometry><cylinder radius="0.010097" length="0.058536"/></geometry></visual>
    <collision><origin xyz="-0.026202 -0.010247 -0.008066" rpy="-2.071412 -0.959159 2.364711"/><geometry><cylinder radius="0.010097" length="0.058536"/></geometry></collision>
    <inertial><origin xyz="-0.026202 -0.010247 -0.008066"/><mass value="0.01000"/><inertia ixx="1.3706e-05" ixy="0" ixz="0" iyy="1.3706e-05" iyz="0" izz="1.3706e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.022567" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009289" length="0.045134"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022567" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009289" length="0.045134"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022567"/><mass value="0.01000"/><inertia ixx="8.1485e-06" ixy="0" ixz="0" iyy="8.1485e-06" iyz="0" izz="8.1485e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.003582 -0.002990 0.022109" rpy="-0.041250 -0.203926 0.896513"/><geometry><cylinder radius="0.010097" length="0.045192"/></geometry></visual>
    <collision><origin xyz="-0.003582 -0.002990 0.022109" rpy="-0.041250 -0.203926 0.896513"/><geometry><cylinder radius="0.010097" length="0.045192"/></geometry></collision>
    <inertial><origin xyz="-0.003582 -0.002990 0.022109"/><mass value="0.01000"/><inertia ixx="8.1691e-06" ixy="0" ixz="0" iyy="8.1691e-06" iyz="0" izz="8.1691e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.018647" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018579 0.018579 0.037295"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018647" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.018579 0.018579 0.037295"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018647"/><mass value="0.01000"/><inertia ixx="1.3909e-06" ixy="0" ixz="0" iyy="1.3909e-06" iyz="0" izz="1.3909e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.011699" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008482" length="0.023398"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011699" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008482" length="0.023398"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011699"/><mass value="0.01000"/><inertia ixx="2.1898e-06" ixy="0" ixz="0" iyy="2.1898e-06" iyz="0" izz="2.1898e-06"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.001229 -0.001744 0.003723" rpy="-0.444317 0.280663 -2.000760"/><geometry><sphere radius="0.008583"/></geometry></visual>
    <collision><origin xyz="0.001229 -0.001744 0.003723" rpy="-0.444317 0.280663 -2.000760"/><geometry><sphere radius="0.008583"/></geometry></collision>
    <inertial><origin xyz="0.001229 -0.001744 0.003723"/><mass value="0.00400"/><inertia ixx="1.1786e-07" ixy="0" ixz="0" iyy="1.1786e-07" iyz="0" izz="1.1786e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.025649 0.015432 0.006461" rpy="-1.318645 0.562958 1.165814"/><geometry><cylinder radius="0.010097" length="0.061246"/></geometry></visual>
    <collision><origin xyz="-0.025649 0.015432 0.006461" rpy="-1.318645 0.562958 1.165814"/><geometry><cylinder radius="0.010097" length="0.061246"/></geometry></collision>
    <inertial><origin xyz="-0.025649 0.015432 0.006461"/><mass value="0.01000"/><inertia ixx="1.5004e-05" ixy="0" ixz="0" iyy="1.5004e-05" iyz="0" izz="1.5004e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.836165 -0.801157 1.712898"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.875289 1.380477 2.118780"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.039142 0.017113 0.027374" rpy="0.927197 0.286485 -1.087544"/>
    <axis xyz="0.321738 -0.885942 0.334054"/>
    <limit lower="-0.33144" upper="0.78173" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.043338 -0.009747 0.015889" rpy="1.205390 -0.340601 -1.222446"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81444" upper="0.03450" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.044017" rpy="0.059630 -0.738520 0.963964"/>
    <axis xyz="-0.421693 0.842877 0.334264"/>
    <limit lower="-0.63216" upper="0.16328" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.015909 0.044171 0.019238" rpy="0.968912 0.712214 -0.857766"/>
    <axis xyz="0.409470 -0.402554 -0.818709"/>
    <limit lower="-1.60456" upper="0.28839" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.052405 -0.020494 -0.016133" rpy="-2.071412 -0.959159 2.364711"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.11321" upper="-0.00461" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.045134" rpy="-0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.026685 0.041286 -0.012554" rpy="-0.843540 -1.321720 -0.138974"/>
    <axis xyz="0.611401 0.764968 0.202516"/>
    <limit lower="-0.33524" upper="0.66876" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.007165 -0.005980 0.044218" rpy="-0.041250 -0.203926 0.896513"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.07012" upper="0.23123" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.19656" offset="-0.21991"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.037295" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03731" upper="0.85518" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.71501" offset="0.32701"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="-0.000000 0.000000 0.023398" rpy="-0.438179 -0.290538 2.002092"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.047461 0.017115 -0.005370" rpy="-0.356457 0.135270 -0.098121"/>
    <axis xyz="0.333200 0.777272 -0.533690"/>
    <limit lower="-0.31429" upper="1.68865" effort="2" velocity="4"/>
  </joint>
</robot>
