<?xml version="1.0"?>
<robot name="proc_opposed_9000009">
  <link name="palm">
    <visual><origin xyz="0.018848 0.006012 -0.014285" rpy="-2.781372 -0.894967 -0.141020"/><geometry><box size="0.067344 0.072308 0.048803"/></geometry></visual>
    <collision><origin xyz="0.018848 0.006012 -0.014285" rpy="-2.781372 -0.894967 -0.141020"/><geometry><box size="0.067344 0.072308 0.048803"/></geometry></collision>
    <inertial><origin xyz="0.018848 0.006012 -0.014285"/><mass value="0.30000"/><inertia ixx="1.5686e-04" ixy="0" ixz="0" iyy="1.5686e-04" iyz="0" izz="1.5686e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.030573" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017505 0.017505 0.061146"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.030573" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017505 0.017505 0.061146"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.030573"/><mass value="0.01000"/><inertia ixx="3.7389e-06" ixy="0" ixz="0" iyy="3.7389e-06" iyz="0" izz="3.7389e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.010662 -0.001876 -0.016011" rpy="-3.071979 -0.590927 -3.091894"/><geometry><cylinder radius="0.008052" length="0.038656"/></geometry></visual>
    <collision><origin xyz="-0.010662 -0.001876 -0.016011" rpy="-3.071979 -0.590927 -3.091894"/><geometry><cylinder radius="0.008052" length="0.038656"/></geometry></collision>
    <inertial><origin xyz="-0.010662 -0.001876 -0.016011"/><mass value="0.01000"/><inertia ixx="5.9770e-06" ixy="0" ixz="0" iyy="5.9770e-06" iyz="0" izz="5.9770e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.021015 0.009143 0.011827" rpy="1.089056 -0.142824 -1.906898"/><geometry><cylinder radius="0.008753" length="0.051580"/></geometry></visual>
    <collision><origin xyz="-0.021015 0.009143 0.011827" rpy="1.089056 -0.142824 -1.906898"/><geometry><cylinder radius="0.008753" length="0.051580"/></geometry></collision>
    <inertial><origin xyz="-0.021015 0.009143 0.011827"/><mass value="0.01000"/><inertia ixx="1.0642e-05" ixy="0" ixz="0" iyy="1.0642e-05" iyz="0" izz="1.0642e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.018949 -0.001072 -0.002276" rpy="-1.832943 -1.093450 -1.393333"/><geometry><box size="0.016105 0.016105 0.038230"/></geometry></visual>
    <collision><origin xyz="0.018949 -0.001072 -0.002276" rpy="-1.832943 -1.093450 -1.393333"/><geometry><box size="0.016105 0.016105 0.038230"/></geometry></collision>
    <inertial><origin xyz="0.018949 -0.001072 -0.002276"/><mass value="0.01000"/><inertia ixx="1.4615e-06" ixy="0" ixz="0" iyy="1.4615e-06" iyz="0" izz="1.4615e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.042198" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008753" length="0.084396"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.042198" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008753" length="0.084396"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.042198"/><mass value="0.01000"/><inertia ixx="2.8491e-05" ixy="0" ixz="0" iyy="2.8491e-05" iyz="0" izz="2.8491e-05"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.019291" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008753" length="0.038583"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019291" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008753" length="0.038583"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019291"/><mass value="0.01000"/><inertia ixx="5.9546e-06" ixy="0" ixz="0" iyy="5.9546e-06" iyz="0" izz="5.9546e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.014152" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016105 0.016105 0.028304"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014152" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016105 0.016105 0.028304"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014152"/><mass value="0.01000"/><inertia ixx="8.0114e-07" ixy="0" ixz="0" iyy="8.0114e-07" iyz="0" izz="8.0114e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.003107" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014704 0.014704 0.006214"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003107" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014704 0.014704 0.006214"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003107"/><mass value="0.01000"/><inertia ixx="2.1622e-07" ixy="0" ixz="0" iyy="2.1622e-07" iyz="0" izz="2.1622e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.022063" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017505 0.017505 0.044125"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022063" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017505 0.017505 0.044125"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022063"/><mass value="0.01000"/><inertia ixx="1.9471e-06" ixy="0" ixz="0" iyy="1.9471e-06" iyz="0" izz="1.9471e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012025" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012025"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012025" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012025"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012025"/><mass value="0.01000"/><inertia ixx="5.7845e-07" ixy="0" ixz="0" iyy="5.7845e-07" iyz="0" izz="5.7845e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.927086 -0.222319 1.715592"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.036339 -0.006075 -0.056345" rpy="-2.909160 -0.894967 -0.141020"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.44676" upper="0.41906" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.061146" rpy="-3.024935 0.584329 -3.035575"/>
    <axis xyz="0.829399 0.041254 -0.557131"/>
    <limit lower="-1.03866" upper="0.14571" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.021324 -0.003753 -0.032023" rpy="-3.071979 -0.590927 -3.091894"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.049295 -0.007915 -0.040024" rpy="-1.895072 -0.154384 -2.518854"/>
    <axis xyz="0.326451 0.934435 -0.142339"/>
    <limit lower="-1.26307" upper="0.15058" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.042030 0.018287 0.023655" rpy="-1.920288 -0.384666 2.835678"/>
    <axis xyz="-0.081104 0.452209 -0.888217"/>
    <limit lower="-1.47232" upper="0.00083" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.037897 -0.002143 -0.004552" rpy="-1.832943 -1.093450 -1.393333"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.062251 -0.009754 -0.023703" rpy="-3.014765 -0.894967 -0.141020"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.07549" upper="0.38265" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.029752 0.039098 -0.046025" rpy="2.743165 0.894967 3.000573"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94345" upper="0.37417" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.038583" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78473" upper="-0.01979" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.028304" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05118" upper="1.10640" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.006214" rpy="-0.208875 -0.532186 -1.106325"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.055664 0.035420 -0.013383" rpy="2.558849 0.894967 3.000573"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16571" upper="1.24767" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.044125" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86344" upper="0.23527" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.70661" offset="0.06817"/>
  </joint>
</robot>
