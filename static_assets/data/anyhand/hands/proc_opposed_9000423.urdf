<?xml version="1.0"?>
<robot name="proc_opposed_9000423">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.012848" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.054169 0.080841 0.025695"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012848" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.054169 0.080841 0.025695"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012848"/><mass value="0.30000"/><inertia ixx="1.9606e-04" ixy="0" ixz="0" iyy="1.9606e-04" iyz="0" izz="1.9606e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.020028 -0.002248 0.018692" rpy="0.807422 -0.181380 -1.288071"/><geometry><cylinder radius="0.010264" length="0.054974"/></geometry></visual>
    <collision><origin xyz="-0.020028 -0.002248 0.018692" rpy="0.807422 -0.181380 -1.288071"/><geometry><cylinder radius="0.010264" length="0.054974"/></geometry></collision>
    <inertial><origin xyz="-0.020028 -0.002248 0.018692"/><mass value="0.01000"/><inertia ixx="1.2089e-05" ixy="0" ixz="0" iyy="1.2089e-05" iyz="0" izz="1.2089e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.007614" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009443" length="0.015229"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007614" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009443" length="0.015229"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007614"/><mass value="0.01000"/><inertia ixx="9.2766e-07" ixy="0" ixz="0" iyy="9.2766e-07" iyz="0" izz="9.2766e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.001511 -0.002817 -0.000472" rpy="1.969661 1.185487 0.864799"/><geometry><sphere radius="0.008622"/></geometry></visual>
    <collision><origin xyz="0.001511 -0.002817 -0.000472" rpy="1.969661 1.185487 0.864799"/><geometry><sphere radius="0.008622"/></geometry></collision>
    <inertial><origin xyz="0.001511 -0.002817 -0.000472"/><mass value="0.01000"/><inertia ixx="2.9736e-07" ixy="0" ixz="0" iyy="2.9736e-07" iyz="0" izz="2.9736e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.032361" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010264" length="0.064723"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032361" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010264" length="0.064723"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032361"/><mass value="0.01000"/><inertia ixx="1.6756e-05" ixy="0" ixz="0" iyy="1.6756e-05" iyz="0" izz="1.6756e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.004018" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009443"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004018" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009443"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004018"/><mass value="0.01000"/><inertia ixx="3.5669e-07" ixy="0" ixz="0" iyy="3.5669e-07" iyz="0" izz="3.5669e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.013050" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010264" length="0.026099"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013050" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010264" length="0.026099"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013050"/><mass value="0.01000"/><inertia ixx="2.7247e-06" ixy="0" ixz="0" iyy="2.7247e-06" iyz="0" izz="2.7247e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.005105 -0.005464 -0.001207" rpy="-1.731393 0.083697 2.376659"/><geometry><box size="0.018886 0.018886 0.015149"/></geometry></visual>
    <collision><origin xyz="-0.005105 -0.005464 -0.001207" rpy="-1.731393 0.083697 2.376659"/><geometry><box size="0.018886 0.018886 0.015149"/></geometry></collision>
    <inertial><origin xyz="-0.005105 -0.005464 -0.001207"/><mass value="0.01000"/><inertia ixx="3.5669e-07" ixy="0" ixz="0" iyy="3.5669e-07" iyz="0" izz="3.5669e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.005005 0.005019 0.000600" rpy="1.486328 0.025547 -2.359679"/><geometry><box size="0.017244 0.017244 0.014227"/></geometry></visual>
    <collision><origin xyz="-0.005005 0.005019 0.000600" rpy="1.486328 0.025547 -2.359679"/><geometry><box size="0.017244 0.017244 0.014227"/></geometry></collision>
    <inertial><origin xyz="-0.005005 0.005019 0.000600"/><mass value="0.01000"/><inertia ixx="2.9736e-07" ixy="0" ixz="0" iyy="2.9736e-07" iyz="0" izz="2.9736e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000675 -0.001224 0.004391" rpy="0.264873 0.159354 -0.025148"/><geometry><sphere radius="0.007801"/></geometry></visual>
    <collision><origin xyz="0.000675 -0.001224 0.004391" rpy="0.264873 0.159354 -0.025148"/><geometry><sphere radius="0.007801"/></geometry></collision>
    <inertial><origin xyz="0.000675 -0.001224 0.004391"/><mass value="0.01000"/><inertia ixx="2.4341e-07" ixy="0" ixz="0" iyy="2.4341e-07" iyz="0" izz="2.4341e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.032728" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020529 0.020529 0.065456"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032728" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020529 0.020529 0.065456"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032728"/><mass value="0.01000"/><inertia ixx="4.2845e-06" ixy="0" ixz="0" iyy="4.2845e-06" iyz="0" izz="4.2845e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.015235 -0.004796 0.000403" rpy="0.740517 -1.536633 2.095797"/><geometry><sphere radius="0.015977"/></geometry></visual>
    <collision><origin xyz="0.015235 -0.004796 0.000403" rpy="0.740517 -1.536633 2.095797"/><geometry><sphere radius="0.015977"/></geometry></collision>
    <inertial><origin xyz="0.015235 -0.004796 0.000403"/><mass value="0.01000"/><inertia ixx="1.0211e-06" ixy="0" ixz="0" iyy="1.0211e-06" iyz="0" izz="1.0211e-06"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.012820 0.026156 0.037960" rpy="-0.130337 0.832619 1.150799"/>
    <axis xyz="-0.274397 0.944546 -0.180387"/>
    <limit lower="-0.85862" upper="0.35632" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.040055 -0.004497 0.037384" rpy="0.807422 -0.181380 -1.288071"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00357" upper="1.08492" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.81361" offset="0.33633"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.015229" rpy="-1.736703 -0.486723 1.291286"/>
    <axis xyz="0.243846 0.286006 -0.926682"/>
    <limit lower="-0.34029" upper="1.12365" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.12264" offset="0.10973"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.003023 -0.005634 -0.000943" rpy="1.969661 1.185487 0.864799"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.012820 0.026156 0.037960" rpy="-0.158841 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85862" upper="0.35632" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.064723" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17299" upper="1.12982" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.012820 -0.026156 0.037960" rpy="-0.012844 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.35632" upper="0.85862" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.026099" rpy="-1.788191 0.739521 2.909032"/>
    <axis xyz="0.718903 -0.690065 0.083600"/>
    <limit lower="-0.60553" upper="0.05778" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.010210 -0.010929 -0.002414" rpy="3.118396 -0.131089 0.020720"/>
    <axis xyz="0.709335 0.704409 0.025544"/>
    <limit lower="-0.59803" upper="0.00197" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.010011 0.010037 0.001200" rpy="1.221368 -0.052709 -2.500784"/>
    <axis xyz="0.987018 -0.024827 -0.158680"/>
    <limit lower="-0.14921" upper="0.75012" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.001350 -0.002448 0.008783" rpy="0.264873 0.159354 -0.025148"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.012820 -0.026156 0.037960" rpy="-0.125917 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85862" upper="0.35632" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.065456" rpy="-1.487005 -1.264800 -1.627658"/>
    <axis xyz="-0.017120 0.029557 0.999416"/>
    <limit lower="0.06405" upper="1.34166" effort="2" velocity="4"/>
  </joint>
</robot>
