<?xml version="1.0"?>
<robot name="proc_row_9000292">
  <link name="palm">
    <visual><origin xyz="-0.049098 -0.022522 0.004618" rpy="-1.481507 0.300119 2.027330"/><geometry><box size="0.061532 0.026872 0.108428"/></geometry></visual>
    <collision><origin xyz="-0.049098 -0.022522 0.004618" rpy="-1.481507 0.300119 2.027330"/><geometry><box size="0.061532 0.026872 0.108428"/></geometry></collision>
    <inertial><origin xyz="-0.049098 -0.022522 0.004618"/><mass value="0.30000"/><inertia ixx="3.5270e-04" ixy="0" ixz="0" iyy="3.5270e-04" iyz="0" izz="3.5270e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009051"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009051"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6385e-07" ixy="0" ixz="0" iyy="1.6385e-07" iyz="0" izz="1.6385e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.025192" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018103 0.018103 0.050384"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025192" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018103 0.018103 0.050384"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025192"/><mass value="0.01000"/><inertia ixx="2.5386e-06" ixy="0" ixz="0" iyy="2.5386e-06" iyz="0" izz="2.5386e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.018784" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008327" length="0.037568"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018784" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008327" length="0.037568"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018784"/><mass value="0.01000"/><inertia ixx="5.6456e-06" ixy="0" ixz="0" iyy="5.6456e-06" iyz="0" izz="5.6456e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008229"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008229"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3542e-07" ixy="0" ixz="0" iyy="1.3542e-07" iyz="0" izz="1.3542e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.016956 0.007469 -0.004039" rpy="-1.835926 -0.621834 1.312762"/><geometry><cylinder radius="0.008229" length="0.037927"/></geometry></visual>
    <collision><origin xyz="-0.016956 0.007469 -0.004039" rpy="-1.835926 -0.621834 1.312762"/><geometry><cylinder radius="0.008229" length="0.037927"/></geometry></collision>
    <inertial><origin xyz="-0.016956 0.007469 -0.004039"/><mass value="0.01000"/><inertia ixx="5.7538e-06" ixy="0" ixz="0" iyy="5.7538e-06" iyz="0" izz="5.7538e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.010353" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015140 0.015140 0.020706"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010353" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015140 0.015140 0.020706"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010353"/><mass value="0.01000"/><inertia ixx="4.2873e-07" ixy="0" ixz="0" iyy="4.2873e-07" iyz="0" izz="4.2873e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.008160 -0.003079 -0.001954" rpy="1.796261 0.211370 -1.161869"/><geometry><sphere radius="0.008938"/></geometry></visual>
    <collision><origin xyz="-0.008160 -0.003079 -0.001954" rpy="1.796261 0.211370 -1.161869"/><geometry><sphere radius="0.008938"/></geometry></collision>
    <inertial><origin xyz="-0.008160 -0.003079 -0.001954"/><mass value="0.01000"/><inertia ixx="3.1956e-07" ixy="0" ixz="0" iyy="3.1956e-07" iyz="0" izz="3.1956e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.580530 -0.832078 -1.409306"/><geometry><sphere radius="0.008229"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.580530 -0.832078 -1.409306"/><geometry><sphere radius="0.008229"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3542e-07" ixy="0" ixz="0" iyy="1.3542e-07" iyz="0" izz="1.3542e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.014492" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008229" length="0.028984"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014492" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008229" length="0.028984"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014492"/><mass value="0.01000"/><inertia ixx="3.3603e-06" ixy="0" ixz="0" iyy="3.3603e-06" iyz="0" izz="3.3603e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013168" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007570" length="0.026335"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013168" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007570" length="0.026335"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013168"/><mass value="0.01000"/><inertia ixx="2.7742e-06" ixy="0" ixz="0" iyy="2.7742e-06" iyz="0" izz="2.7742e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.005270 0.002423 -0.007977" rpy="-3.048203 -0.622690 2.551334"/><geometry><box size="0.013824 0.013824 0.019726"/></geometry></visual>
    <collision><origin xyz="-0.005270 0.002423 -0.007977" rpy="-3.048203 -0.622690 2.551334"/><geometry><box size="0.013824 0.013824 0.019726"/></geometry></collision>
    <inertial><origin xyz="-0.005270 0.002423 -0.007977"/><mass value="0.01000"/><inertia ixx="3.8910e-07" ixy="0" ixz="0" iyy="3.8910e-07" iyz="0" izz="3.8910e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.008333" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008333"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008333" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008333"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008333"/><mass value="0.01000"/><inertia ixx="2.7774e-07" ixy="0" ixz="0" iyy="2.7774e-07" iyz="0" izz="2.7774e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008229"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008229"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3542e-07" ixy="0" ixz="0" iyy="1.3542e-07" iyz="0" izz="1.3542e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.017139" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008229" length="0.034279"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017139" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008229" length="0.034279"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017139"/><mass value="0.01000"/><inertia ixx="4.7002e-06" ixy="0" ixz="0" iyy="4.7002e-06" iyz="0" izz="4.7002e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.016640" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007570" length="0.033280"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016640" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007570" length="0.033280"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016640"/><mass value="0.01000"/><inertia ixx="4.4302e-06" ixy="0" ixz="0" iyy="4.4302e-06" iyz="0" izz="4.4302e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.016360" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013824 0.013824 0.032720"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016360" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013824 0.013824 0.032720"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016360"/><mass value="0.01000"/><inertia ixx="1.0706e-06" ixy="0" ixz="0" iyy="1.0706e-06" iyz="0" izz="1.0706e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008229"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008229"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.3542e-07" ixy="0" ixz="0" iyy="1.3542e-07" iyz="0" izz="1.3542e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.033168" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016457 0.016457 0.066336"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.033168" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016457 0.016457 0.066336"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.033168"/><mass value="0.01000"/><inertia ixx="4.4004e-06" ixy="0" ixz="0" iyy="4.4004e-06" iyz="0" izz="4.4004e-06"/></inertial>
  </link>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.020827 -0.027035 0.040192" rpy="-0.100003 0.548629 -1.193004"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.01701" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.050384" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.037568" rpy="-1.608489 -0.269290 2.040011"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.100375 -0.063950 0.013937" rpy="-1.513884 0.307679 1.919231"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.43629" upper="0.43629" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.066527 1.106546 1.089157"/>
    <axis xyz="0.207414 0.785902 0.582527"/>
    <limit lower="-0.05615" upper="0.89381" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.033913 0.014938 -0.008078" rpy="-1.835926 -0.621834 1.312762"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06965" upper="0.92264" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.020706" rpy="-2.136160 1.150517 -0.308321"/>
    <axis xyz="0.388776 -0.897128 -0.209799"/>
    <limit lower="-0.07982" upper="0.74371" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.016321 -0.006159 -0.003907" rpy="1.796261 0.211370 -1.161869"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.105092 -0.054215 0.011271" rpy="1.250740 1.019053 -2.458708"/>
    <axis xyz="-0.890493 0.265776 0.369305"/>
    <limit lower="0.00000" upper="0.27640" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.580530 -0.832078 -1.409306"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09342" upper="0.69342" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.028984" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16583" upper="0.57032" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.026335" rpy="2.846639 0.563716 2.495427"/>
    <axis xyz="-0.674867 0.452113 0.583222"/>
    <limit lower="-0.04849" upper="0.65759" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.010540 0.004847 -0.015954" rpy="-3.048203 -0.622690 2.551334"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66464" upper="-0.06464" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.016666" rpy="2.618151 0.676456 2.915291"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.109720 -0.045017 0.006918" rpy="-1.468926 0.296194 2.070151"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.34925" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.94863" upper="0.12128" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.034279" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10040" upper="0.94501" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.033280" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04556" upper="0.03749" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.032720" rpy="2.907320 1.319446 0.445721"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.114663 -0.033903 0.008570" rpy="-1.463263 0.294237 2.089616"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.48797" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27334" upper="-0.03253" effort="2" velocity="4"/>
  </joint>
</robot>
