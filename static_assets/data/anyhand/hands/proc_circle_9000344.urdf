<?xml version="1.0"?>
<robot name="proc_circle_9000344">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.024372" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.099033 0.099033 0.048743"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024372" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.099033 0.099033 0.048743"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024372"/><mass value="0.30000"/><inertia ixx="2.9423e-04" ixy="0" ixz="0" iyy="2.9423e-04" iyz="0" izz="2.9423e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.018658" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014193 0.014193 0.037316"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018658" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014193 0.014193 0.037316"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018658"/><mass value="0.01000"/><inertia ixx="1.3925e-06" ixy="0" ixz="0" iyy="1.3925e-06" iyz="0" izz="1.3925e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017459" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013058 0.013058 0.034918"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017459" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013058 0.013058 0.034918"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017459"/><mass value="0.01000"/><inertia ixx="1.2193e-06" ixy="0" ixz="0" iyy="1.2193e-06" iyz="0" izz="1.2193e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.005081 0.006368 -0.001511" rpy="-1.819239 0.734984 0.504967"/><geometry><box size="0.011922 0.011922 0.016572"/></geometry></visual>
    <collision><origin xyz="-0.005081 0.006368 -0.001511" rpy="-1.819239 0.734984 0.504967"/><geometry><box size="0.011922 0.011922 0.016572"/></geometry></collision>
    <inertial><origin xyz="-0.005081 0.006368 -0.001511"/><mass value="0.01000"/><inertia ixx="2.7462e-07" ixy="0" ixz="0" iyy="2.7462e-07" iyz="0" izz="2.7462e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.002352 0.000528 0.000067" rpy="1.533532 0.724518 1.767094"/><geometry><sphere radius="0.005393"/></geometry></visual>
    <collision><origin xyz="0.002352 0.000528 0.000067" rpy="1.533532 0.724518 1.767094"/><geometry><sphere radius="0.005393"/></geometry></collision>
    <inertial><origin xyz="0.002352 0.000528 0.000067"/><mass value="0.01000"/><inertia ixx="1.1635e-07" ixy="0" ixz="0" iyy="1.1635e-07" iyz="0" izz="1.1635e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.009313 0.013666 -0.029719" rpy="3.114511 -0.507133 2.224699"/><geometry><box size="0.014193 0.014193 0.068020"/></geometry></visual>
    <collision><origin xyz="-0.009313 0.013666 -0.029719" rpy="3.114511 -0.507133 2.224699"/><geometry><box size="0.014193 0.014193 0.068020"/></geometry></collision>
    <inertial><origin xyz="-0.009313 0.013666 -0.029719"/><mass value="0.01000"/><inertia ixx="4.6268e-06" ixy="0" ixz="0" iyy="4.6268e-06" iyz="0" izz="4.6268e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.030519" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007097" length="0.061039"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.030519" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007097" length="0.061039"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.030519"/><mass value="0.01000"/><inertia ixx="1.4903e-05" ixy="0" ixz="0" iyy="1.4903e-05" iyz="0" izz="1.4903e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000763 -0.012023 -0.001739" rpy="1.770956 -0.769338 -0.076843"/><geometry><box size="0.013058 0.013058 0.024344"/></geometry></visual>
    <collision><origin xyz="0.000763 -0.012023 -0.001739" rpy="1.770956 -0.769338 -0.076843"/><geometry><box size="0.013058 0.013058 0.024344"/></geometry></collision>
    <inertial><origin xyz="0.000763 -0.012023 -0.001739"/><mass value="0.01000"/><inertia ixx="5.9265e-07" ixy="0" ixz="0" iyy="5.9265e-07" iyz="0" izz="5.9265e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.003787 0.003612 -0.003356" rpy="3.081174 0.999502 -2.451669"/><geometry><cylinder radius="0.005961" length="0.012434"/></geometry></visual>
    <collision><origin xyz="0.003787 0.003612 -0.003356" rpy="3.081174 0.999502 -2.451669"/><geometry><cylinder radius="0.005961" length="0.012434"/></geometry></collision>
    <inertial><origin xyz="0.003787 0.003612 -0.003356"/><mass value="0.01000"/><inertia ixx="6.1844e-07" ixy="0" ixz="0" iyy="6.1844e-07" iyz="0" izz="6.1844e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.001919 0.001632 0.001659" rpy="-0.988118 0.011900 0.873907"/><geometry><sphere radius="0.006032"/></geometry></visual>
    <collision><origin xyz="-0.001919 0.001632 0.001659" rpy="-0.988118 0.011900 0.873907"/><geometry><sphere radius="0.006032"/></geometry></collision>
    <inertial><origin xyz="-0.001919 0.001632 0.001659"/><mass value="0.00400"/><inertia ixx="5.8217e-08" ixy="0" ixz="0" iyy="5.8217e-08" iyz="0" izz="5.8217e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.046183 -0.012970 -0.015324" rpy="1.988171 0.721653 1.581979"/><geometry><cylinder radius="0.007097" length="0.100716"/></geometry></visual>
    <collision><origin xyz="0.046183 -0.012970 -0.015324" rpy="1.988171 0.721653 1.581979"/><geometry><cylinder radius="0.007097" length="0.100716"/></geometry></collision>
    <inertial><origin xyz="0.046183 -0.012970 -0.015324"/><mass value="0.01000"/><inertia ixx="4.0575e-05" ixy="0" ixz="0" iyy="4.0575e-05" iyz="0" izz="4.0575e-05"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.075507 -0.036070 -0.054152" rpy="2.502593 -0.683056 -1.989753"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.025502 -0.026001 0.057840" rpy="-0.261267 0.000000 2.365891"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.58792" upper="0.18945" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.037316" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.65408" upper="-0.04835" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.65057" offset="-0.22160"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.034918" rpy="1.803834 0.660150 -0.605982"/>
    <axis xyz="-0.649253 -0.358887 0.670575"/>
    <limit lower="-0.71356" upper="-0.00899" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.77771" offset="-0.20633"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.010162 0.012736 -0.003023" rpy="-1.669758 -0.039200 2.238048"/>
    <axis xyz="0.146049 -0.734438 0.662774"/>
    <limit lower="-0.37470" upper="0.26172" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.69004" offset="0.08099"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.023972 -0.027418 0.057840" rpy="2.856038 0.470693 -0.213089"/>
    <axis xyz="0.531730 -0.693819 -0.485673"/>
    <limit lower="-1.11652" upper="0.36962" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.030475 0.019943 0.057840" rpy="-0.129491 0.000000 -0.991326"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.23667" upper="1.35414" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.061039" rpy="-1.714401 -0.062714 -0.770357"/>
    <axis xyz="0.716251 -0.055147 0.695660"/>
    <limit lower="-0.17161" upper="1.29422" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.85858" offset="0.08159"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.001526 -0.024046 -0.003477" rpy="2.756093 1.019801 -1.161701"/>
    <axis xyz="-0.417056 -0.344158 -0.841202"/>
    <limit lower="-0.23616" upper="1.43320" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.98652" offset="0.04731"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="0.007575 0.007224 -0.006711" rpy="-1.898035 0.212119 -1.954825"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.018247 0.031519 0.057840" rpy="-2.435966 -1.089017 2.113699"/>
    <axis xyz="-0.008395 0.750668 -0.660626"/>
    <limit lower="-0.16549" upper="1.36995" effort="2" velocity="4"/>
  </joint>
</robot>
