<?xml version="1.0"?>
<robot name="proc_circle_9000180">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014120" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.048437" length="0.028239"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014120" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.048437" length="0.028239"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014120"/><mass value="0.30000"/><inertia ixx="2.8154e-04" ixy="0" ixz="0" iyy="2.8154e-04" iyz="0" izz="2.8154e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.002613 0.001418 0.002676" rpy="0.445974 0.735654 -3.019762"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.002613 0.001418 0.002676" rpy="0.445974 0.735654 -3.019762"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.002613 0.001418 0.002676"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.013130" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017742 0.017742 0.026260"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013130" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017742 0.017742 0.026260"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013130"/><mass value="0.01000"/><inertia ixx="6.8961e-07" ixy="0" ixz="0" iyy="6.8961e-07" iyz="0" izz="6.8961e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004899 0.004387 0.007302" rpy="0.148232 -0.720811 -2.633777"/><geometry><box size="0.016323 0.016323 0.019654"/></geometry></visual>
    <collision><origin xyz="0.004899 0.004387 0.007302" rpy="0.148232 -0.720811 -2.633777"/><geometry><box size="0.016323 0.016323 0.019654"/></geometry></collision>
    <inertial><origin xyz="0.004899 0.004387 0.007302"/><mass value="0.01000"/><inertia ixx="3.8628e-07" ixy="0" ixz="0" iyy="3.8628e-07" iyz="0" izz="3.8628e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.006261" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014903 0.014903 0.012522"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.006261" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014903 0.014903 0.012522"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.006261"/><mass value="0.01000"/><inertia ixx="2.2211e-07" ixy="0" ixz="0" iyy="2.2211e-07" iyz="0" izz="2.2211e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.006152" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006742" length="0.012304"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006152" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006742" length="0.012304"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006152"/><mass value="0.01000"/><inertia ixx="6.0558e-07" ixy="0" ixz="0" iyy="6.0558e-07" iyz="0" izz="6.0558e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.019543" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017742 0.017742 0.039086"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019543" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017742 0.017742 0.039086"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019543"/><mass value="0.01000"/><inertia ixx="1.5277e-06" ixy="0" ixz="0" iyy="1.5277e-06" iyz="0" izz="1.5277e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.006890 0.013006 0.008638" rpy="-0.880259 0.652390 0.952094"/><geometry><box size="0.016323 0.016323 0.034131"/></geometry></visual>
    <collision><origin xyz="-0.006890 0.013006 0.008638" rpy="-0.880259 0.652390 0.952094"/><geometry><box size="0.016323 0.016323 0.034131"/></geometry></collision>
    <inertial><origin xyz="-0.006890 0.013006 0.008638"/><mass value="0.01000"/><inertia ixx="1.1649e-06" ixy="0" ixz="0" iyy="1.1649e-06" iyz="0" izz="1.1649e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000583 -0.008896 -0.004097" rpy="-2.054937 0.457601 2.978723"/><geometry><cylinder radius="0.007452" length="0.019623"/></geometry></visual>
    <collision><origin xyz="0.000583 -0.008896 -0.004097" rpy="-2.054937 0.457601 2.978723"/><geometry><cylinder radius="0.007452" length="0.019623"/></geometry></collision>
    <inertial><origin xyz="0.000583 -0.008896 -0.004097"/><mass value="0.01000"/><inertia ixx="1.5402e-06" ixy="0" ixz="0" iyy="1.5402e-06" iyz="0" izz="1.5402e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 0.000000 0.003770" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007540"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003770" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007540"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003770"/><mass value="0.00400"/><inertia ixx="9.0974e-08" ixy="0" ixz="0" iyy="9.0974e-08" iyz="0" izz="9.0974e-08"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.654168 -0.712025 1.333897"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.032871 -0.006795 0.039110" rpy="-0.140978 -0.000000 -1.774644"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.29763" upper="0.54436" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.026260" rpy="0.541062 -0.521946 2.429966"/>
    <axis xyz="-0.656467 -0.365320 0.659994"/>
    <limit lower="0.04255" upper="0.83365" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.009799 0.008775 0.014604" rpy="0.148232 -0.720811 -2.633777"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.18183" upper="0.63817" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.012522" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.57520" upper="0.02480" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 -0.000000 0.012304" rpy="-0.286040 -0.655758 2.489330"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.030231 0.014586 0.039110" rpy="-0.124449 -0.000000 1.121258"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.54436" upper="0.29763" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.039086" rpy="0.984551 0.415595 -1.042859"/>
    <axis xyz="-0.460871 -0.647335 0.607087"/>
    <limit lower="-1.03817" upper="0.19985" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.013780 0.026012 0.017275" rpy="-0.968238 -0.288884 -2.551675"/>
    <axis xyz="-0.885243 0.145468 -0.441797"/>
    <limit lower="-0.07464" upper="1.55872" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-1.23856" offset="0.22289"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.001166 -0.017792 -0.008194" rpy="-2.054937 0.457601 2.978723"/>
  </joint>
</robot>
