<?xml version="1.0"?>
<robot name="proc_circle_9000465">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.044698" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017953" length="0.089395"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.044698" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.017953" length="0.089395"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.044698"/><mass value="0.50000"/><inertia ixx="1.5983e-03" ixy="0" ixz="0" iyy="1.5983e-03" iyz="0" izz="1.5983e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.008518 0.006826 -0.003622" rpy="2.849618 1.235701 -2.774175"/><geometry><cylinder radius="0.062929" length="0.023002"/></geometry></visual>
    <collision><origin xyz="0.008518 0.006826 -0.003622" rpy="2.849618 1.235701 -2.774175"/><geometry><cylinder radius="0.062929" length="0.023002"/></geometry></collision>
    <inertial><origin xyz="0.008518 0.006826 -0.003622"/><mass value="0.30000"/><inertia ixx="4.7520e-04" ixy="0" ixz="0" iyy="4.7520e-04" iyz="0" izz="4.7520e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007550"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007550"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1400e-07" ixy="0" ixz="0" iyy="1.1400e-07" iyz="0" izz="1.1400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.001405 -0.022173 -0.003115" rpy="1.712002 0.163923 -0.040082"/><geometry><cylinder radius="0.007550" length="0.044870"/></geometry></visual>
    <collision><origin xyz="-0.001405 -0.022173 -0.003115" rpy="1.712002 0.163923 -0.040082"/><geometry><cylinder radius="0.007550" length="0.044870"/></geometry></collision>
    <inertial><origin xyz="-0.001405 -0.022173 -0.003115"/><mass value="0.01000"/><inertia ixx="8.0531e-06" ixy="0" ixz="0" iyy="8.0531e-06" iyz="0" izz="8.0531e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.016458" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006946" length="0.032916"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016458" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.006946" length="0.032916"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016458"/><mass value="0.01000"/><inertia ixx="4.3340e-06" ixy="0" ixz="0" iyy="4.3340e-06" iyz="0" izz="4.3340e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="2.068902 -0.096180 -1.069983"/><geometry><sphere radius="0.007550"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="2.068902 -0.096180 -1.069983"/><geometry><sphere radius="0.007550"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1400e-07" ixy="0" ixz="0" iyy="1.1400e-07" iyz="0" izz="1.1400e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.013455" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007550" length="0.026911"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013455" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007550" length="0.026911"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013455"/><mass value="0.01000"/><inertia ixx="2.8968e-06" ixy="0" ixz="0" iyy="2.8968e-06" iyz="0" izz="2.8968e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.006121 -0.006365 0.000951" rpy="1.437003 -0.639210 0.845967"/><geometry><box size="0.013892 0.013892 0.017763"/></geometry></visual>
    <collision><origin xyz="0.006121 -0.006365 0.000951" rpy="1.437003 -0.639210 0.845967"/><geometry><box size="0.013892 0.013892 0.017763"/></geometry></collision>
    <inertial><origin xyz="0.006121 -0.006365 0.000951"/><mass value="0.01000"/><inertia ixx="3.1553e-07" ixy="0" ixz="0" iyy="3.1553e-07" iyz="0" izz="3.1553e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005553" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006342" length="0.011106"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005553" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006342" length="0.011106"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005553"/><mass value="0.01000"/><inertia ixx="4.9334e-07" ixy="0" ixz="0" iyy="4.9334e-07" iyz="0" izz="4.9334e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.004464" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.011476 0.011476 0.008927"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004464" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.011476 0.011476 0.008927"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004464"/><mass value="0.01000"/><inertia ixx="1.3170e-07" ixy="0" ixz="0" iyy="1.3170e-07" iyz="0" izz="1.3170e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.634830 0.506404 1.146649"/><geometry><sphere radius="0.007550"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.634830 0.506404 1.146649"/><geometry><sphere radius="0.007550"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1400e-07" ixy="0" ixz="0" iyy="1.1400e-07" iyz="0" izz="1.1400e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.029883 0.004077 0.033423" rpy="-0.722743 0.142183 1.594516"/><geometry><cylinder radius="0.007550" length="0.090038"/></geometry></visual>
    <collision><origin xyz="-0.029883 0.004077 0.033423" rpy="-0.722743 0.142183 1.594516"/><geometry><cylinder radius="0.007550" length="0.090038"/></geometry></collision>
    <inertial><origin xyz="-0.029883 0.004077 0.033423"/><mass value="0.01000"/><inertia ixx="3.2427e-05" ixy="0" ixz="0" iyy="3.2427e-05" iyz="0" izz="3.2427e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-1.082932 0.834042 0.474381"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.248905 0.094802 -0.926807"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="0.044903 -0.020542 -0.032552" rpy="2.874989 -0.000000 1.141734"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.24944" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.710373 0.062662 0.156743"/>
    <axis xyz="0.985802 -0.039534 -0.163189"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.002810 -0.044346 -0.006230" rpy="1.712002 0.163923 -0.040082"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.032916" rpy="-0.922740 -0.413675 -2.613086"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.043362 -0.023621 -0.032552" rpy="0.656101 -0.762533 -0.223272"/>
    <axis xyz="0.748575 0.462043 0.475554"/>
    <limit lower="-0.21857" upper="0.21857" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.068902 -0.096180 -1.069983"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.37419" upper="0.94838" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.026911" rpy="-1.422507 -0.760331 -0.746103"/>
    <axis xyz="-0.532108 -0.600812 -0.596561"/>
    <limit lower="-0.72019" upper="-0.04408" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.012242 -0.012730 0.001902" rpy="1.437003 -0.639210 0.845967"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66429" upper="0.16050" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.011106" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87880" upper="0.07874" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.000773 0.049373 -0.032552" rpy="-1.927176 -1.013659 -2.335089"/>
    <axis xyz="-0.922295 0.382413 -0.055959"/>
    <limit lower="0.00000" upper="0.39139" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.574826 -0.776700 0.108063"/>
    <axis xyz="0.023478 -0.989630 0.141705"/>
    <limit lower="-1.66254" upper="0.29290" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.059765 0.008154 0.066846" rpy="-0.864136 -0.437085 -0.512239"/>
  </joint>
</robot>
