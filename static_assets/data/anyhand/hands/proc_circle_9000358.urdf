<?xml version="1.0"?>
<robot name="proc_circle_9000358">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.023331" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.060616" length="0.046663"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023331" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.060616" length="0.046663"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023331"/><mass value="0.30000"/><inertia ixx="4.4091e-04" ixy="0" ixz="0" iyy="4.4091e-04" iyz="0" izz="4.4091e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003120 0.002478 0.000353" rpy="-1.482315 0.032252 -0.896777"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003120 0.002478 0.000353" rpy="-1.482315 0.032252 -0.896777"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003120 0.002478 0.000353"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007485"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007485"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1206e-07" ixy="0" ixz="0" iyy="1.1206e-07" iyz="0" izz="1.1206e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007726 -0.040861 -0.001334" rpy="1.606039 -0.426882 -0.201466"/><geometry><box size="0.014970 0.014970 0.083213"/></geometry></visual>
    <collision><origin xyz="-0.007726 -0.040861 -0.001334" rpy="1.606039 -0.426882 -0.201466"/><geometry><box size="0.014970 0.014970 0.083213"/></geometry></collision>
    <inertial><origin xyz="-0.007726 -0.040861 -0.001334"/><mass value="0.01000"/><inertia ixx="6.9243e-06" ixy="0" ixz="0" iyy="6.9243e-06" iyz="0" izz="6.9243e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.174856 1.016341 -2.516344"/><geometry><sphere radius="0.007485"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.174856 1.016341 -2.516344"/><geometry><sphere radius="0.007485"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1206e-07" ixy="0" ixz="0" iyy="1.1206e-07" iyz="0" izz="1.1206e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.007789 -0.010872 -0.015396" rpy="-2.953072 0.694220 1.238982"/><geometry><box size="0.014970 0.014970 0.040787"/></geometry></visual>
    <collision><origin xyz="-0.007789 -0.010872 -0.015396" rpy="-2.953072 0.694220 1.238982"/><geometry><box size="0.014970 0.014970 0.040787"/></geometry></collision>
    <inertial><origin xyz="-0.007789 -0.010872 -0.015396"/><mass value="0.01000"/><inertia ixx="1.6636e-06" ixy="0" ixz="0" iyy="1.6636e-06" iyz="0" izz="1.6636e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.011500 -0.013070 -0.002784" rpy="-2.176219 1.289582 -3.006825"/><geometry><cylinder radius="0.006886" length="0.035260"/></geometry></visual>
    <collision><origin xyz="0.011500 -0.013070 -0.002784" rpy="-2.176219 1.289582 -3.006825"/><geometry><cylinder radius="0.006886" length="0.035260"/></geometry></collision>
    <inertial><origin xyz="0.011500 -0.013070 -0.002784"/><mass value="0.01000"/><inertia ixx="4.9731e-06" ixy="0" ixz="0" iyy="4.9731e-06" iyz="0" izz="4.9731e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.012016" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012016"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.012016" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012016"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.012016"/><mass value="0.01000"/><inertia ixx="5.7751e-07" ixy="0" ixz="0" iyy="5.7751e-07" iyz="0" izz="5.7751e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="1.408667 0.220779 2.913582"/><geometry><sphere radius="0.007485"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="1.408667 0.220779 2.913582"/><geometry><sphere radius="0.007485"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1206e-07" ixy="0" ixz="0" iyy="1.1206e-07" iyz="0" izz="1.1206e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.014326" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007485" length="0.028651"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014326" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007485" length="0.028651"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014326"/><mass value="0.01000"/><inertia ixx="3.2836e-06" ixy="0" ixz="0" iyy="3.2836e-06" iyz="0" izz="3.2836e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012449" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006886" length="0.024897"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012449" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.006886" length="0.024897"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012449"/><mass value="0.01000"/><inertia ixx="2.4795e-06" ixy="0" ixz="0" iyy="2.4795e-06" iyz="0" izz="2.4795e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.007887 -0.005958 -0.005859" rpy="-2.423698 -0.827112 -1.517539"/><geometry><cylinder radius="0.006288" length="0.022982"/></geometry></visual>
    <collision><origin xyz="0.007887 -0.005958 -0.005859" rpy="-2.423698 -0.827112 -1.517539"/><geometry><cylinder radius="0.006288" length="0.022982"/></geometry></collision>
    <inertial><origin xyz="0.007887 -0.005958 -0.005859"/><mass value="0.01000"/><inertia ixx="2.1127e-06" ixy="0" ixz="0" iyy="2.1127e-06" iyz="0" izz="2.1127e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.005243" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.011377 0.011377 0.010486"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005243" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.011377 0.011377 0.010486"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005243"/><mass value="0.01000"/><inertia ixx="1.2945e-07" ixy="0" ixz="0" iyy="1.2945e-07" iyz="0" izz="1.2945e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007485"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007485"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1206e-07" ixy="0" ixz="0" iyy="1.1206e-07" iyz="0" izz="1.1206e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.019347 0.010997 0.010393" rpy="-0.271392 1.116064 0.216501"/><geometry><cylinder radius="0.007485" length="0.049122"/></geometry></visual>
    <collision><origin xyz="0.019347 0.010997 0.010393" rpy="-0.271392 1.116064 0.216501"/><geometry><cylinder radius="0.007485" length="0.049122"/></geometry></collision>
    <inertial><origin xyz="0.019347 0.010997 0.010393"/><mass value="0.01000"/><inertia ixx="9.6519e-06" ixy="0" ixz="0" iyy="9.6519e-06" iyz="0" izz="9.6519e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.008334 -0.009261 0.001691" rpy="1.379083 0.787180 0.596175"/><geometry><sphere radius="0.012573"/></geometry></visual>
    <collision><origin xyz="0.008334 -0.009261 0.001691" rpy="1.379083 0.787180 0.596175"/><geometry><sphere radius="0.012573"/></geometry></collision>
    <inertial><origin xyz="0.008334 -0.009261 0.001691"/><mass value="0.01000"/><inertia ixx="6.3232e-07" ixy="0" ixz="0" iyy="6.3232e-07" iyz="0" izz="6.3232e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.712416 0.894732 -1.649176"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.010032 0.046051 0.056148" rpy="-0.164423 -0.000000 0.214490"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.32860" upper="0.32860" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.603443 0.186772 -0.433180"/>
    <axis xyz="0.891850 -0.182149 0.414035"/>
    <limit lower="-0.47482" upper="1.61061" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.015452 -0.081722 -0.002669" rpy="2.284274 0.952719 2.185422"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.044011 -0.016862 0.056148" rpy="1.285951 0.897007 -0.387560"/>
    <axis xyz="-0.805881 0.556171 0.203051"/>
    <limit lower="0.00000" upper="0.24504" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.240890 -0.142220 -1.737344"/>
    <axis xyz="0.250363 0.726631 -0.639786"/>
    <limit lower="-0.28730" upper="1.00625" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.015577 -0.021745 -0.030792" rpy="0.565868 0.431481 -1.222021"/>
    <axis xyz="0.275006 0.037288 0.960719"/>
    <limit lower="-0.95368" upper="0.05956" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.022999 -0.026140 -0.005569" rpy="-2.176219 1.289582 -3.006825"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.01802" upper="1.03234" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.018645 -0.043286 0.056148" rpy="1.528920 -0.218645 0.636786"/>
    <axis xyz="-0.188641 -0.969334 -0.157502"/>
    <limit lower="0.00000" upper="0.39414" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.408667 0.220779 2.913582"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.41901" upper="0.58539" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.028651" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93943" upper="0.11532" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.024897" rpy="-2.347815 -0.756494 -1.521221"/>
    <axis xyz="-0.036039 0.676044 -0.735980"/>
    <limit lower="-0.84711" upper="0.15290" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.015774 -0.011917 -0.011719" rpy="-2.423698 -0.827112 -1.517539"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85207" upper="0.01771" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.010486" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.046503 0.007664 0.056148" rpy="-0.128354 -0.000000 -1.407468"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.23097" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.813626 -0.907077 -0.800540"/>
    <axis xyz="-0.428968 -0.094351 0.898379"/>
    <limit lower="-1.15567" upper="0.18004" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.038694 0.021994 0.020786" rpy="-0.874851 0.304048 0.936300"/>
    <axis xyz="0.584080 0.396319 -0.708366"/>
    <limit lower="-0.30128" upper="1.04726" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.93473" offset="-0.08299"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0.016669 -0.018521 0.003382" rpy="1.379083 0.787180 0.596175"/>
  </joint>
</robot>
