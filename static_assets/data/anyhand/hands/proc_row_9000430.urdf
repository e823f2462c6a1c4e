<?xml version="1.0"?>
<robot name="proc_row_9000430">
  <link name="post">
    <visual><origin xyz="-0.086667 0.001915 0.021289" rpy="-1.307968 -0.407871 1.442384"/><geometry><cylinder radius="0.017010" length="0.178529"/></geometry></visual>
    <collision><origin xyz="-0.086667 0.001915 0.021289" rpy="-1.307968 -0.407871 1.442384"/><geometry><cylinder radius="0.017010" length="0.178529"/></geometry></collision>
    <inertial><origin xyz="-0.086667 0.001915 0.021289"/><mass value="0.50000"/><inertia ixx="6.3745e-03" ixy="0" ixz="0" iyy="6.3745e-03" iyz="0" izz="6.3745e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.012344 -0.001817 -0.037773" rpy="-3.060997 0.309014 -3.028169"/><geometry><cylinder radius="0.046920" length="0.079560"/></geometry></visual>
    <collision><origin xyz="0.012344 -0.001817 -0.037773" rpy="-3.060997 0.309014 -3.028169"/><geometry><cylinder radius="0.046920" length="0.079560"/></geometry></collision>
    <inertial><origin xyz="0.012344 -0.001817 -0.037773"/><mass value="0.30000"/><inertia ixx="7.5958e-04" ixy="0" ixz="0" iyy="7.5958e-04" iyz="0" izz="7.5958e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008181"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008181"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3387e-07" ixy="0" ixz="0" iyy="1.3387e-07" iyz="0" izz="1.3387e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.013916" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016363 0.016363 0.027832"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013916" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016363 0.016363 0.027832"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013916"/><mass value="0.01000"/><inertia ixx="7.7460e-07" ixy="0" ixz="0" iyy="7.7460e-07" iyz="0" izz="7.7460e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.003830 -0.006596 -0.007929" rpy="-2.889571 0.731472 1.412673"/><geometry><cylinder radius="0.007527" length="0.022003"/></geometry></visual>
    <collision><origin xyz="-0.003830 -0.006596 -0.007929" rpy="-2.889571 0.731472 1.412673"/><geometry><cylinder radius="0.007527" length="0.022003"/></geometry></collision>
    <inertial><origin xyz="-0.003830 -0.006596 -0.007929"/><mass value="0.01000"/><inertia ixx="1.9365e-06" ixy="0" ixz="0" iyy="1.9365e-06" iyz="0" izz="1.9365e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000947 0.000536 0.006749" rpy="0.007980 -0.159591 -2.676855"/><geometry><sphere radius="0.006872"/></geometry></visual>
    <collision><origin xyz="0.000947 0.000536 0.006749" rpy="0.007980 -0.159591 -2.676855"/><geometry><sphere radius="0.006872"/></geometry></collision>
    <inertial><origin xyz="0.000947 0.000536 0.006749"/><mass value="0.01000"/><inertia ixx="1.8891e-07" ixy="0" ixz="0" iyy="1.8891e-07" iyz="0" izz="1.8891e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007438"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007438"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1063e-07" ixy="0" ixz="0" iyy="1.1063e-07" iyz="0" izz="1.1063e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.012719" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014875 0.014875 0.025438"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012719" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014875 0.014875 0.025438"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012719"/><mass value="0.01000"/><inertia ixx="6.4710e-07" ixy="0" ixz="0" iyy="6.4710e-07" iyz="0" izz="6.4710e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.009717" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013685 0.013685 0.019433"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009717" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013685 0.013685 0.019433"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009717"/><mass value="0.01000"/><inertia ixx="3.7765e-07" ixy="0" ixz="0" iyy="3.7765e-07" iyz="0" izz="3.7765e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009003" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012495 0.012495 0.018005"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009003" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012495 0.012495 0.018005"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009003"/><mass value="0.01000"/><inertia ixx="3.2418e-07" ixy="0" ixz="0" iyy="3.2418e-07" iyz="0" izz="3.2418e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.007279" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005653" length="0.014558"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007279" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005653" length="0.014558"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007279"/><mass value="0.01000"/><inertia ixx="8.4780e-07" ixy="0" ixz="0" iyy="8.4780e-07" iyz="0" izz="8.4780e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="2.018048 -0.270187 -0.180631"/><geometry><sphere radius="0.007438"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="2.018048 -0.270187 -0.180631"/><geometry><sphere radius="0.007438"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1063e-07" ixy="0" ixz="0" iyy="1.1063e-07" iyz="0" izz="1.1063e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.010280 -0.022962 0.004196" rpy="1.200224 1.099245 0.087726"/><geometry><box size="0.014875 0.014875 0.051012"/></geometry></visual>
    <collision><origin xyz="0.010280 -0.022962 0.004196" rpy="1.200224 1.099245 0.087726"/><geometry><box size="0.014875 0.014875 0.051012"/></geometry></collision>
    <inertial><origin xyz="0.010280 -0.022962 0.004196"/><mass value="0.01000"/><inertia ixx="2.6022e-06" ixy="0" ixz="0" iyy="2.6022e-06" iyz="0" izz="2.6022e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.017110" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006843" length="0.034220"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017110" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006843" length="0.034220"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017110"/><mass value="0.01000"/><inertia ixx="4.6840e-06" ixy="0" ixz="0" iyy="4.6840e-06" iyz="0" izz="4.6840e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.005492 0.004942 0.008218" rpy="-0.727779 -0.089836 -0.938433"/><geometry><box size="0.012495 0.012495 0.022101"/></geometry></visual>
    <collision><origin xyz="0.005492 0.004942 0.008218" rpy="-0.727779 -0.089836 -0.938433"/><geometry><box size="0.012495 0.012495 0.022101"/></geometry></collision>
    <inertial><origin xyz="0.005492 0.004942 0.008218"/><mass value="0.01000"/><inertia ixx="4.8844e-07" ixy="0" ixz="0" iyy="4.8844e-07" iyz="0" izz="4.8844e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007438"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007438"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1063e-07" ixy="0" ixz="0" iyy="1.1063e-07" iyz="0" izz="1.1063e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.029190" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007438" length="0.058379"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.029190" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007438" length="0.058379"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.029190"/><mass value="0.01000"/><inertia ixx="1.3632e-05" ixy="0" ixz="0" iyy="1.3632e-05" iyz="0" izz="1.3632e-05"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015953" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013685 0.013685 0.031907"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015953" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013685 0.013685 0.031907"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015953"/><mass value="0.01000"/><inertia ixx="1.0181e-06" ixy="0" ixz="0" iyy="1.0181e-06" iyz="0" izz="1.0181e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008051" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006248" length="0.016103"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008051" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006248" length="0.016103"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008051"/><mass value="0.01000"/><inertia ixx="1.0372e-06" ixy="0" ixz="0" iyy="1.0372e-06" iyz="0" izz="1.0372e-06"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007438"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007438"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1063e-07" ixy="0" ixz="0" iyy="1.1063e-07" iyz="0" izz="1.1063e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.012134 -0.024249 -0.000738" rpy="-1.598596 -0.205808 -2.671952"/><geometry><box size="0.014875 0.014875 0.054250"/></geometry></visual>
    <collision><origin xyz="0.012134 -0.024249 -0.000738" rpy="-1.598596 -0.205808 -2.671952"/><geometry><box size="0.014875 0.014875 0.054250"/></geometry></collision>
    <inertial><origin xyz="0.012134 -0.024249 -0.000738"/><mass value="0.01000"/><inertia ixx="2.9430e-06" ixy="0" ixz="0" iyy="2.9430e-06" iyz="0" izz="2.9430e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.014765" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006843" length="0.029530"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014765" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006843" length="0.029530"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014765"/><mass value="0.01000"/><inertia ixx="3.4882e-06" ixy="0" ixz="0" iyy="3.4882e-06" iyz="0" izz="3.4882e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.042517 0.008812 -0.032825" rpy="2.986226 0.121784 -1.531112"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.047669 -0.061589 0.004797" rpy="1.344175 -0.226505 0.652427"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.96615" upper="0.96615" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00742" upper="0.75503" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.027832" rpy="-2.447707 0.355555 1.445466"/>
    <axis xyz="-0.117184 -0.734908 0.667966"/>
    <limit lower="-0.93631" upper="-0.07156" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.007659 -0.013191 -0.015857" rpy="2.682521 -0.418460 -1.275090"/>
    <axis xyz="0.882579 0.442493 -0.158914"/>
    <limit lower="-1.20631" upper="-0.27497" effort="2" velocity="4"/>
    <mimic joint="th_j2" multiplier="0.96136" offset="-0.25617"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.001893 0.001071 0.013497" rpy="0.007980 -0.159591 -2.676855"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.051379 -0.004240 -0.076733" rpy="-3.060020 0.344466 -3.025127"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.46248" upper="0.46248" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.74844" upper="0.12495" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.025438" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.68665" upper="-0.02168" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.019433" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15620" upper="0.79574" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.018005" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15635" upper="0.59085" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.014558" rpy="2.829041 -0.687982 -0.664190"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.035408 -0.002675 -0.082028" rpy="1.303878 0.192700 -2.709716"/>
    <axis xyz="0.314439 0.382219 -0.868928"/>
    <limit lower="-0.30480" upper="0.30480" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="1.490212 -0.699714 -1.360944"/>
    <axis xyz="0.452522 0.039800 -0.890864"/>
    <limit lower="-0.02415" upper="1.15410" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.020560 -0.045924 0.008392" rpy="1.200224 1.099245 0.087726"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08548" upper="1.19252" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.034220" rpy="0.541431 -0.520127 0.825240"/>
    <axis xyz="-0.588669 0.803380 -0.089715"/>
    <limit lower="-1.58104" upper="-0.37469" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="-0.99939" offset="-0.33926"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.010984 0.009884 0.016435" rpy="1.713375 -0.575847 1.485394"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.019548 -0.002366 -0.087225" rpy="-3.063204 0.203343 -3.036866"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.49681" upper="0.49681" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87293" upper="-0.09689" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.058379" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.72703" upper="0.18918" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.031907" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.36411" upper="0.86417" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-1.23145" offset="-0.08113"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.004688 -0.013272 -0.091557" rpy="-3.062343 0.250518 -3.033043"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.36513" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.601224 -0.463773 -2.922093"/>
    <axis xyz="-0.872912 -0.443015 0.204358"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.024267 -0.048497 -0.001476" rpy="-1.598596 -0.205808 -2.671952"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
</robot>
