<?xml version="1.0"?>
<robot name="proc_row_9000181">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.114307" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018220" length="0.228614"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.114307" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.018220" length="0.228614"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.114307"/><mass value="0.50000"/><inertia ixx="1.0453e-02" ixy="0" ixz="0" iyy="1.0453e-02" iyz="0" izz="1.0453e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000458 -0.008348 -0.038149" rpy="-2.952933 0.105263 2.693374"/><geometry><cylinder radius="0.038838" length="0.078110"/></geometry></visual>
    <collision><origin xyz="0.000458 -0.008348 -0.038149" rpy="-2.952933 0.105263 2.693374"/><geometry><cylinder radius="0.038838" length="0.078110"/></geometry></collision>
    <inertial><origin xyz="0.000458 -0.008348 -0.038149"/><mass value="0.30000"/><inertia ixx="7.3213e-04" ixy="0" ixz="0" iyy="7.3213e-04" iyz="0" izz="7.3213e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.024540" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017180 0.017180 0.049079"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024540" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017180 0.017180 0.049079"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024540"/><mass value="0.01000"/><inertia ixx="2.4088e-06" ixy="0" ixz="0" iyy="2.4088e-06" iyz="0" izz="2.4088e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.006716" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007903"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006716" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007903"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006716"/><mass value="0.01000"/><inertia ixx="2.4981e-07" ixy="0" ixz="0" iyy="2.4981e-07" iyz="0" izz="2.4981e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.019116 0.016947 0.028816" rpy="0.647318 0.353866 1.866327"/><geometry><box size="0.015618 0.015618 0.077019"/></geometry></visual>
    <collision><origin xyz="0.019116 0.016947 0.028816" rpy="0.647318 0.353866 1.866327"/><geometry><box size="0.015618 0.015618 0.077019"/></geometry></collision>
    <inertial><origin xyz="0.019116 0.016947 0.028816"/><mass value="0.01000"/><inertia ixx="5.9320e-06" ixy="0" ixz="0" iyy="5.9320e-06" iyz="0" izz="5.9320e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.017577 0.012581 -0.004348" rpy="1.809711 0.585748 2.325856"/><geometry><cylinder radius="0.007809" length="0.044097"/></geometry></visual>
    <collision><origin xyz="0.017577 0.012581 -0.004348" rpy="1.809711 0.585748 2.325856"/><geometry><cylinder radius="0.007809" length="0.044097"/></geometry></collision>
    <inertial><origin xyz="0.017577 0.012581 -0.004348"/><mass value="0.01000"/><inertia ixx="7.7783e-06" ixy="0" ixz="0" iyy="7.7783e-06" iyz="0" izz="7.7783e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.008990" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007184" length="0.017980"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008990" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007184" length="0.017980"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008990"/><mass value="0.01000"/><inertia ixx="1.2931e-06" ixy="0" ixz="0" iyy="1.2931e-06" iyz="0" izz="1.2931e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.004128 -0.001655 -0.002765" rpy="2.128121 0.058980 -1.152843"/><geometry><cylinder radius="0.006560" length="0.010474"/></geometry></visual>
    <collision><origin xyz="-0.004128 -0.001655 -0.002765" rpy="2.128121 0.058980 -1.152843"/><geometry><cylinder radius="0.006560" length="0.010474"/></geometry></collision>
    <inertial><origin xyz="-0.004128 -0.001655 -0.002765"/><mass value="0.01000"/><inertia ixx="4.3878e-07" ixy="0" ixz="0" iyy="4.3878e-07" iyz="0" izz="4.3878e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.004455" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005935"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004455" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005935"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004455"/><mass value="0.01000"/><inertia ixx="1.4089e-07" ixy="0" ixz="0" iyy="1.4089e-07" iyz="0" izz="1.4089e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003319" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006638"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003319" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006638"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003319"/><mass value="0.00400"/><inertia ixx="7.0494e-08" ixy="0" ixz="0" iyy="7.0494e-08" iyz="0" izz="7.0494e-08"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.815375 0.927145 0.862768"/>
    <axis xyz="-0.390281 0.142105 -0.909663"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.137265 -1.142472 -0.349188"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.023433 -0.040838" rpy="1.780409 -0.459422 -3.128498"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.002154 -0.068352 -0.002669" rpy="1.355604 -0.015396 -0.015467"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19663" upper="1.04415" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.049079" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11171" upper="1.19402" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.013432" rpy="0.077928 0.791163 1.581069"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.016704 -0.029485 -0.083353" rpy="-2.682334 0.343401 -1.750261"/>
    <axis xyz="-0.273202 0.897374 -0.346527"/>
    <limit lower="-0.10913" upper="1.06464" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.038232 0.033895 0.057632" rpy="0.647318 0.353866 1.866327"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.015526 -0.009850 -0.088036" rpy="-1.510952 0.848014 -1.011013"/>
    <axis xyz="-0.571087 0.606834 -0.552823"/>
    <limit lower="-0.01899" upper="0.71019" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.035155 0.025162 -0.008696" rpy="1.809711 0.585748 2.325856"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99080" upper="-0.07800" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.017980" rpy="-2.602322 0.908001 -0.851984"/>
    <axis xyz="0.405185 -0.912333 -0.058946"/>
    <limit lower="0.06431" upper="0.66431" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.008256 -0.003309 -0.005530" rpy="2.128121 0.058980 -1.152843"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19067" upper="0.89259" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.008910" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
