<?xml version="1.0"?>
<robot name="proc_opposed_9000052">
  <link name="post">
    <visual><origin xyz="0.026274 0.010597 -0.000084" rpy="1.575377 0.863347 1.957649"/><geometry><cylinder radius="0.016736" length="0.056661"/></geometry></visual>
    <collision><origin xyz="0.026274 0.010597 -0.000084" rpy="1.575377 0.863347 1.957649"/><geometry><cylinder radius="0.016736" length="0.056661"/></geometry></collision>
    <inertial><origin xyz="0.026274 0.010597 -0.000084"/><mass value="0.50000"/><inertia ixx="6.4210e-04" ixy="0" ixz="0" iyy="6.4210e-04" iyz="0" izz="6.4210e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.010288 0.008342 0.001765" rpy="1.237901 -1.154658 2.558441"/><geometry><box size="0.056500 0.089220 0.026725"/></geometry></visual>
    <collision><origin xyz="0.010288 0.008342 0.001765" rpy="1.237901 -1.154658 2.558441"/><geometry><box size="0.056500 0.089220 0.026725"/></geometry></collision>
    <inertial><origin xyz="0.010288 0.008342 0.001765"/><mass value="0.30000"/><inertia ixx="2.3880e-04" ixy="0" ixz="0" iyy="2.3880e-04" iyz="0" izz="2.3880e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.013498 0.006105 0.011768" rpy="0.348031 -0.847751 -0.875405"/><geometry><box size="0.014446 0.014446 0.037838"/></geometry></visual>
    <collision><origin xyz="-0.013498 0.006105 0.011768" rpy="0.348031 -0.847751 -0.875405"/><geometry><box size="0.014446 0.014446 0.037838"/></geometry></collision>
    <inertial><origin xyz="-0.013498 0.006105 0.011768"/><mass value="0.01000"/><inertia ixx="1.4318e-06" ixy="0" ixz="0" iyy="1.4318e-06" iyz="0" izz="1.4318e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.014163" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013290 0.013290 0.028326"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014163" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013290 0.013290 0.028326"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014163"/><mass value="0.01000"/><inertia ixx="8.0235e-07" ixy="0" ixz="0" iyy="8.0235e-07" iyz="0" izz="8.0235e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.005556 0.008433 0.003534" rpy="-1.031774 0.871859 -0.153217"/><geometry><sphere radius="0.010699"/></geometry></visual>
    <collision><origin xyz="0.005556 0.008433 0.003534" rpy="-1.031774 0.871859 -0.153217"/><geometry><sphere radius="0.010699"/></geometry></collision>
    <inertial><origin xyz="0.005556 0.008433 0.003534"/><mass value="0.01000"/><inertia ixx="4.5790e-07" ixy="0" ixz="0" iyy="4.5790e-07" iyz="0" izz="4.5790e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.022615" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007223" length="0.045230"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022615" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007223" length="0.045230"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022615"/><mass value="0.01000"/><inertia ixx="8.1830e-06" ixy="0" ixz="0" iyy="8.1830e-06" iyz="0" izz="8.1830e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000963 -0.006823 -0.015098" rpy="-2.897943 -0.355675 -2.330935"/><geometry><box size="0.013290 0.013290 0.033192"/></geometry></visual>
    <collision><origin xyz="-0.000963 -0.006823 -0.015098" rpy="-2.897943 -0.355675 -2.330935"/><geometry><box size="0.013290 0.013290 0.033192"/></geometry></collision>
    <inertial><origin xyz="-0.000963 -0.006823 -0.015098"/><mass value="0.01000"/><inertia ixx="1.1017e-06" ixy="0" ixz="0" iyy="1.1017e-06" iyz="0" izz="1.1017e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.010398" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006067" length="0.020796"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010398" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006067" length="0.020796"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010398"/><mass value="0.01000"/><inertia ixx="1.7299e-06" ixy="0" ixz="0" iyy="1.7299e-06" iyz="0" izz="1.7299e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000576 -0.006820 0.025612" rpy="0.243427 -0.095445 0.450717"/><geometry><cylinder radius="0.007223" length="0.053022"/></geometry></visual>
    <collision><origin xyz="0.000576 -0.006820 0.025612" rpy="0.243427 -0.095445 0.450717"/><geometry><cylinder radius="0.007223" length="0.053022"/></geometry></collision>
    <inertial><origin xyz="0.000576 -0.006820 0.025612"/><mass value="0.01000"/><inertia ixx="1.1245e-05" ixy="0" ixz="0" iyy="1.1245e-05" iyz="0" izz="1.1245e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.017818 -0.004802 -0.007640" rpy="1.974589 -0.230487 1.210220"/><geometry><box size="0.013290 0.013290 0.039945"/></geometry></visual>
    <collision><origin xyz="0.017818 -0.004802 -0.007640" rpy="1.974589 -0.230487 1.210220"/><geometry><box size="0.013290 0.013290 0.039945"/></geometry></collision>
    <inertial><origin xyz="0.017818 -0.004802 -0.007640"/><mass value="0.01000"/><inertia ixx="1.5956e-06" ixy="0" ixz="0" iyy="1.5956e-06" iyz="0" izz="1.5956e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001855 -0.000748 0.000006" rpy="-1.973999 -0.685725 -2.634446"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.051506 -0.006347 0.001930" rpy="-0.133339 -0.501170 -2.110142"/>
    <axis xyz="-0.423923 0.508033 -0.749794"/>
    <limit lower="-1.22770" upper="0.43098" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.026995 0.012210 0.023536" rpy="0.348031 -0.847751 -0.875405"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02064" upper="0.93541" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.028326" rpy="1.174011 -0.546052 -0.731656"/>
    <axis xyz="0.635867 -0.098195 -0.765526"/>
    <limit lower="-0.01413" upper="0.79279" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="0.73942" offset="0.05113"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.011113 0.016866 0.007067" rpy="-1.863101 -1.051026 -1.258531"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.040015 0.001233 0.033077" rpy="1.031853 -1.154658 2.558441"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79910" upper="0.19509" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.045230" rpy="-2.717126 0.058038 -2.274422"/>
    <axis xyz="0.645897 0.679380 -0.348223"/>
    <limit lower="-0.77463" upper="-0.09366" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.001925 -0.013647 -0.030196" rpy="-2.897943 -0.355675 -2.330935"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08554" upper="0.70246" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.009594 0.047443 -0.008007" rpy="-1.734443 0.695798 -0.641026"/>
    <axis xyz="0.896038 0.433628 0.095301"/>
    <limit lower="-0.49572" upper="1.54038" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.001153 -0.013640 0.051225" rpy="-2.102817 -1.305556 0.720413"/>
    <axis xyz="-0.343483 -0.910950 -0.228452"/>
    <limit lower="-1.14488" upper="0.17241" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.035635 -0.009605 -0.015280" rpy="1.974589 -0.230487 1.210220"/>
  </joint>
</robot>
