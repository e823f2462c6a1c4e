<?xml version="1.0"?>
<robot name="proc_row_9000299">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.054757" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.073505 0.028243 0.109514"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.054757" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.073505 0.028243 0.109514"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.054757"/><mass value="0.30000"/><inertia ixx="3.5980e-04" ixy="0" ixz="0" iyy="3.5980e-04" iyz="0" izz="3.5980e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.029677" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010431" length="0.059355"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.029677" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010431" length="0.059355"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.029677"/><mass value="0.01000"/><inertia ixx="1.4092e-05" ixy="0" ixz="0" iyy="1.4092e-05" iyz="0" izz="1.4092e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.006990 0.002627 0.008578" rpy="0.715489 -0.037098 -1.887604"/><geometry><cylinder radius="0.009597" length="0.022746"/></geometry></visual>
    <collision><origin xyz="-0.006990 0.002627 0.008578" rpy="0.715489 -0.037098 -1.887604"/><geometry><cylinder radius="0.009597" length="0.022746"/></geometry></collision>
    <inertial><origin xyz="-0.006990 0.002627 0.008578"/><mass value="0.01000"/><inertia ixx="2.0694e-06" ixy="0" ixz="0" iyy="2.0694e-06" iyz="0" izz="2.0694e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.060734 -0.555432 0.368288"/><geometry><sphere radius="0.009483"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.060734 -0.555432 0.368288"/><geometry><sphere radius="0.009483"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7984e-07" ixy="0" ixz="0" iyy="1.7984e-07" iyz="0" izz="1.7984e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.024336 0.001327 -0.025894" rpy="-2.843070 -0.704600 2.643610"/><geometry><cylinder radius="0.009483" length="0.071119"/></geometry></visual>
    <collision><origin xyz="-0.024336 0.001327 -0.025894" rpy="-2.843070 -0.704600 2.643610"/><geometry><cylinder radius="0.009483" length="0.071119"/></geometry></collision>
    <inertial><origin xyz="-0.024336 0.001327 -0.025894"/><mass value="0.01000"/><inertia ixx="2.0232e-05" ixy="0" ixz="0" iyy="2.0232e-05" iyz="0" izz="2.0232e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.001901 0.005426 0.004493" rpy="-0.725894 -0.603715 -0.906085"/><geometry><box size="0.017448 0.017448 0.014594"/></geometry></visual>
    <collision><origin xyz="0.001901 0.005426 0.004493" rpy="-0.725894 -0.603715 -0.906085"/><geometry><box size="0.017448 0.017448 0.014594"/></geometry></collision>
    <inertial><origin xyz="0.001901 0.005426 0.004493"/><mass value="0.01000"/><inertia ixx="3.0444e-07" ixy="0" ixz="0" iyy="3.0444e-07" iyz="0" izz="3.0444e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004030" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008060"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004030" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008060"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004030"/><mass value="0.00400"/><inertia ixx="1.0395e-07" ixy="0" ixz="0" iyy="1.0395e-07" iyz="0" izz="1.0395e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009483"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009483"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7984e-07" ixy="0" ixz="0" iyy="1.7984e-07" iyz="0" izz="1.7984e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.024724" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009483" length="0.049447"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024724" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009483" length="0.049447"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024724"/><mass value="0.01000"/><inertia ixx="9.7801e-06" ixy="0" ixz="0" iyy="9.7801e-06" iyz="0" izz="9.7801e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000795 0.010463 -0.022058" rpy="-3.012095 -0.425926 1.341309"/><geometry><cylinder radius="0.008724" length="0.048854"/></geometry></visual>
    <collision><origin xyz="-0.000795 0.010463 -0.022058" rpy="-3.012095 -0.425926 1.341309"/><geometry><cylinder radius="0.008724" length="0.048854"/></geometry></collision>
    <inertial><origin xyz="-0.000795 0.010463 -0.022058"/><mass value="0.01000"/><inertia ixx="9.5468e-06" ixy="0" ixz="0" iyy="9.5468e-06" iyz="0" izz="9.5468e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009483"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009483"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.7984e-07" ixy="0" ixz="0" iyy="1.7984e-07" iyz="0" izz="1.7984e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.024140 -0.012880 -0.004926" rpy="1.751879 -0.179974 -1.113423"/><geometry><cylinder radius="0.009483" length="0.055602"/></geometry></visual>
    <collision><origin xyz="-0.024140 -0.012880 -0.004926" rpy="1.751879 -0.179974 -1.113423"/><geometry><cylinder radius="0.009483" length="0.055602"/></geometry></collision>
    <inertial><origin xyz="-0.024140 -0.012880 -0.004926"/><mass value="0.01000"/><inertia ixx="1.2366e-05" ixy="0" ixz="0" iyy="1.2366e-05" iyz="0" izz="1.2366e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.010619" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010619"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010619" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010619"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010619"/><mass value="0.01000"/><inertia ixx="4.5109e-07" ixy="0" ixz="0" iyy="4.5109e-07" iyz="0" izz="4.5109e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.014122 0.032854" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.029768 -0.009452 -0.049326" rpy="3.141593 -0.525389 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11135" upper="1.28682" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.059355" rpy="0.297148 0.661904 1.976498"/>
    <axis xyz="0.311320 0.949581 -0.037089"/>
    <limit lower="-1.28810" upper="-0.09894" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.77899" offset="-0.23568"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.013980 0.005253 0.017156" rpy="0.715489 -0.037098 -1.887604"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.020943 -0.088143 -0.018608" rpy="-2.794139 -0.647876 0.045880"/>
    <axis xyz="-0.603494 0.271508 0.749719"/>
    <limit lower="-0.28432" upper="0.28432" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.576665 0.300614 -1.887098"/>
    <axis xyz="-0.669340 0.363911 0.647729"/>
    <limit lower="-0.17053" upper="1.27184" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.048672 0.002654 -0.051787" rpy="-1.528913 0.044837 1.855700"/>
    <axis xyz="-0.507796 0.647962 -0.567704"/>
    <limit lower="-1.07256" upper="0.00814" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.003803 0.010853 0.008986" rpy="-0.725894 -0.603715 -0.906085"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="0.000000 -0.088143 -0.011701" rpy="1.570796 -0.000000 0.095844"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.44281" upper="0.44281" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.049447" rpy="2.698687 0.032558 1.362018"/>
    <axis xyz="-0.207155 -0.886782 -0.413164"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.001590 0.020926 -0.044117" rpy="-3.012095 -0.425926 1.341309"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.020943 -0.088143 -0.016292" rpy="1.570796 -0.000000 -0.112729"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.45476" upper="0.45476" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.936079 1.051784 -0.503523"/>
    <axis xyz="-0.434460 0.882724 -0.179004"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.048280 -0.025760 -0.009852" rpy="1.751879 -0.179974 -1.113423"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.021239" rpy="-2.396784 0.200901 -0.335042"/>
  </joint>
</robot>
