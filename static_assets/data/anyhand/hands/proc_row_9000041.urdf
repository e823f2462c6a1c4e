<?xml version="1.0"?>
<robot name="proc_row_9000041">
  <link name="palm">
    <visual><origin xyz="-0.005380 -0.023100 0.031801" rpy="-0.640559 0.020210 2.939865"/><geometry><box size="0.093925 0.019294 0.079345"/></geometry></visual>
    <collision><origin xyz="-0.005380 -0.023100 0.031801" rpy="-0.640559 0.020210 2.939865"/><geometry><box size="0.093925 0.019294 0.079345"/></geometry></collision>
    <inertial><origin xyz="-0.005380 -0.023100 0.031801"/><mass value="0.30000"/><inertia ixx="2.6466e-04" ixy="0" ixz="0" iyy="2.6466e-04" iyz="0" izz="2.6466e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.243605 0.997845 -1.497170"/><geometry><sphere radius="0.009955"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.243605 0.997845 -1.497170"/><geometry><sphere radius="0.009955"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9820e-07" ixy="0" ixz="0" iyy="1.9820e-07" iyz="0" izz="1.9820e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.016976 0.000767 0.011734" rpy="0.850667 -0.532381 2.034901"/><geometry><box size="0.019910 0.019910 0.041302"/></geometry></visual>
    <collision><origin xyz="0.016976 0.000767 0.011734" rpy="0.850667 -0.532381 2.034901"/><geometry><box size="0.019910 0.019910 0.041302"/></geometry></collision>
    <inertial><origin xyz="0.016976 0.000767 0.011734"/><mass value="0.01000"/><inertia ixx="1.7059e-06" ixy="0" ixz="0" iyy="1.7059e-06" iyz="0" izz="1.7059e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013967" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018317 0.018317 0.027935"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013967" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018317 0.018317 0.027935"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013967"/><mass value="0.01000"/><inertia ixx="7.8034e-07" ixy="0" ixz="0" iyy="7.8034e-07" iyz="0" izz="7.8034e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.017750" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018100 0.018100 0.035501"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017750" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018100 0.018100 0.035501"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017750"/><mass value="0.01000"/><inertia ixx="1.2603e-06" ixy="0" ixz="0" iyy="1.2603e-06" iyz="0" izz="1.2603e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004089 0.010199 -0.009556" rpy="-2.685207 0.750921 -1.328336"/><geometry><box size="0.016652 0.016652 0.029124"/></geometry></visual>
    <collision><origin xyz="0.004089 0.010199 -0.009556" rpy="-2.685207 0.750921 -1.328336"/><geometry><box size="0.016652 0.016652 0.029124"/></geometry></collision>
    <inertial><origin xyz="0.004089 0.010199 -0.009556"/><mass value="0.01000"/><inertia ixx="8.4821e-07" ixy="0" ixz="0" iyy="8.4821e-07" iyz="0" izz="8.4821e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.003889 -0.000601 0.008114" rpy="-0.409174 0.196669 -1.300849"/><geometry><box size="0.015204 0.015204 0.018035"/></geometry></visual>
    <collision><origin xyz="0.003889 -0.000601 0.008114" rpy="-0.409174 0.196669 -1.300849"/><geometry><box size="0.015204 0.015204 0.018035"/></geometry></collision>
    <inertial><origin xyz="0.003889 -0.000601 0.008114"/><mass value="0.01000"/><inertia ixx="3.2526e-07" ixy="0" ixz="0" iyy="3.2526e-07" iyz="0" izz="3.2526e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.004357 0.000340 0.002936" rpy="-0.838352 0.584713 1.953695"/><geometry><sphere radius="0.006878"/></geometry></visual>
    <collision><origin xyz="-0.004357 0.000340 0.002936" rpy="-0.838352 0.584713 1.953695"/><geometry><sphere radius="0.006878"/></geometry></collision>
    <inertial><origin xyz="-0.004357 0.000340 0.002936"/><mass value="0.01000"/><inertia ixx="1.8923e-07" ixy="0" ixz="0" iyy="1.8923e-07" iyz="0" izz="1.8923e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.045425" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018100 0.018100 0.090850"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.045425" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018100 0.018100 0.090850"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.045425"/><mass value="0.01000"/><inertia ixx="8.2537e-06" ixy="0" ixz="0" iyy="8.2537e-06" iyz="0" izz="8.2537e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.033782" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018100 0.018100 0.067564"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.033782" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018100 0.018100 0.067564"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.033782"/><mass value="0.01000"/><inertia ixx="4.5649e-06" ixy="0" ixz="0" iyy="4.5649e-06" iyz="0" izz="4.5649e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.008037 -0.008456 -0.004280" rpy="1.926477 -0.148167 0.705202"/><geometry><cylinder radius="0.008326" length="0.024853"/></geometry></visual>
    <collision><origin xyz="0.008037 -0.008456 -0.004280" rpy="1.926477 -0.148167 0.705202"/><geometry><cylinder radius="0.008326" length="0.024853"/></geometry></collision>
    <inertial><origin xyz="0.008037 -0.008456 -0.004280"/><mass value="0.01000"/><inertia ixx="2.4707e-06" ixy="0" ixz="0" iyy="2.4707e-06" iyz="0" izz="2.4707e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.003578 -0.006275 0.003534" rpy="0.020057 1.115678 -2.066651"/><geometry><box size="0.015204 0.015204 0.016083"/></geometry></visual>
    <collision><origin xyz="-0.003578 -0.006275 0.003534" rpy="0.020057 1.115678 -2.066651"/><geometry><box size="0.015204 0.015204 0.016083"/></geometry></collision>
    <inertial><origin xyz="-0.003578 -0.006275 0.003534"/><mass value="0.01000"/><inertia ixx="2.5866e-07" ixy="0" ixz="0" iyy="2.5866e-07" iyz="0" izz="2.5866e-07"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.038927 0.001143 0.040461" rpy="-0.159449 -1.237461 0.235691"/>
    <axis xyz="0.669839 -0.609559 0.423974"/>
    <limit lower="-1.06411" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-2.729717 -0.225895 0.456663"/>
    <axis xyz="-0.385672 0.770463 0.507586"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.033952 0.001534 0.023468" rpy="0.850667 -0.532381 2.034901"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.027935" rpy="1.549599 0.965316 1.561525"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.018250 -0.055502 0.075539" rpy="-0.641916 -0.063573 3.002383"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.76409" upper="0.06811" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.035501" rpy="2.323672 -0.284591 -1.386884"/>
    <axis xyz="0.175521 -0.709678 -0.682312"/>
    <limit lower="-0.15175" upper="0.56433" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.008177 0.020398 -0.019112" rpy="2.085720 0.832563 2.867147"/>
    <axis xyz="-0.261540 0.945206 0.195403"/>
    <limit lower="-0.75208" upper="0.06499" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.007778 -0.001203 0.016227" rpy="0.177755 0.525417 2.907790"/>
    <axis xyz="0.311543 -0.773486 0.551960"/>
    <limit lower="-0.81921" upper="0.05471" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.94720" offset="-0.05684"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.011920 -0.050840 0.073822" rpy="-0.641943 -0.064134 3.002803"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14927" upper="0.11693" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.090850" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.042124 -0.046353 0.071971" rpy="-0.640830 0.033712 2.929794"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03502" upper="0.91504" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.067564" rpy="-2.039328 -0.703333 0.158445"/>
    <axis xyz="0.753137 0.641086 0.147626"/>
    <limit lower="0.03314" upper="0.96580" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.016074 -0.016912 -0.008560" rpy="-2.417195 -1.193661 -2.750607"/>
    <axis xyz="-0.209139 -0.386628 -0.898209"/>
    <limit lower="0.28006" upper="1.46766" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="1.16613" offset="0.29141"/>
  </joint>
</robot>
