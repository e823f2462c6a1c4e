<?xml version="1.0"?>
<robot name="proc_circle_9000084">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.022279" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.060447" length="0.044557"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022279" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.060447" length="0.044557"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022279"/><mass value="0.30000"/><inertia ixx="4.3846e-04" ixy="0" ixz="0" iyy="4.3846e-04" iyz="0" izz="4.3846e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009344"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.009344"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7461e-07" ixy="0" ixz="0" iyy="1.7461e-07" iyz="0" izz="1.7461e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.051053 0.010645 -0.010489" rpy="2.236056 1.245666 -1.137062"/><geometry><box size="0.018687 0.018687 0.106391"/></geometry></visual>
    <collision><origin xyz="-0.051053 0.010645 -0.010489" rpy="2.236056 1.245666 -1.137062"/><geometry><box size="0.018687 0.018687 0.106391"/></geometry></collision>
    <inertial><origin xyz="-0.051053 0.010645 -0.010489"/><mass value="0.01000"/><inertia ixx="1.1319e-05" ixy="0" ixz="0" iyy="1.1319e-05" iyz="0" izz="1.1319e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 -0.000000 0.003971" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007942"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.003971" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007942"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.003971"/><mass value="0.00400"/><inertia ixx="1.0092e-07" ixy="0" ixz="0" iyy="1.0092e-07" iyz="0" izz="1.0092e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.875202 0.244690 -1.448662"/><geometry><sphere radius="0.009344"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.875202 0.244690 -1.448662"/><geometry><sphere radius="0.009344"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7461e-07" ixy="0" ixz="0" iyy="1.7461e-07" iyz="0" izz="1.7461e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.049121" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018687 0.018687 0.098242"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.049121" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018687 0.018687 0.098242"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.049121"/><mass value="0.01000"/><inertia ixx="9.6514e-06" ixy="0" ixz="0" iyy="9.6514e-06" iyz="0" izz="9.6514e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.530388 -0.005233 2.826905"/><geometry><sphere radius="0.009344"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.530388 -0.005233 2.826905"/><geometry><sphere radius="0.009344"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7461e-07" ixy="0" ixz="0" iyy="1.7461e-07" iyz="0" izz="1.7461e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.019867" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009344" length="0.039735"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019867" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.009344" length="0.039735"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019867"/><mass value="0.01000"/><inertia ixx="6.3155e-06" ixy="0" ixz="0" iyy="6.3155e-06" iyz="0" izz="6.3155e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013321" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008596" length="0.026643"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013321" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008596" length="0.026643"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013321"/><mass value="0.01000"/><inertia ixx="2.8393e-06" ixy="0" ixz="0" iyy="2.8393e-06" iyz="0" izz="2.8393e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011021" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015697 0.015697 0.022042"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011021" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015697 0.015697 0.022042"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011021"/><mass value="0.01000"/><inertia ixx="4.8584e-07" ixy="0" ixz="0" iyy="4.8584e-07" iyz="0" izz="4.8584e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.006431 0.000276 -0.002061" rpy="-1.978652 -0.694025 1.797533"/><geometry><sphere radius="0.007101"/></geometry></visual>
    <collision><origin xyz="-0.006431 0.000276 -0.002061" rpy="-1.978652 -0.694025 1.797533"/><geometry><sphere radius="0.007101"/></geometry></collision>
    <inertial><origin xyz="-0.006431 0.000276 -0.002061"/><mass value="0.01000"/><inertia ixx="2.0171e-07" ixy="0" ixz="0" iyy="2.0171e-07" iyz="0" izz="2.0171e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.039483 -0.021804 0.055901" rpy="-0.257484 0.000000 2.075346"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.35872" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="2.348783 1.286027 -1.072591"/>
    <axis xyz="-0.134245 0.289853 0.947609"/>
    <limit lower="-1.23282" upper="0.33952" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="-0.102107 0.021291 -0.020978" rpy="2.236056 1.245666 -1.137062"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.039993 -0.020854 0.055901" rpy="-0.122636 -0.803804 -0.651826"/>
    <axis xyz="-0.780868 0.060565 -0.621753"/>
    <limit lower="0.00000" upper="0.25667" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.875202 0.244690 -1.448662"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.43062" upper="1.20517" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.098242" rpy="2.892932 -1.479925 -2.088929"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.013275 0.043106 0.055901" rpy="0.675342 -0.204873 3.083471"/>
    <axis xyz="0.160868 0.479629 0.862599"/>
    <limit lower="-0.48539" upper="0.48539" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="0.530388 -0.005233 2.826905"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.33838" upper="0.89208" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.039735" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.59935" upper="0.16465" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.026643" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.14776" upper="0.60702" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 0.000000 0.022042" rpy="3.008394 1.258112 2.167280"/>
    <axis xyz="0.172798 -0.749003 -0.639636"/>
    <limit lower="-0.68133" upper="-0.11489" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-0.61797" offset="-0.25620"/>
  </joint>
</robot>
