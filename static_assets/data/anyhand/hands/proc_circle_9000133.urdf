<?xml version="1.0"?>
<robot name="proc_circle_9000133">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.051310" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024311" length="0.102620"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.051310" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.024311" length="0.102620"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.051310"/><mass value="0.50000"/><inertia ixx="2.1062e-03" ixy="0" ixz="0" iyy="2.1062e-03" iyz="0" izz="2.1062e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.016076" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.050578" length="0.032153"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016076" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.050578" length="0.032153"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016076"/><mass value="0.30000"/><inertia ixx="3.0697e-04" ixy="0" ixz="0" iyy="3.0697e-04" iyz="0" izz="3.0697e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.012917" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009503" length="0.025834"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012917" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009503" length="0.025834"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012917"/><mass value="0.01000"/><inertia ixx="2.6696e-06" ixy="0" ixz="0" iyy="2.6696e-06" iyz="0" izz="2.6696e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.010749 0.003825 -0.004436" rpy="-1.941724 -0.021854 1.237399"/><geometry><cylinder radius="0.008743" length="0.024482"/></geometry></visual>
    <collision><origin xyz="-0.010749 0.003825 -0.004436" rpy="-1.941724 -0.021854 1.237399"/><geometry><cylinder radius="0.008743" length="0.024482"/></geometry></collision>
    <inertial><origin xyz="-0.010749 0.003825 -0.004436"/><mass value="0.01000"/><inertia ixx="2.3975e-06" ixy="0" ixz="0" iyy="2.3975e-06" iyz="0" izz="2.3975e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.010312" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.015965 0.015965 0.020624"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010312" rpy="-0.000000 -0.000000 -0.000000"/><geometry><box size="0.015965 0.015965 0.020624"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010312"/><mass value="0.01000"/><inertia ixx="4.2535e-07" ixy="0" ixz="0" iyy="4.2535e-07" iyz="0" izz="4.2535e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.003679 0.000895 -0.001777" rpy="2.009779 0.017758 -1.801133"/><geometry><cylinder radius="0.007222" length="0.008365"/></geometry></visual>
    <collision><origin xyz="-0.003679 0.000895 -0.001777" rpy="2.009779 0.017758 -1.801133"/><geometry><cylinder radius="0.007222" length="0.008365"/></geometry></collision>
    <inertial><origin xyz="-0.003679 0.000895 -0.001777"/><mass value="0.01000"/><inertia ixx="2.7988e-07" ixy="0" ixz="0" iyy="2.7988e-07" iyz="0" izz="2.7988e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.012502" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009503" length="0.025004"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012502" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009503" length="0.025004"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012502"/><mass value="0.01000"/><inertia ixx="2.5008e-06" ixy="0" ixz="0" iyy="2.5008e-06" iyz="0" izz="2.5008e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.003522 0.010412 0.001880" rpy="1.292375 0.910435 2.593343"/><geometry><cylinder radius="0.008743" length="0.022302"/></geometry></visual>
    <collision><origin xyz="0.003522 0.010412 0.001880" rpy="1.292375 0.910435 2.593343"/><geometry><cylinder radius="0.008743" length="0.022302"/></geometry></collision>
    <inertial><origin xyz="0.003522 0.010412 0.001880"/><mass value="0.01000"/><inertia ixx="1.9895e-06" ixy="0" ixz="0" iyy="1.9895e-06" iyz="0" izz="1.9895e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.008427 -0.005514 -0.000084" rpy="1.632981 1.435392 -0.929779"/><geometry><box size="0.015965 0.015965 0.020141"/></geometry></visual>
    <collision><origin xyz="-0.008427 -0.005514 -0.000084" rpy="1.632981 1.435392 -0.929779"/><geometry><box size="0.015965 0.015965 0.020141"/></geometry></collision>
    <inertial><origin xyz="-0.008427 -0.005514 -0.000084"/><mass value="0.01000"/><inertia ixx="4.0567e-07" ixy="0" ixz="0" iyy="4.0567e-07" iyz="0" izz="4.0567e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.001662" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014445 0.014445 0.003325"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.001662" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014445 0.014445 0.003325"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.001662"/><mass value="0.01000"/><inertia ixx="2.0865e-07" ixy="0" ixz="0" iyy="2.0865e-07" iyz="0" izz="2.0865e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.034654" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009503" length="0.069307"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.034654" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009503" length="0.069307"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.034654"/><mass value="0.01000"/><inertia ixx="1.9214e-05" ixy="0" ixz="0" iyy="1.9214e-05" iyz="0" izz="1.9214e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012173" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008743" length="0.024347"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012173" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008743" length="0.024347"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012173"/><mass value="0.01000"/><inertia ixx="2.3710e-06" ixy="0" ixz="0" iyy="2.3710e-06" iyz="0" izz="2.3710e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.493384 0.788347 -1.768042"/>
    <axis xyz="-0.138162 0.797836 -0.586830"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-2.613951 0.372719 -0.199440"/>
    <axis xyz="-0.349254 0.893144 0.283399"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.001870 0.000626 0.000332" rpy="-1.396729 0.287337 -1.198039"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.017645 -0.030313 0.043656" rpy="-0.129734 -0.000000 2.614451"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.28233" upper="0.87748" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.025834" rpy="2.430015 1.071835 0.817926"/>
    <axis xyz="0.327177 0.944710 0.021852"/>
    <limit lower="-0.01729" upper="0.91732" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.021497 0.007650 -0.008872" rpy="-1.941724 -0.021854 1.237399"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78698" upper="0.04906" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 -0.000000 0.020624" rpy="2.675069 1.074927 -2.071179"/>
    <axis xyz="0.228269 0.973436 0.017757"/>
    <limit lower="-0.78744" upper="0.08984" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.033953 -0.008801 0.043656" rpy="-0.253113 -0.000000 -1.824437"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.63988" upper="0.15108" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.025004" rpy="1.392164 -0.321381 -2.155258"/>
    <axis xyz="-0.523501 0.319702 -0.789771"/>
    <limit lower="-0.13137" upper="0.54872" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.007045 0.020823 0.003760" rpy="-0.523059 -0.114846 -2.403879"/>
    <axis xyz="0.080726 -0.108194 -0.990847"/>
    <limit lower="0.07293" upper="0.67293" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.016853 -0.011027 -0.000169" rpy="1.632981 1.435392 -0.929779"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.62511" upper="0.14648" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.003325" rpy="0.134506 1.094827 -1.540372"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.018484 0.029809 0.043656" rpy="-0.074601 -0.000000 0.555045"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.16714" upper="1.20460" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.069307" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.21111" upper="0.00644" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.024347" rpy="-2.555651 0.031729 2.035980"/>
  </joint>
</robot>
