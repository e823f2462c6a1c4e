<?xml version="1.0"?>
<robot name="proc_row_9000306">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.023764 -0.023737 0.027840" rpy="0.824872 -0.347235 -0.481318"/><geometry><box size="0.070059 0.020907 0.087251"/></geometry></visual>
    <collision><origin xyz="-0.023764 -0.023737 0.027840" rpy="0.824872 -0.347235 -0.481318"/><geometry><box size="0.070059 0.020907 0.087251"/></geometry></collision>
    <inertial><origin xyz="-0.023764 -0.023737 0.027840"/><mass value="0.30000"/><inertia ixx="2.2838e-04" ixy="0" ixz="0" iyy="2.2838e-04" iyz="0" izz="2.2838e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007176"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007176"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0300e-07" ixy="0" ixz="0" iyy="1.0300e-07" iyz="0" izz="1.0300e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.013611" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014352 0.014352 0.027222"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013611" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014352 0.014352 0.027222"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013611"/><mass value="0.01000"/><inertia ixx="7.4105e-07" ixy="0" ixz="0" iyy="7.4105e-07" iyz="0" izz="7.4105e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.011580" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006602" length="0.023161"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011580" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006602" length="0.023161"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011580"/><mass value="0.01000"/><inertia ixx="2.1456e-06" ixy="0" ixz="0" iyy="2.1456e-06" iyz="0" izz="2.1456e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.006342" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006028" length="0.012685"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006342" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006028" length="0.012685"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006342"/><mass value="0.01000"/><inertia ixx="6.4360e-07" ixy="0" ixz="0" iyy="6.4360e-07" iyz="0" izz="6.4360e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.575432 -0.596777 -0.566379"/><geometry><sphere radius="0.006524"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.575432 -0.596777 -0.566379"/><geometry><sphere radius="0.006524"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5122e-08" ixy="0" ixz="0" iyy="8.5122e-08" iyz="0" izz="8.5122e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.019280 -0.009387 0.011553" rpy="0.626144 0.945493 0.275289"/><geometry><box size="0.013048 0.013048 0.048715"/></geometry></visual>
    <collision><origin xyz="0.019280 -0.009387 0.011553" rpy="0.626144 0.945493 0.275289"/><geometry><box size="0.013048 0.013048 0.048715"/></geometry></collision>
    <inertial><origin xyz="0.019280 -0.009387 0.011553"/><mass value="0.01000"/><inertia ixx="2.3731e-06" ixy="0" ixz="0" iyy="2.3731e-06" iyz="0" izz="2.3731e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.018893" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012004 0.012004 0.037786"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018893" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012004 0.012004 0.037786"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018893"/><mass value="0.01000"/><inertia ixx="1.4278e-06" ixy="0" ixz="0" iyy="1.4278e-06" iyz="0" izz="1.4278e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.007796 -0.006835 -0.000425" rpy="1.631734 -0.833936 -0.896141"/><geometry><sphere radius="0.010377"/></geometry></visual>
    <collision><origin xyz="-0.007796 -0.006835 -0.000425" rpy="1.631734 -0.833936 -0.896141"/><geometry><sphere radius="0.010377"/></geometry></collision>
    <inertial><origin xyz="-0.007796 -0.006835 -0.000425"/><mass value="0.01000"/><inertia ixx="4.3072e-07" ixy="0" ixz="0" iyy="4.3072e-07" iyz="0" izz="4.3072e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="1.725443 0.457138 0.858926"/><geometry><sphere radius="0.006524"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="1.725443 0.457138 0.858926"/><geometry><sphere radius="0.006524"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5122e-08" ixy="0" ixz="0" iyy="8.5122e-08" iyz="0" izz="8.5122e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.012725" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013048 0.013048 0.025450"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012725" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013048 0.013048 0.025450"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012725"/><mass value="0.01000"/><inertia ixx="6.4771e-07" ixy="0" ixz="0" iyy="6.4771e-07" iyz="0" izz="6.4771e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010152" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012004 0.012004 0.020304"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010152" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012004 0.012004 0.020304"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010152"/><mass value="0.01000"/><inertia ixx="4.1226e-07" ixy="0" ixz="0" iyy="4.1226e-07" iyz="0" izz="4.1226e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.002968 -0.007495 0.000911" rpy="1.048385 -1.343730 0.134165"/><geometry><cylinder radius="0.005480" length="0.016226"/></geometry></visual>
    <collision><origin xyz="-0.002968 -0.007495 0.000911" rpy="1.048385 -1.343730 0.134165"/><geometry><cylinder radius="0.005480" length="0.016226"/></geometry></collision>
    <inertial><origin xyz="-0.002968 -0.007495 0.000911"/><mass value="0.01000"/><inertia ixx="1.0532e-06" ixy="0" ixz="0" iyy="1.0532e-06" iyz="0" izz="1.0532e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.002176 0.000642 -0.001594" rpy="-2.209634 0.268316 -1.478483"/><geometry><sphere radius="0.005545"/></geometry></visual>
    <collision><origin xyz="0.002176 0.000642 -0.001594" rpy="-2.209634 0.268316 -1.478483"/><geometry><sphere radius="0.005545"/></geometry></collision>
    <inertial><origin xyz="0.002176 0.000642 -0.001594"/><mass value="0.00400"/><inertia ixx="4.9200e-08" ixy="0" ixz="0" iyy="4.9200e-08" iyz="0" izz="4.9200e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.346267 -0.130593 -1.782715"/><geometry><sphere radius="0.006524"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.346267 -0.130593 -1.782715"/><geometry><sphere radius="0.006524"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5122e-08" ixy="0" ixz="0" iyy="8.5122e-08" iyz="0" izz="8.5122e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.012769" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006524" length="0.025538"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012769" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006524" length="0.025538"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012769"/><mass value="0.01000"/><inertia ixx="2.6088e-06" ixy="0" ixz="0" iyy="2.6088e-06" iyz="0" izz="2.6088e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.004778 0.005402 -0.010414" rpy="3.070308 0.602028 -0.972065"/><geometry><box size="0.012004 0.012004 0.025334"/></geometry></visual>
    <collision><origin xyz="-0.004778 0.005402 -0.010414" rpy="3.070308 0.602028 -0.972065"/><geometry><box size="0.012004 0.012004 0.025334"/></geometry></collision>
    <inertial><origin xyz="-0.004778 0.005402 -0.010414"/><mass value="0.01000"/><inertia ixx="6.4184e-07" ixy="0" ixz="0" iyy="6.4184e-07" iyz="0" izz="6.4184e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010502" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010960 0.010960 0.021003"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010502" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010960 0.010960 0.021003"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010502"/><mass value="0.01000"/><inertia ixx="4.4114e-07" ixy="0" ixz="0" iyy="4.4114e-07" iyz="0" izz="4.4114e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="-0.000000 0.000000 0.002773" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005545"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002773" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005545"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002773"/><mass value="0.00400"/><inertia ixx="4.9200e-08" ixy="0" ixz="0" iyy="4.9200e-08" iyz="0" izz="4.9200e-08"/></inertial>
  </link>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-1.305691 1.202460 -1.273483"/><geometry><sphere radius="0.006524"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-1.305691 1.202460 -1.273483"/><geometry><sphere radius="0.006524"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5122e-08" ixy="0" ixz="0" iyy="8.5122e-08" iyz="0" izz="8.5122e-08"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.008260 -0.008869 0.012422" rpy="-0.723498 0.301192 -2.067739"/><geometry><box size="0.013048 0.013048 0.034709"/></geometry></visual>
    <collision><origin xyz="0.008260 -0.008869 0.012422" rpy="-0.723498 0.301192 -2.067739"/><geometry><box size="0.013048 0.013048 0.034709"/></geometry></collision>
    <inertial><origin xyz="0.008260 -0.008869 0.012422"/><mass value="0.01000"/><inertia ixx="1.2047e-06" ixy="0" ixz="0" iyy="1.2047e-06" iyz="0" izz="1.2047e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.012847" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006002" length="0.025694"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012847" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006002" length="0.025694"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012847"/><mass value="0.01000"/><inertia ixx="2.6407e-06" ixy="0" ixz="0" iyy="2.6407e-06" iyz="0" izz="2.6407e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.010759" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010960 0.010960 0.021518"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010759" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010960 0.010960 0.021518"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010759"/><mass value="0.01000"/><inertia ixx="4.6303e-07" ixy="0" ixz="0" iyy="4.6303e-07" iyz="0" izz="4.6303e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 0.000000 0.005938" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.009916 0.009916 0.011876"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005938" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.009916 0.009916 0.011876"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005938"/><mass value="0.01000"/><inertia ixx="1.4103e-07" ixy="0" ixz="0" iyy="1.4103e-07" iyz="0" izz="1.4103e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.034635 -0.037763 -0.091316" rpy="0.350291 -0.533608 -2.189501"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.013290 -0.006744 0.023923" rpy="-0.745924 -0.347235 -0.481318"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.032374 0.008025 -0.033645" rpy="3.141593 -1.206657 3.141593"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.97537" upper="0.97537" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93125" upper="0.10942" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.027222" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02493" upper="1.05895" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.023161" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.06461" upper="1.20409" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.012685" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.022055 -0.069600 -0.012504" rpy="-2.040573 0.199810 -0.751324"/>
    <axis xyz="-0.198483 -0.873929 -0.443681"/>
    <limit lower="-0.34127" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-3.093879 0.348134 -0.325153"/>
    <axis xyz="0.563303 0.159111 -0.810786"/>
    <limit lower="-0.08630" upper="0.97158" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.038559 -0.018774 0.023105" rpy="0.626144 0.945493 0.275289"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00570" upper="0.71140" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.037786" rpy="-1.632844 0.850032 -0.881503"/>
    <axis xyz="-0.419729 0.524753 -0.740582"/>
    <limit lower="-0.85953" upper="0.07510" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.015592 -0.013670 -0.000849" rpy="1.631734 -0.833936 -0.896141"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.007352 -0.069600 -0.014378" rpy="0.253375 -0.413171 -0.876493"/>
    <axis xyz="-0.401516 -0.229579 -0.886611"/>
    <limit lower="-0.36155" upper="0.36155" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.725443 0.457138 0.858926"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.17961" upper="-0.04342" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.025450" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89029" upper="0.08474" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.77014" offset="0.06818"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.020304" rpy="-1.449804 0.374571 -1.328721"/>
    <axis xyz="0.223097 0.030113 0.974331"/>
    <limit lower="0.12778" upper="0.92201" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.61101" offset="0.15126"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="-0.005937 -0.014991 0.001823" rpy="-2.065328 -0.055127 -1.279388"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.007352 -0.069600 -0.009210" rpy="3.062191 0.780945 -1.828913"/>
    <axis xyz="-0.703951 0.056336 -0.708011"/>
    <limit lower="-0.34026" upper="0.34026" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.346267 -0.130593 -1.782715"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14687" upper="1.23828" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.025538" rpy="2.663045 0.386767 -1.045398"/>
    <axis xyz="0.464509 -0.680822 -0.566315"/>
    <limit lower="0.08299" upper="0.89559" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.009556 0.010805 -0.020827" rpy="3.070308 0.602028 -0.972065"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.92018" upper="0.08323" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_pad"/>
    <origin xyz="-0.000000 0.000000 0.021003" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.022055 -0.069600 -0.011072" rpy="1.925716 0.013240 -1.398326"/>
    <axis xyz="-0.013240 0.937592 -0.347485"/>
    <limit lower="-0.36632" upper="0.36632" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.956234 -0.209705 1.132328"/>
    <axis xyz="-0.455279 -0.839473 -0.296659"/>
    <limit lower="0.04571" upper="0.67159" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.016519 -0.017738 0.024843" rpy="-0.723498 0.301192 -2.067739"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65147" upper="-0.05147" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.025694" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66040" upper="0.14851" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 0.000000 0.021518" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.71787" upper="0.10969" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.011876" rpy="-0.349236 -1.363562 -1.593702"/>
  </joint>
</robot>
