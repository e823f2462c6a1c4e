<?xml version="1.0"?>
<robot name="proc_circle_9000119">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.027988" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.040444" length="0.055976"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027988" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.040444" length="0.055976"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027988"/><mass value="0.30000"/><inertia ixx="3.7599e-04" ixy="0" ixz="0" iyy="3.7599e-04" iyz="0" izz="3.7599e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.004296 0.003423 -0.004339" rpy="-2.668669 -0.800571 0.053460"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.004296 0.003423 -0.004339" rpy="-2.668669 -0.800571 0.053460"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.004296 0.003423 -0.004339"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008022"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008022"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2872e-07" ixy="0" ixz="0" iyy="1.2872e-07" iyz="0" izz="1.2872e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.005875 0.013214 0.004841" rpy="-1.237590 -0.243355 0.335124"/><geometry><box size="0.016045 0.016045 0.030501"/></geometry></visual>
    <collision><origin xyz="-0.005875 0.013214 0.004841" rpy="-1.237590 -0.243355 0.335124"/><geometry><box size="0.016045 0.016045 0.030501"/></geometry></collision>
    <inertial><origin xyz="-0.005875 0.013214 0.004841"/><mass value="0.01000"/><inertia ixx="9.3028e-07" ixy="0" ixz="0" iyy="9.3028e-07" iyz="0" izz="9.3028e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.008529" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007381" length="0.017058"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008529" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007381" length="0.017058"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008529"/><mass value="0.01000"/><inertia ixx="1.1639e-06" ixy="0" ixz="0" iyy="1.1639e-06" iyz="0" izz="1.1639e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008433" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013478 0.013478 0.016866"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008433" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013478 0.013478 0.016866"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008433"/><mass value="0.01000"/><inertia ixx="2.8446e-07" ixy="0" ixz="0" iyy="2.8446e-07" iyz="0" izz="2.8446e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.674920 -1.479913 -2.495497"/><geometry><sphere radius="0.008022"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.674920 -1.479913 -2.495497"/><geometry><sphere radius="0.008022"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2872e-07" ixy="0" ixz="0" iyy="1.2872e-07" iyz="0" izz="1.2872e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.028512" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016045 0.016045 0.057024"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.028512" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016045 0.016045 0.057024"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.028512"/><mass value="0.01000"/><inertia ixx="3.2518e-06" ixy="0" ixz="0" iyy="3.2518e-06" iyz="0" izz="3.2518e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.005839 0.003265 0.008084" rpy="-0.394971 0.583241 1.983707"/><geometry><cylinder radius="0.007381" length="0.020986"/></geometry></visual>
    <collision><origin xyz="-0.005839 0.003265 0.008084" rpy="-0.394971 0.583241 1.983707"/><geometry><cylinder radius="0.007381" length="0.020986"/></geometry></collision>
    <inertial><origin xyz="-0.005839 0.003265 0.008084"/><mass value="0.01000"/><inertia ixx="1.7617e-06" ixy="0" ixz="0" iyy="1.7617e-06" iyz="0" izz="1.7617e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.009370" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.013478 0.013478 0.018739"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.009370" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.013478 0.013478 0.018739"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.009370"/><mass value="0.01000"/><inertia ixx="3.5116e-07" ixy="0" ixz="0" iyy="3.5116e-07" iyz="0" izz="3.5116e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.002622" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.012194 0.012194 0.005245"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.002622" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.012194 0.012194 0.005245"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.002622"/><mass value="0.01000"/><inertia ixx="1.4869e-07" ixy="0" ixz="0" iyy="1.4869e-07" iyz="0" izz="1.4869e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008022"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008022"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2872e-07" ixy="0" ixz="0" iyy="1.2872e-07" iyz="0" izz="1.2872e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.043185" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008022" length="0.086371"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.043185" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008022" length="0.086371"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.043185"/><mass value="0.01000"/><inertia ixx="2.9839e-05" ixy="0" ixz="0" iyy="2.9839e-05" iyz="0" izz="2.9839e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.010392" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010392"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010392" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010392"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010392"/><mass value="0.01000"/><inertia ixx="4.3196e-07" ixy="0" ixz="0" iyy="4.3196e-07" iyz="0" izz="4.3196e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.003409" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006819"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003409" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006819"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003409"/><mass value="0.00400"/><inertia ixx="7.4398e-08" ixy="0" ixz="0" iyy="7.4398e-08" iyz="0" izz="7.4398e-08"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008022"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008022"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2872e-07" ixy="0" ixz="0" iyy="1.2872e-07" iyz="0" izz="1.2872e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.005792 0.003254 0.012414" rpy="0.417583 0.267059 1.546094"/><geometry><box size="0.016045 0.016045 0.028160"/></geometry></visual>
    <collision><origin xyz="0.005792 0.003254 0.012414" rpy="0.417583 0.267059 1.546094"/><geometry><box size="0.016045 0.016045 0.028160"/></geometry></collision>
    <inertial><origin xyz="0.005792 0.003254 0.012414"/><mass value="0.01000"/><inertia ixx="7.9296e-07" ixy="0" ixz="0" iyy="7.9296e-07" iyz="0" izz="7.9296e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.010095 -0.005354 -0.004893" rpy="-2.063200 0.587033 -2.347244"/><geometry><cylinder radius="0.007381" length="0.024861"/></geometry></visual>
    <collision><origin xyz="0.010095 -0.005354 -0.004893" rpy="-2.063200 0.587033 -2.347244"/><geometry><cylinder radius="0.007381" length="0.024861"/></geometry></collision>
    <inertial><origin xyz="0.010095 -0.005354 -0.004893"/><mass value="0.01000"/><inertia ixx="2.4723e-06" ixy="0" ixz="0" iyy="2.4723e-06" iyz="0" izz="2.4723e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.002710 0.002028 0.010930" rpy="0.239631 -0.182734 -1.573774"/><geometry><box size="0.013478 0.013478 0.022883"/></geometry></visual>
    <collision><origin xyz="-0.002710 0.002028 0.010930" rpy="0.239631 -0.182734 -1.573774"/><geometry><box size="0.013478 0.013478 0.022883"/></geometry></collision>
    <inertial><origin xyz="-0.002710 0.002028 0.010930"/><mass value="0.01000"/><inertia ixx="5.2364e-07" ixy="0" ixz="0" iyy="5.2364e-07" iyz="0" izz="5.2364e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.004936" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012194 0.012194 0.009872"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.004936" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012194 0.012194 0.009872"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.004936"/><mass value="0.01000"/><inertia ixx="1.4869e-07" ixy="0" ixz="0" iyy="1.4869e-07" iyz="0" izz="1.4869e-07"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.667903 0.660766 -2.064336"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.055827 -0.010819 0.042663" rpy="0.065977 -0.897701 0.536772"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.44972" upper="0.44972" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.219638 0.395451 0.116721"/>
    <axis xyz="0.916544 0.319196 0.240960"/>
    <limit lower="-0.27666" upper="1.30862" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.011750 0.026429 0.009682" rpy="-1.237590 -0.243355 0.335124"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07958" upper="0.86667" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.017058" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17738" upper="0.95279" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.051834 -0.044235 0.020256" rpy="1.553075 -0.522377 -2.370337"/>
    <axis xyz="-0.997012 0.030761 -0.070860"/>
    <limit lower="-0.43801" upper="0.43801" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.674920 -1.479913 -2.495497"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.64394" upper="0.39122" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.057024" rpy="0.383900 0.590076 -1.985703"/>
    <axis xyz="-0.334939 0.764533 -0.550732"/>
    <limit lower="-0.16528" upper="0.78386" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.011677 0.006531 0.016168" rpy="-0.394971 0.583241 1.983707"/>
    <axis xyz="-1.000000 -0.000000 0.000000"/>
    <limit lower="-0.66329" upper="-0.05257" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.000000 -0.000000 0.018739" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.02578" upper="0.74922" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="-0.021246 -0.049515 0.046376" rpy="0.176074 0.858633 -2.053626"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.39413" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.086371" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.020784" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="-0.032632 -0.016852 0.060869" rpy="0.748268 -0.214105 -0.725419"/>
    <axis xyz="-0.000000 0.000000 1.000000"/>
    <limit lower="-0.22657" upper="0.22657" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.256380 -0.423975 -1.544655"/>
    <axis xyz="-0.023824 -0.964257 0.263896"/>
    <limit lower="-0.65212" upper="0.17749" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.011584 0.006508 0.024827" rpy="3.054056 -1.059019 -0.869812"/>
    <axis xyz="-0.583436 -0.593974 -0.553894"/>
    <limit lower="-0.09750" upper="0.82032" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.020191 -0.010708 -0.009785" rpy="2.539332 0.666156 1.809625"/>
    <axis xyz="0.002928 0.983346 -0.181719"/>
    <limit lower="-0.59364" upper="0.13397" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.005419 0.004056 0.021859" rpy="0.239631 -0.182734 -1.573774"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83667" upper="0.19633" effort="2" velocity="4"/>
  </joint>
</robot>
