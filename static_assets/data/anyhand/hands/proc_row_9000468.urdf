<?xml version="1.0"?>
<robot name="proc_row_9000468">
  <link name="palm">
    <visual><origin xyz="0.017458 -0.017480 0.020638" rpy="-0.800499 -0.400980 -2.718849"/><geometry><cylinder radius="0.046805" length="0.064382"/></geometry></visual>
    <collision><origin xyz="0.017458 -0.017480 0.020638" rpy="-0.800499 -0.400980 -2.718849"/><geometry><cylinder radius="0.046805" length="0.064382"/></geometry></collision>
    <inertial><origin xyz="0.017458 -0.017480 0.020638"/><mass value="0.30000"/><inertia ixx="4.9741e-04" ixy="0" ixz="0" iyy="4.9741e-04" iyz="0" izz="4.9741e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.021553" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017394 0.017394 0.043106"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021553" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017394 0.017394 0.043106"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021553"/><mass value="0.01000"/><inertia ixx="1.8581e-06" ixy="0" ixz="0" iyy="1.8581e-06" iyz="0" izz="1.8581e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012762" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016003 0.016003 0.025524"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012762" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016003 0.016003 0.025524"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012762"/><mass value="0.01000"/><inertia ixx="6.5145e-07" ixy="0" ixz="0" iyy="6.5145e-07" iyz="0" izz="6.5145e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010083" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010083"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010083" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010083"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010083"/><mass value="0.01000"/><inertia ixx="4.0663e-07" ixy="0" ixz="0" iyy="4.0663e-07" iyz="0" izz="4.0663e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.002619 0.014085 -0.009727" rpy="-2.398800 0.703525 -0.429912"/><geometry><box size="0.015813 0.015813 0.034633"/></geometry></visual>
    <collision><origin xyz="-0.002619 0.014085 -0.009727" rpy="-2.398800 0.703525 -0.429912"/><geometry><box size="0.015813 0.015813 0.034633"/></geometry></collision>
    <inertial><origin xyz="-0.002619 0.014085 -0.009727"/><mass value="0.01000"/><inertia ixx="1.1995e-06" ixy="0" ixz="0" iyy="1.1995e-06" iyz="0" izz="1.1995e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013631" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014548 0.014548 0.027261"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013631" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014548 0.014548 0.027261"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013631"/><mass value="0.01000"/><inertia ixx="7.4318e-07" ixy="0" ixz="0" iyy="7.4318e-07" iyz="0" izz="7.4318e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.005775" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006641"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.005775" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006641"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.005775"/><mass value="0.01000"/><inertia ixx="1.7643e-07" ixy="0" ixz="0" iyy="1.7643e-07" iyz="0" izz="1.7643e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.003606 -0.011342 0.011988" rpy="0.132682 0.772808 -1.689752"/><geometry><cylinder radius="0.007906" length="0.033785"/></geometry></visual>
    <collision><origin xyz="-0.003606 -0.011342 0.011988" rpy="0.132682 0.772808 -1.689752"/><geometry><cylinder radius="0.007906" length="0.033785"/></geometry></collision>
    <inertial><origin xyz="-0.003606 -0.011342 0.011988"/><mass value="0.01000"/><inertia ixx="4.5656e-06" ixy="0" ixz="0" iyy="4.5656e-06" iyz="0" izz="4.5656e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.012188" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014548 0.014548 0.024376"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012188" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014548 0.014548 0.024376"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012188"/><mass value="0.01000"/><inertia ixx="5.9418e-07" ixy="0" ixz="0" iyy="5.9418e-07" iyz="0" izz="5.9418e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.011903" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006641" length="0.023807"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011903" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006641" length="0.023807"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011903"/><mass value="0.01000"/><inertia ixx="2.2671e-06" ixy="0" ixz="0" iyy="2.2671e-06" iyz="0" izz="2.2671e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.006530" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006009" length="0.013059"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006530" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006009" length="0.013059"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006530"/><mass value="0.01000"/><inertia ixx="6.8220e-07" ixy="0" ixz="0" iyy="6.8220e-07" iyz="0" izz="6.8220e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.034844" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015813 0.015813 0.069688"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.034844" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015813 0.015813 0.069688"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.034844"/><mass value="0.01000"/><inertia ixx="4.8565e-06" ixy="0" ixz="0" iyy="4.8565e-06" iyz="0" izz="4.8565e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013917" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013917"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013917" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013917"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013917"/><mass value="0.01000"/><inertia ixx="7.7476e-07" ixy="0" ixz="0" iyy="7.7476e-07" iyz="0" izz="7.7476e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.040618 0.057272 0.031782" rpy="-1.551488 0.874692 -0.760875"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79952" upper="0.06375" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.043106" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73979" upper="0.07584" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.025524" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94919" upper="-0.23658" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="0.75109" offset="-0.34354"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.020165" rpy="0.388311 0.285933 0.715763"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.060684 -0.028244 0.040619" rpy="1.947526 -0.714826 2.682193"/>
    <axis xyz="-0.693175 0.317831 0.646910"/>
    <limit lower="-1.01017" upper="0.09830" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.005238 0.028171 -0.019453" rpy="-2.398800 0.703525 -0.429912"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17489" upper="0.90971" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.027261" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01833" upper="0.71324" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.040345 -0.041747 0.046387" rpy="-1.473135 0.944205 -1.629084"/>
    <axis xyz="-0.084966 -0.710894 -0.698148"/>
    <limit lower="-0.04223" upper="0.56628" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.007212 -0.022684 0.023976" rpy="0.132682 0.772808 -1.689752"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50564" upper="0.09436" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.024376" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04756" upper="0.64756" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.023807" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15291" upper="0.60334" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.019526 -0.043348 0.062642" rpy="-0.784093 -0.360565 -2.762977"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.46525" upper="0.09112" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.069688" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16505" upper="1.44083" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.027834" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
