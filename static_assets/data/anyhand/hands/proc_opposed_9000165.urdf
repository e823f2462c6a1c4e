<?xml version="1.0"?>
<robot name="proc_opposed_9000165">
  <link name="palm">
    <visual><origin xyz="0.000509 0.008467 -0.016152" rpy="2.910467 -0.428662 2.025960"/><geometry><box size="0.080833 0.096978 0.036488"/></geometry></visual>
    <collision><origin xyz="0.000509 0.008467 -0.016152" rpy="2.910467 -0.428662 2.025960"/><geometry><box size="0.080833 0.096978 0.036488"/></geometry></collision>
    <inertial><origin xyz="0.000509 0.008467 -0.016152"/><mass value="0.30000"/><inertia ixx="2.8214e-04" ixy="0" ixz="0" iyy="2.8214e-04" iyz="0" izz="2.8214e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.005572 0.010943 0.003579" rpy="-1.080527 -0.934524 0.065422"/><geometry><box size="0.015822 0.015822 0.025582"/></geometry></visual>
    <collision><origin xyz="-0.005572 0.010943 0.003579" rpy="-1.080527 -0.934524 0.065422"/><geometry><box size="0.015822 0.015822 0.025582"/></geometry></collision>
    <inertial><origin xyz="-0.005572 0.010943 0.003579"/><mass value="0.01000"/><inertia ixx="6.5443e-07" ixy="0" ixz="0" iyy="6.5443e-07" iyz="0" izz="6.5443e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008776" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014556 0.014556 0.017553"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008776" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014556 0.014556 0.017553"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008776"/><mass value="0.01000"/><inertia ixx="3.0809e-07" ixy="0" ixz="0" iyy="3.0809e-07" iyz="0" izz="3.0809e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.004685 0.001248 0.002208" rpy="-0.851736 -0.890158 -1.907938"/><geometry><cylinder radius="0.006645" length="0.010655"/></geometry></visual>
    <collision><origin xyz="0.004685 0.001248 0.002208" rpy="-0.851736 -0.890158 -1.907938"/><geometry><cylinder radius="0.006645" length="0.010655"/></geometry></collision>
    <inertial><origin xyz="0.004685 0.001248 0.002208"/><mass value="0.01000"/><inertia ixx="4.5411e-07" ixy="0" ixz="0" iyy="4.5411e-07" iyz="0" izz="4.5411e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000889 0.000991 -0.002877" rpy="-2.708164 0.006483 -0.745144"/><geometry><box size="0.012025 0.012025 0.006340"/></geometry></visual>
    <collision><origin xyz="0.000889 0.000991 -0.002877" rpy="-2.708164 0.006483 -0.745144"/><geometry><box size="0.012025 0.012025 0.006340"/></geometry></collision>
    <inertial><origin xyz="0.000889 0.000991 -0.002877"/><mass value="0.01000"/><inertia ixx="1.4459e-07" ixy="0" ixz="0" iyy="1.4459e-07" iyz="0" izz="1.4459e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.016408 0.013470 -0.002210" rpy="-1.679530 0.303898 -0.916097"/><geometry><box size="0.015822 0.015822 0.042687"/></geometry></visual>
    <collision><origin xyz="0.016408 0.013470 -0.002210" rpy="-1.679530 0.303898 -0.916097"/><geometry><box size="0.015822 0.015822 0.042687"/></geometry></collision>
    <inertial><origin xyz="0.016408 0.013470 -0.002210"/><mass value="0.01000"/><inertia ixx="1.8222e-06" ixy="0" ixz="0" iyy="1.8222e-06" iyz="0" izz="1.8222e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.011670" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014556 0.014556 0.023340"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011670" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014556 0.014556 0.023340"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011670"/><mass value="0.01000"/><inertia ixx="5.4475e-07" ixy="0" ixz="0" iyy="5.4475e-07" iyz="0" izz="5.4475e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.438941 0.209885 -2.783936"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.036578 0.000000 -0.046399" rpy="-1.943504 -0.506655 -2.396390"/>
    <axis xyz="0.592930 0.038846 0.804316"/>
    <limit lower="-0.25346" upper="0.61686" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.011143 0.021887 0.007158" rpy="-1.080527 -0.934524 0.065422"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74307" upper="0.05570" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.017553" rpy="0.514287 -1.074600 2.023324"/>
    <axis xyz="0.208163 0.593863 -0.777171"/>
    <limit lower="-0.74980" upper="-0.02921" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.009370 0.002495 0.004416" rpy="-2.717124 -1.369333 2.592600"/>
    <axis xyz="0.734975 -0.678064 -0.006483"/>
    <limit lower="0.09005" upper="0.69005" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.036578 0.000000 -0.046399" rpy="-1.510945 0.903610 1.921948"/>
    <axis xyz="0.581018 -0.756883 -0.299242"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.032817 0.026939 -0.004420" rpy="-1.679530 0.303898 -0.916097"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.023340" rpy="0.966309 -0.823114 2.678955"/>
  </joint>
</robot>
