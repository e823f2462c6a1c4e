<?xml version="1.0"?>
<robot name="proc_row_9000239">
  <link name="palm">
    <visual><origin xyz="-0.023148 0.025758 -0.037721" rpy="-3.005570 -0.732504 2.100982"/><geometry><box size="0.086701 0.015356 0.102415"/></geometry></visual>
    <collision><origin xyz="-0.023148 0.025758 -0.037721" rpy="-3.005570 -0.732504 2.100982"/><geometry><box size="0.086701 0.015356 0.102415"/></geometry></collision>
    <inertial><origin xyz="-0.023148 0.025758 -0.037721"/><mass value="0.30000"/><inertia ixx="3.1466e-04" ixy="0" ixz="0" iyy="3.1466e-04" iyz="0" izz="3.1466e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006768"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006768"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.1621e-08" ixy="0" ixz="0" iyy="9.1621e-08" iyz="0" izz="9.1621e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.022230" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006768" length="0.044459"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022230" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006768" length="0.044459"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022230"/><mass value="0.01000"/><inertia ixx="7.9064e-06" ixy="0" ixz="0" iyy="7.9064e-06" iyz="0" izz="7.9064e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.001821 0.002267 -0.016272" rpy="-3.134567 -0.176707 0.853996"/><geometry><box size="0.012454 0.012454 0.033060"/></geometry></visual>
    <collision><origin xyz="0.001821 0.002267 -0.016272" rpy="-3.134567 -0.176707 0.853996"/><geometry><box size="0.012454 0.012454 0.033060"/></geometry></collision>
    <inertial><origin xyz="0.001821 0.002267 -0.016272"/><mass value="0.01000"/><inertia ixx="1.0930e-06" ixy="0" ixz="0" iyy="1.0930e-06" iyz="0" izz="1.0930e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.001694 -0.010930 -0.012294" rpy="-2.409911 0.041827 2.941281"/><geometry><box size="0.012306 0.012306 0.033074"/></geometry></visual>
    <collision><origin xyz="-0.001694 -0.010930 -0.012294" rpy="-2.409911 0.041827 2.941281"/><geometry><box size="0.012306 0.012306 0.033074"/></geometry></collision>
    <inertial><origin xyz="-0.001694 -0.010930 -0.012294"/><mass value="0.01000"/><inertia ixx="1.0939e-06" ixy="0" ixz="0" iyy="1.0939e-06" iyz="0" izz="1.0939e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000237 0.006208 -0.005850" rpy="2.326948 -0.041033 3.141062"/><geometry><cylinder radius="0.005661" length="0.017066"/></geometry></visual>
    <collision><origin xyz="-0.000237 0.006208 -0.005850" rpy="2.326948 -0.041033 3.141062"/><geometry><cylinder radius="0.005661" length="0.017066"/></geometry></collision>
    <inertial><origin xyz="-0.000237 0.006208 -0.005850"/><mass value="0.01000"/><inertia ixx="1.1650e-06" ixy="0" ixz="0" iyy="1.1650e-06" iyz="0" izz="1.1650e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007674" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010337 0.010337 0.015348"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007674" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010337 0.010337 0.015348"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007674"/><mass value="0.01000"/><inertia ixx="2.3557e-07" ixy="0" ixz="0" iyy="2.3557e-07" iyz="0" izz="2.3557e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.006580" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.009353 0.009353 0.013160"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006580" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.009353 0.009353 0.013160"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006580"/><mass value="0.01000"/><inertia ixx="1.7319e-07" ixy="0" ixz="0" iyy="1.7319e-07" iyz="0" izz="1.7319e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.001318 -0.000064 -0.002258" rpy="-3.089445 -0.526487 -0.151750"/><geometry><sphere radius="0.005230"/></geometry></visual>
    <collision><origin xyz="0.001318 -0.000064 -0.002258" rpy="-3.089445 -0.526487 -0.151750"/><geometry><sphere radius="0.005230"/></geometry></collision>
    <inertial><origin xyz="0.001318 -0.000064 -0.002258"/><mass value="0.00400"/><inertia ixx="4.3766e-08" ixy="0" ixz="0" iyy="4.3766e-08" iyz="0" izz="4.3766e-08"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.022260 -0.020154 -0.048251" rpy="1.936001 0.662193 -0.282385"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-1.04613" upper="1.04613" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01696" upper="1.37556" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.044459" rpy="3.003170 -0.110414 0.862280"/>
    <axis xyz="-0.646745 -0.742172 -0.175789"/>
    <limit lower="-1.34241" upper="0.07356" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.053113 0.053375 -0.081058" rpy="0.771379 0.751128 -0.802189"/>
    <axis xyz="-0.979147 0.198801 -0.041815"/>
    <limit lower="-0.03902" upper="0.66655" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.003388 -0.021860 -0.024587" rpy="-1.548063 -0.042265 -0.159242"/>
    <axis xyz="-0.999158 0.000530 0.041021"/>
    <limit lower="0.03701" upper="0.63701" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000474 0.012416 -0.011700" rpy="2.326948 -0.041033 3.141062"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.63486" upper="0.01056" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.015348" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85460" upper="-0.06849" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.013160" rpy="-3.113417 -0.528141 -0.145312"/>
  </joint>
</robot>
