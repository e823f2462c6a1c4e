<?xml version="1.0"?>
<robot name="proc_row_9000123">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.035287" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.038084" length="0.070574"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035287" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.038084" length="0.070574"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035287"/><mass value="0.30000"/><inertia ixx="5.9768e-04" ixy="0" ixz="0" iyy="5.9768e-04" iyz="0" izz="5.9768e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.024393" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008986" length="0.048786"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024393" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008986" length="0.048786"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024393"/><mass value="0.01000"/><inertia ixx="9.5202e-06" ixy="0" ixz="0" iyy="9.5202e-06" iyz="0" izz="9.5202e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.002734 -0.004460 -0.007496" rpy="-2.544147 0.127924 -2.777095"/><geometry><cylinder radius="0.008267" length="0.018282"/></geometry></visual>
    <collision><origin xyz="0.002734 -0.004460 -0.007496" rpy="-2.544147 0.127924 -2.777095"/><geometry><cylinder radius="0.008267" length="0.018282"/></geometry></collision>
    <inertial><origin xyz="0.002734 -0.004460 -0.007496"/><mass value="0.01000"/><inertia ixx="1.3369e-06" ixy="0" ixz="0" iyy="1.3369e-06" iyz="0" izz="1.3369e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.005094 0.023365 0.000462" rpy="-1.550707 -0.276932 0.209168"/><geometry><cylinder radius="0.008169" length="0.047837"/></geometry></visual>
    <collision><origin xyz="-0.005094 0.023365 0.000462" rpy="-1.550707 -0.276932 0.209168"/><geometry><cylinder radius="0.008169" length="0.047837"/></geometry></collision>
    <inertial><origin xyz="-0.005094 0.023365 0.000462"/><mass value="0.01000"/><inertia ixx="9.1535e-06" ixy="0" ixz="0" iyy="9.1535e-06" iyz="0" izz="9.1535e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.021985" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015032 0.015032 0.043969"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021985" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015032 0.015032 0.043969"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021985"/><mass value="0.01000"/><inertia ixx="1.9333e-06" ixy="0" ixz="0" iyy="1.9333e-06" iyz="0" izz="1.9333e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.011621 0.013382 -0.004817" rpy="-1.976379 -0.843636 1.025519"/><geometry><box size="0.016339 0.016339 0.036733"/></geometry></visual>
    <collision><origin xyz="-0.011621 0.013382 -0.004817" rpy="-1.976379 -0.843636 1.025519"/><geometry><box size="0.016339 0.016339 0.036733"/></geometry></collision>
    <inertial><origin xyz="-0.011621 0.013382 -0.004817"/><mass value="0.01000"/><inertia ixx="1.3493e-06" ixy="0" ixz="0" iyy="1.3493e-06" iyz="0" izz="1.3493e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.007587 0.011700 -0.010955" rpy="2.551496 0.732473 -1.781653"/><geometry><cylinder radius="0.007516" length="0.035466"/></geometry></visual>
    <collision><origin xyz="-0.007587 0.011700 -0.010955" rpy="2.551496 0.732473 -1.781653"/><geometry><cylinder radius="0.007516" length="0.035466"/></geometry></collision>
    <inertial><origin xyz="-0.007587 0.011700 -0.010955"/><mass value="0.01000"/><inertia ixx="5.0313e-06" ixy="0" ixz="0" iyy="5.0313e-06" iyz="0" izz="5.0313e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.031065 -0.032654 0.008138" rpy="1.390437 -0.137295 -0.735516"/><geometry><box size="0.016339 0.016339 0.091598"/></geometry></visual>
    <collision><origin xyz="-0.031065 -0.032654 0.008138" rpy="1.390437 -0.137295 -0.735516"/><geometry><box size="0.016339 0.016339 0.091598"/></geometry></collision>
    <inertial><origin xyz="-0.031065 -0.032654 0.008138"/><mass value="0.01000"/><inertia ixx="8.3903e-06" ixy="0" ixz="0" iyy="8.3903e-06" iyz="0" izz="8.3903e-06"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.033410 -0.055877 0.014408" rpy="-1.570796 -0.000000 2.319461"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05776" upper="-0.08664" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.048786" rpy="-2.604800 -0.303727 -2.900669"/>
    <axis xyz="-0.926669 -0.353567 -0.127575"/>
    <limit lower="0.08811" upper="0.80840" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.63873" offset="0.08277"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.005468 -0.008921 -0.014991" rpy="-2.544147 0.127924 -2.777095"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.018140 -0.000048 0.080743" rpy="1.572507 0.288277 0.278123"/>
    <axis xyz="-0.940933 -0.199735 -0.273406"/>
    <limit lower="-1.07777" upper="-0.04504" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.010188 0.046730 0.000924" rpy="-1.550707 -0.276932 0.209168"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.12991" upper="0.09889" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.043969" rpy="-2.070959 0.088699 -0.051917"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.005595 0.080743" rpy="1.934339 0.691904 1.120793"/>
    <axis xyz="-0.344777 -0.568351 -0.747065"/>
    <limit lower="-1.07022" upper="0.11257" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.023243 0.026763 -0.009634" rpy="-2.347857 -0.570208 -2.066372"/>
    <axis xyz="0.155617 0.727055 0.668710"/>
    <limit lower="-1.44796" upper="-0.08173" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.015173 0.023400 -0.021910" rpy="2.551496 0.732473 -1.781653"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.018140 -0.002838 0.080743" rpy="-1.325245 0.778568 0.028833"/>
    <axis xyz="0.734507 -0.664656 0.136864"/>
    <limit lower="-0.16639" upper="1.03364" effort="2" velocity="4"/>
  </joint>
</robot>
