<?xml version="1.0"?>
<robot name="proc_circle_9000212">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.003845 0.009739 -0.004285" rpy="-2.141922 0.794444 -0.053849"/><geometry><box size="0.088427 0.088427 0.022628"/></geometry></visual>
    <collision><origin xyz="-0.003845 0.009739 -0.004285" rpy="-2.141922 0.794444 -0.053849"/><geometry><box size="0.088427 0.088427 0.022628"/></geometry></collision>
    <inertial><origin xyz="-0.003845 0.009739 -0.004285"/><mass value="0.30000"/><inertia ixx="2.3458e-04" ixy="0" ixz="0" iyy="2.3458e-04" iyz="0" izz="2.3458e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008977"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008977"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6118e-07" ixy="0" ixz="0" iyy="1.6118e-07" iyz="0" izz="1.6118e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017640" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008977" length="0.035280"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017640" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008977" length="0.035280"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017640"/><mass value="0.01000"/><inertia ixx="4.9787e-06" ixy="0" ixz="0" iyy="4.9787e-06" iyz="0" izz="4.9787e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.017321" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008259" length="0.034642"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017321" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008259" length="0.034642"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017321"/><mass value="0.01000"/><inertia ixx="4.8001e-06" ixy="0" ixz="0" iyy="4.8001e-06" iyz="0" izz="4.8001e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.007980 -0.005843 -0.012763" rpy="2.757857 0.550120 1.851954"/><geometry><cylinder radius="0.007541" length="0.032294"/></geometry></visual>
    <collision><origin xyz="0.007980 -0.005843 -0.012763" rpy="2.757857 0.550120 1.851954"/><geometry><cylinder radius="0.007541" length="0.032294"/></geometry></collision>
    <inertial><origin xyz="0.007980 -0.005843 -0.012763"/><mass value="0.01000"/><inertia ixx="4.1715e-06" ixy="0" ixz="0" iyy="4.1715e-06" iyz="0" izz="4.1715e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008977"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008977"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6118e-07" ixy="0" ixz="0" iyy="1.6118e-07" iyz="0" izz="1.6118e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.033954 0.022055 0.006237" rpy="1.397178 -0.491989 -2.064205"/><geometry><box size="0.017954 0.017954 0.081932"/></geometry></visual>
    <collision><origin xyz="-0.033954 0.022055 0.006237" rpy="1.397178 -0.491989 -2.064205"/><geometry><box size="0.017954 0.017954 0.081932"/></geometry></collision>
    <inertial><origin xyz="-0.033954 0.022055 0.006237"/><mass value="0.01000"/><inertia ixx="6.7129e-06" ixy="0" ixz="0" iyy="6.7129e-06" iyz="0" izz="6.7129e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008977"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.008977"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6118e-07" ixy="0" ixz="0" iyy="1.6118e-07" iyz="0" izz="1.6118e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.032225" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008977" length="0.064449"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.032225" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008977" length="0.064449"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.032225"/><mass value="0.01000"/><inertia ixx="1.6615e-05" ixy="0" ixz="0" iyy="1.6615e-05" iyz="0" izz="1.6615e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.012004" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016518 0.016518 0.024009"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.012004" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016518 0.016518 0.024009"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.012004"/><mass value="0.01000"/><inertia ixx="5.7642e-07" ixy="0" ixz="0" iyy="5.7642e-07" iyz="0" izz="5.7642e-07"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008977"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008977"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6118e-07" ixy="0" ixz="0" iyy="1.6118e-07" iyz="0" izz="1.6118e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.017735 -0.031641 -0.024579" rpy="2.202819 0.318993 -0.285152"/><geometry><cylinder radius="0.008977" length="0.087631"/></geometry></visual>
    <collision><origin xyz="-0.017735 -0.031641 -0.024579" rpy="2.202819 0.318993 -0.285152"/><geometry><cylinder radius="0.008977" length="0.087631"/></geometry></collision>
    <inertial><origin xyz="-0.017735 -0.031641 -0.024579"/><mass value="0.01000"/><inertia ixx="3.0717e-05" ixy="0" ixz="0" iyy="3.0717e-05" iyz="0" izz="3.0717e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.003815" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007631"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003815" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007631"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003815"/><mass value="0.00400"/><inertia ixx="9.3160e-08" ixy="0" ixz="0" iyy="9.3160e-08" iyz="0" izz="9.3160e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.027913 -0.093174 0.017140" rpy="-0.787235 0.146706 0.711068"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.012659 0.042577 -0.003314" rpy="2.201468 -1.050472 2.722027"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.28145" upper="0.28145" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.86003" upper="0.25068" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.035280" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.93102" upper="0.09727" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 -0.000000 0.034642" rpy="-2.712294 -0.516908 1.846348"/>
    <axis xyz="-0.236531 0.818990 -0.522789"/>
    <limit lower="-0.03051" upper="1.24001" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.015959 -0.011686 -0.025527" rpy="-3.008433 -1.277366 2.098322"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.000254 0.021861 -0.038808" rpy="-2.199444 -0.249194 0.480349"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.49000" upper="0.49000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.295184 0.977020 2.413025"/>
    <axis xyz="0.417455 0.776265 -0.472380"/>
    <limit lower="-1.00745" upper="0.49623" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.067908 0.044110 0.012475" rpy="1.397178 -0.491989 -2.064205"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.034594 0.014925 -0.023761" rpy="-2.598186 1.006698 -0.327488"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.42628" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.20470" upper="1.33054" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.064449" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.74788" upper="0.06110" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.11317" offset="-0.21677"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.028672 0.032391 0.010620" rpy="1.864725 0.486681 -2.547298"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.24962" upper="0.24962" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.231247 0.416714 0.083896"/>
    <axis xyz="0.911208 -0.267112 -0.313611"/>
    <limit lower="-0.32498" upper="1.39871" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="-0.035469 -0.063282 -0.049159" rpy="2.202819 0.318993 -0.285152"/>
  </joint>
</robot>
