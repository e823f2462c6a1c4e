<?xml version="1.0"?>
<robot name="proc_row_9000470">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.103496" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016775" length="0.206993"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.103496" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016775" length="0.206993"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.103496"/><mass value="0.50000"/><inertia ixx="8.5692e-03" ixy="0" ixz="0" iyy="8.5692e-03" iyz="0" izz="8.5692e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.052736" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.096557 0.032640 0.105472"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052736" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.096557 0.032640 0.105472"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052736"/><mass value="0.30000"/><inertia ixx="3.3373e-04" ixy="0" ixz="0" iyy="3.3373e-04" iyz="0" izz="3.3373e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 -0.000000 -0.000000" rpy="0.274079 0.127651 2.674012"/><geometry><sphere radius="0.008453"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 -0.000000" rpy="0.274079 0.127651 2.674012"/><geometry><sphere radius="0.008453"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.4292e-07" ixy="0" ixz="0" iyy="1.4292e-07" iyz="0" izz="1.4292e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.024492" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008453" length="0.048985"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024492" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008453" length="0.048985"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024492"/><mass value="0.01000"/><inertia ixx="9.5980e-06" ixy="0" ixz="0" iyy="9.5980e-06" iyz="0" izz="9.5980e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.014582" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007777" length="0.029164"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014582" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007777" length="0.029164"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014582"/><mass value="0.01000"/><inertia ixx="3.4022e-06" ixy="0" ixz="0" iyy="3.4022e-06" iyz="0" izz="3.4022e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.023688 0.010944 -0.008586" rpy="-2.262759 1.058850 -1.763593"/><geometry><box size="0.015370 0.015370 0.054941"/></geometry></visual>
    <collision><origin xyz="0.023688 0.010944 -0.008586" rpy="-2.262759 1.058850 -1.763593"/><geometry><box size="0.015370 0.015370 0.054941"/></geometry></collision>
    <inertial><origin xyz="0.023688 0.010944 -0.008586"/><mass value="0.01000"/><inertia ixx="3.0185e-06" ixy="0" ixz="0" iyy="3.0185e-06" iyz="0" izz="3.0185e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.013857 -0.008974 0.007572" rpy="-1.022223 0.644444 -1.793610"/><geometry><box size="0.014140 0.014140 0.036326"/></geometry></visual>
    <collision><origin xyz="0.013857 -0.008974 0.007572" rpy="-1.022223 0.644444 -1.793610"/><geometry><box size="0.014140 0.014140 0.036326"/></geometry></collision>
    <inertial><origin xyz="0.013857 -0.008974 0.007572"/><mass value="0.01000"/><inertia ixx="1.3196e-06" ixy="0" ixz="0" iyy="1.3196e-06" iyz="0" izz="1.3196e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007180" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007180"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007180" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007180"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007180"/><mass value="0.01000"/><inertia ixx="2.0623e-07" ixy="0" ixz="0" iyy="2.0623e-07" iyz="0" izz="2.0623e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.018624" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007685" length="0.037248"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018624" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007685" length="0.037248"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018624"/><mass value="0.01000"/><inertia ixx="5.5495e-06" ixy="0" ixz="0" iyy="5.5495e-06" iyz="0" izz="5.5495e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012291" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007070" length="0.024582"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012291" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007070" length="0.024582"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012291"/><mass value="0.01000"/><inertia ixx="2.4170e-06" ixy="0" ixz="0" iyy="2.4170e-06" iyz="0" izz="2.4170e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.001932 0.004040 -0.004927" rpy="2.947258 -0.716358 1.415892"/><geometry><cylinder radius="0.006455" length="0.013317"/></geometry></visual>
    <collision><origin xyz="0.001932 0.004040 -0.004927" rpy="2.947258 -0.716358 1.415892"/><geometry><cylinder radius="0.006455" length="0.013317"/></geometry></collision>
    <inertial><origin xyz="0.001932 0.004040 -0.004927"/><mass value="0.01000"/><inertia ixx="7.0939e-07" ixy="0" ixz="0" iyy="7.0939e-07" iyz="0" izz="7.0939e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.001403 0.002935 -0.000289" rpy="1.794035 -1.160069 -2.901059"/><geometry><sphere radius="0.006532"/></geometry></visual>
    <collision><origin xyz="-0.001403 0.002935 -0.000289" rpy="1.794035 -1.160069 -2.901059"/><geometry><sphere radius="0.006532"/></geometry></collision>
    <inertial><origin xyz="-0.001403 0.002935 -0.000289"/><mass value="0.00400"/><inertia ixx="6.8271e-08" ixy="0" ixz="0" iyy="6.8271e-08" iyz="0" izz="6.8271e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.026303" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015370 0.015370 0.052606"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.026303" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015370 0.015370 0.052606"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.026303"/><mass value="0.01000"/><inertia ixx="2.7673e-06" ixy="0" ixz="0" iyy="2.7673e-06" iyz="0" izz="2.7673e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.012475 -0.011378 -0.011157" rpy="2.483137 0.799588 1.578810"/><geometry><box size="0.014140 0.014140 0.040475"/></geometry></visual>
    <collision><origin xyz="0.012475 -0.011378 -0.011157" rpy="2.483137 0.799588 1.578810"/><geometry><box size="0.014140 0.014140 0.040475"/></geometry></collision>
    <inertial><origin xyz="0.012475 -0.011378 -0.011157"/><mass value="0.01000"/><inertia ixx="1.6383e-06" ixy="0" ixz="0" iyy="1.6383e-06" iyz="0" izz="1.6383e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.031150" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015370 0.015370 0.062300"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.031150" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015370 0.015370 0.062300"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.031150"/><mass value="0.01000"/><inertia ixx="3.8813e-06" ixy="0" ixz="0" iyy="3.8813e-06" iyz="0" izz="3.8813e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017284" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014140 0.014140 0.034568"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017284" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014140 0.014140 0.034568"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017284"/><mass value="0.01000"/><inertia ixx="1.1950e-06" ixy="0" ixz="0" iyy="1.1950e-06" iyz="0" izz="1.1950e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.031642 -0.018320" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.044515 -0.032445 0.032380" rpy="1.878819 -0.483253 -0.981941"/>
    <axis xyz="-0.464662 -0.843812 0.268458"/>
    <limit lower="-1.13768" upper="1.13768" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="0.274079 0.127651 2.674012"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.048985" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.032934 -0.004784 0.115157" rpy="2.397161 -1.018057 -1.895362"/>
    <axis xyz="-0.093862 -0.480799 -0.871793"/>
    <limit lower="-0.02418" upper="0.76272" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.047376 0.021889 -0.017173" rpy="0.813979 0.324705 1.175407"/>
    <axis xyz="0.176655 0.779672 0.600754"/>
    <limit lower="-0.78720" upper="0.12311" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.027715 -0.017948 0.015144" rpy="-1.022223 0.644444 -1.793610"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04994" upper="0.79579" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-0.81921" offset="0.10091"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.014361" rpy="0.396955 -0.079294 1.905075"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.010978 0.000989 0.115157" rpy="0.000000 -0.027849 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.08924" upper="0.80424" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.037248" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03939" upper="-0.01963" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.024582" rpy="2.454800 -0.294442 1.448899"/>
    <axis xyz="0.116363 0.745171 0.656642"/>
    <limit lower="0.04994" upper="1.19947" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.003865 0.008081 -0.009855" rpy="-0.742995 -0.182965 -0.908121"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.010978 -0.008573 0.115157" rpy="0.000000 0.013505 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00891" upper="1.26880" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.052606" rpy="-2.346361 -0.664190 1.577890"/>
    <axis xyz="0.005586 -0.696980 0.717069"/>
    <limit lower="-1.16818" upper="-0.05593" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.80344" offset="-0.09877"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.024950 -0.022757 -0.022313" rpy="-1.840773 0.238144 2.541511"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.032934 -0.000026 0.115157" rpy="0.000000 -0.098529 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13431" upper="1.46835" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.062300" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.79586" upper="0.18148" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-1.17139" offset="-0.02585"/>
  </joint>
</robot>
