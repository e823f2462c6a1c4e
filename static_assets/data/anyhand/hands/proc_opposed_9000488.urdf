<?xml version="1.0"?>
<robot name="proc_opposed_9000488">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.019456" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.053753 0.084635 0.038912"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019456" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.053753 0.084635 0.038912"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019456"/><mass value="0.30000"/><inertia ixx="2.1489e-04" ixy="0" ixz="0" iyy="2.1489e-04" iyz="0" izz="2.1489e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.009260 0.001682 0.009291" rpy="0.755540 -0.264903 -1.479428"/><geometry><box size="0.019256 0.019256 0.026450"/></geometry></visual>
    <collision><origin xyz="-0.009260 0.001682 0.009291" rpy="0.755540 -0.264903 -1.479428"/><geometry><box size="0.019256 0.019256 0.026450"/></geometry></collision>
    <inertial><origin xyz="-0.009260 0.001682 0.009291"/><mass value="0.01000"/><inertia ixx="6.9961e-07" ixy="0" ixz="0" iyy="6.9961e-07" iyz="0" izz="6.9961e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011352" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017715 0.017715 0.022704"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011352" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017715 0.017715 0.022704"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011352"/><mass value="0.01000"/><inertia ixx="5.1548e-07" ixy="0" ixz="0" iyy="5.1548e-07" iyz="0" izz="5.1548e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.003451 0.007529 0.004604" rpy="0.942836 0.596906 2.324291"/><geometry><box size="0.016175 0.016175 0.018952"/></geometry></visual>
    <collision><origin xyz="0.003451 0.007529 0.004604" rpy="0.942836 0.596906 2.324291"/><geometry><box size="0.016175 0.016175 0.018952"/></geometry></collision>
    <inertial><origin xyz="0.003451 0.007529 0.004604"/><mass value="0.01000"/><inertia ixx="3.5918e-07" ixy="0" ixz="0" iyy="3.5918e-07" iyz="0" izz="3.5918e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.002750" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007317"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002750" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007317"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002750"/><mass value="0.01000"/><inertia ixx="2.1416e-07" ixy="0" ixz="0" iyy="2.1416e-07" iyz="0" izz="2.1416e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.014365" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009628" length="0.028730"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014365" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009628" length="0.028730"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014365"/><mass value="0.01000"/><inertia ixx="3.3016e-06" ixy="0" ixz="0" iyy="3.3016e-06" iyz="0" izz="3.3016e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.008937" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017715 0.017715 0.017875"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008937" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017715 0.017715 0.017875"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008937"/><mass value="0.01000"/><inertia ixx="3.1950e-07" ixy="0" ixz="0" iyy="3.1950e-07" iyz="0" izz="3.1950e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.007028" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008087" length="0.014055"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007028" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008087" length="0.014055"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007028"/><mass value="0.01000"/><inertia ixx="7.9020e-07" ixy="0" ixz="0" iyy="7.9020e-07" iyz="0" izz="7.9020e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.005218" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007317" length="0.010437"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005218" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007317" length="0.010437"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005218"/><mass value="0.01000"/><inertia ixx="4.3569e-07" ixy="0" ixz="0" iyy="4.3569e-07" iyz="0" izz="4.3569e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.004032 -0.000602 -0.000349" rpy="-1.697581 -0.829829 1.812663"/><geometry><sphere radius="0.008184"/></geometry></visual>
    <collision><origin xyz="-0.004032 -0.000602 -0.000349" rpy="-1.697581 -0.829829 1.812663"/><geometry><sphere radius="0.008184"/></geometry></collision>
    <inertial><origin xyz="-0.004032 -0.000602 -0.000349"/><mass value="0.00400"/><inertia ixx="1.0716e-07" ixy="0" ixz="0" iyy="1.0716e-07" iyz="0" izz="1.0716e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.007929 -0.007200 0.003173" rpy="-1.000366 1.016852 2.807574"/><geometry><box size="0.019256 0.019256 0.022341"/></geometry></visual>
    <collision><origin xyz="-0.007929 -0.007200 0.003173" rpy="-1.000366 1.016852 2.807574"/><geometry><box size="0.019256 0.019256 0.022341"/></geometry></collision>
    <inertial><origin xyz="-0.007929 -0.007200 0.003173"/><mass value="0.01000"/><inertia ixx="4.9910e-07" ixy="0" ixz="0" iyy="4.9910e-07" iyz="0" izz="4.9910e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.002165 -0.008372 0.005846" rpy="-0.872543 -0.513307 3.003733"/><geometry><cylinder radius="0.008858" length="0.020876"/></geometry></visual>
    <collision><origin xyz="0.002165 -0.008372 0.005846" rpy="-0.872543 -0.513307 3.003733"/><geometry><cylinder radius="0.008858" length="0.020876"/></geometry></collision>
    <inertial><origin xyz="0.002165 -0.008372 0.005846"/><mass value="0.01000"/><inertia ixx="1.7433e-06" ixy="0" ixz="0" iyy="1.7433e-06" iyz="0" izz="1.7433e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.001928 0.007880 0.000878" rpy="0.935743 -1.388380 -2.754455"/><geometry><box size="0.016175 0.016175 0.016319"/></geometry></visual>
    <collision><origin xyz="0.001928 0.007880 0.000878" rpy="0.935743 -1.388380 -2.754455"/><geometry><box size="0.016175 0.016175 0.016319"/></geometry></collision>
    <inertial><origin xyz="0.001928 0.007880 0.000878"/><mass value="0.01000"/><inertia ixx="2.6631e-07" ixy="0" ixz="0" iyy="2.6631e-07" iyz="0" izz="2.6631e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.005753" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007317" length="0.011506"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005753" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007317" length="0.011506"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005753"/><mass value="0.01000"/><inertia ixx="5.2954e-07" ixy="0" ixz="0" iyy="5.2954e-07" iyz="0" izz="5.2954e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.016681" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009628" length="0.033362"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016681" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009628" length="0.033362"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016681"/><mass value="0.01000"/><inertia ixx="4.4520e-06" ixy="0" ixz="0" iyy="4.4520e-06" iyz="0" izz="4.4520e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 -0.000000 0.015710" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008858" length="0.031420"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.015710" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008858" length="0.031420"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.015710"/><mass value="0.01000"/><inertia ixx="3.9490e-06" ixy="0" ixz="0" iyy="3.9490e-06" iyz="0" izz="3.9490e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.013730" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008087" length="0.027460"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013730" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008087" length="0.027460"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013730"/><mass value="0.01000"/><inertia ixx="3.0163e-06" ixy="0" ixz="0" iyy="3.0163e-06" iyz="0" izz="3.0163e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 0.000000 0.007529" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007317" length="0.015058"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007529" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007317" length="0.015058"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007529"/><mass value="0.01000"/><inertia ixx="9.0696e-07" ixy="0" ixz="0" iyy="9.0696e-07" iyz="0" izz="9.0696e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.013249 0.028690 0.050540" rpy="0.124848 1.009649 1.404557"/>
    <axis xyz="-0.088059 0.961092 -0.261815"/>
    <limit lower="-0.61547" upper="0.21234" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.018521 0.003365 0.018581" rpy="0.755540 -0.264903 -1.479428"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91398" upper="-0.05069" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.92206" offset="-0.29649"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.022704" rpy="1.021901 -0.372812 -2.223857"/>
    <axis xyz="-0.565880 0.603191 -0.562086"/>
    <limit lower="-0.25703" upper="0.36854" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.63488" offset="-0.07221"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.006903 0.015057 0.009209" rpy="0.942836 0.596906 2.324291"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.96497" upper="-0.12909" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.88895" offset="-0.36785"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.005500" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.013249 0.028690 0.050540" rpy="-0.095943 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.34580" upper="0.65624" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.028730" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66689" upper="0.12936" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.017875" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19509" upper="0.64402" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.014055" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.58494" upper="0.01506" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.000000 0.000000 0.010437" rpy="-2.096794 1.399972 -2.827407"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.013249 -0.028690 0.050540" rpy="-0.891957 0.931321 -0.586712"/>
    <axis xyz="-0.496973 0.172460 -0.850456"/>
    <limit lower="-0.32219" upper="0.93297" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.015857 -0.014401 0.006346" rpy="-1.089312 -1.491057 0.867951"/>
    <axis xyz="0.862860 -0.119713 -0.491061"/>
    <limit lower="-1.24182" upper="0.32765" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.17074" offset="-0.09955"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.004331 -0.016745 0.011691" rpy="0.986698 0.629536 -1.881559"/>
    <axis xyz="-0.167981 -0.068488 0.983408"/>
    <limit lower="-0.15168" upper="1.35952" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.12432" offset="0.26056"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.003856 0.015759 0.001756" rpy="0.935743 -1.388380 -2.754455"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24254" upper="1.34243" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.18309" offset="0.18864"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.011506" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.013249 -0.028690 0.050540" rpy="-0.126383 -0.000000 3.141593"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.57962" upper="0.30570" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.033362" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67864" upper="0.37761" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.08011" offset="-0.00258"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.031420" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02916" upper="0.77514" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.72966" offset="0.30222"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.027460" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01199" upper="0.96452" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.96296" offset="0.35637"/>
  </joint>
</robot>
