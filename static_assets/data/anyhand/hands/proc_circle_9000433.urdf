<?xml version="1.0"?>
<robot name="proc_circle_9000433">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.057681" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015443" length="0.115361"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.057681" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.015443" length="0.115361"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.057681"/><mass value="0.50000"/><inertia ixx="2.6616e-03" ixy="0" ixz="0" iyy="2.6616e-03" iyz="0" izz="2.6616e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.010432" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.059870" length="0.020863"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010432" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.059870" length="0.020863"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010432"/><mass value="0.30000"/><inertia ixx="4.3013e-04" ixy="0" ixz="0" iyy="4.3013e-04" iyz="0" izz="4.3013e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.052822" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008796" length="0.105643"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.052822" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008796" length="0.105643"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.052822"/><mass value="0.01000"/><inertia ixx="4.4642e-05" ixy="0" ixz="0" iyy="4.4642e-05" iyz="0" izz="4.4642e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.003170 0.005945 -0.015171" rpy="3.052566 -0.408863 2.281547"/><geometry><cylinder radius="0.008796" length="0.033199"/></geometry></visual>
    <collision><origin xyz="-0.003170 0.005945 -0.015171" rpy="3.052566 -0.408863 2.281547"/><geometry><cylinder radius="0.008796" length="0.033199"/></geometry></collision>
    <inertial><origin xyz="-0.003170 0.005945 -0.015171"/><mass value="0.01000"/><inertia ixx="4.4087e-06" ixy="0" ixz="0" iyy="4.4087e-06" iyz="0" izz="4.4087e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000030 0.003529 -0.009600" rpy="2.829952 -0.167061 2.673518"/><geometry><cylinder radius="0.008092" length="0.020456"/></geometry></visual>
    <collision><origin xyz="-0.000030 0.003529 -0.009600" rpy="2.829952 -0.167061 2.673518"/><geometry><cylinder radius="0.008092" length="0.020456"/></geometry></collision>
    <inertial><origin xyz="-0.000030 0.003529 -0.009600"/><mass value="0.01000"/><inertia ixx="1.6738e-06" ixy="0" ixz="0" iyy="1.6738e-06" iyz="0" izz="1.6738e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008517" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014777 0.014777 0.017035"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008517" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014777 0.014777 0.017035"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008517"/><mass value="0.01000"/><inertia ixx="2.9018e-07" ixy="0" ixz="0" iyy="2.9018e-07" iyz="0" izz="2.9018e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 0.000000 0.006274" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013370 0.013370 0.012547"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006274" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013370 0.013370 0.012547"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006274"/><mass value="0.01000"/><inertia ixx="1.7875e-07" ixy="0" ixz="0" iyy="1.7875e-07" iyz="0" izz="1.7875e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.050410" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008796" length="0.100820"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.050410" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008796" length="0.100820"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.050410"/><mass value="0.01000"/><inertia ixx="4.0659e-05" ixy="0" ixz="0" iyy="4.0659e-05" iyz="0" izz="4.0659e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.003807 0.010242 -0.016335" rpy="-2.862993 0.526612 -1.409297"/><geometry><box size="0.017592 0.017592 0.039306"/></geometry></visual>
    <collision><origin xyz="0.003807 0.010242 -0.016335" rpy="-2.862993 0.526612 -1.409297"/><geometry><box size="0.017592 0.017592 0.039306"/></geometry></collision>
    <inertial><origin xyz="0.003807 0.010242 -0.016335"/><mass value="0.01000"/><inertia ixx="1.5450e-06" ixy="0" ixz="0" iyy="1.5450e-06" iyz="0" izz="1.5450e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.014080" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008092" length="0.028159"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014080" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008092" length="0.028159"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014080"/><mass value="0.01000"/><inertia ixx="3.1718e-06" ixy="0" ixz="0" iyy="3.1718e-06" iyz="0" izz="3.1718e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.008280" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007389" length="0.016561"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008280" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007389" length="0.016561"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008280"/><mass value="0.01000"/><inertia ixx="1.0970e-06" ixy="0" ixz="0" iyy="1.0970e-06" iyz="0" izz="1.0970e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 -0.000000 0.004258" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006685"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004258" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006685"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004258"/><mass value="0.01000"/><inertia ixx="1.7875e-07" ixy="0" ixz="0" iyy="1.7875e-07" iyz="0" izz="1.7875e-07"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003738" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007477"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003738" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007477"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003738"/><mass value="0.00400"/><inertia ixx="8.9439e-08" ixy="0" ixz="0" iyy="8.9439e-08" iyz="0" izz="8.9439e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.042248 0.015708 0.031659" rpy="-0.280642 -0.000000 1.214838"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.45827" upper="1.01543" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.105643" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.022756 -0.038908 0.031659" rpy="2.835060 0.275450 -1.428634"/>
    <axis xyz="-0.598627 0.695404 0.397566"/>
    <limit lower="-0.16174" upper="0.74394" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.006340 0.011889 -0.030342" rpy="-0.074771 0.313569 -0.339867"/>
    <axis xyz="-0.880014 0.444888 0.166285"/>
    <limit lower="-0.15213" upper="0.65727" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000060 0.007058 -0.019199" rpy="2.829952 -0.167061 2.673518"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00836" upper="0.85541" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 0.000000 0.017035" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18851" upper="0.58546" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.012547" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.040281 -0.020226 0.031659" rpy="-0.087184 -0.000000 -2.036128"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18341" upper="1.69978" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.100820" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.010072 0.043934 0.031659" rpy="2.540158 -0.457186 -1.640611"/>
    <axis xyz="-0.139013 0.853265 0.502607"/>
    <limit lower="-0.78403" upper="0.38521" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.007615 0.020485 -0.032671" rpy="-2.862993 0.526612 -1.409297"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12002" upper="0.84682" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 -0.000000 0.028159" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.86541" upper="-0.05190" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 -0.000000 0.016561" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.84519" upper="0.19985" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.008516" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
</robot>
