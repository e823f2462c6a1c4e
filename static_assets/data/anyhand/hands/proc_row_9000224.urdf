<?xml version="1.0"?>
<robot name="proc_row_9000224">
  <link name="post">
    <visual><origin xyz="0.047847 -0.016281 0.021911" rpy="1.161374 -0.040186 1.260256"/><geometry><cylinder radius="0.012215" length="0.110173"/></geometry></visual>
    <collision><origin xyz="0.047847 -0.016281 0.021911" rpy="1.161374 -0.040186 1.260256"/><geometry><cylinder radius="0.012215" length="0.110173"/></geometry></collision>
    <inertial><origin xyz="0.047847 -0.016281 0.021911"/><mass value="0.50000"/><inertia ixx="2.4276e-03" ixy="0" ixz="0" iyy="2.4276e-03" iyz="0" izz="2.4276e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.020404 0.023771 0.045104" rpy="0.521374 0.326478 1.923036"/><geometry><box size="0.062296 0.020822 0.109832"/></geometry></visual>
    <collision><origin xyz="0.020404 0.023771 0.045104" rpy="0.521374 0.326478 1.923036"/><geometry><box size="0.062296 0.020822 0.109832"/></geometry></collision>
    <inertial><origin xyz="0.020404 0.023771 0.045104"/><mass value="0.30000"/><inertia ixx="3.6189e-04" ixy="0" ixz="0" iyy="3.6189e-04" iyz="0" izz="3.6189e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.003166 -0.002403 0.018893" rpy="0.114193 0.173474 -0.062700"/><geometry><cylinder radius="0.009161" length="0.038613"/></geometry></visual>
    <collision><origin xyz="0.003166 -0.002403 0.018893" rpy="0.114193 0.173474 -0.062700"/><geometry><cylinder radius="0.009161" length="0.038613"/></geometry></collision>
    <inertial><origin xyz="0.003166 -0.002403 0.018893"/><mass value="0.01000"/><inertia ixx="5.9640e-06" ixy="0" ixz="0" iyy="5.9640e-06" iyz="0" izz="5.9640e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.018601" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008428" length="0.037202"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018601" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008428" length="0.037202"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018601"/><mass value="0.01000"/><inertia ixx="5.5360e-06" ixy="0" ixz="0" iyy="5.5360e-06" iyz="0" izz="5.5360e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.397698 0.416878 -1.833244"/><geometry><sphere radius="0.008328"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.397698 0.416878 -1.833244"/><geometry><sphere radius="0.008328"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3872e-07" ixy="0" ixz="0" iyy="1.3872e-07" iyz="0" izz="1.3872e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018749" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016657 0.016657 0.037498"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018749" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016657 0.016657 0.037498"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018749"/><mass value="0.01000"/><inertia ixx="1.4061e-06" ixy="0" ixz="0" iyy="1.4061e-06" iyz="0" izz="1.4061e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.002017 -0.014049 -0.002425" rpy="1.740995 0.106331 0.160845"/><geometry><box size="0.015324 0.015324 0.028798"/></geometry></visual>
    <collision><origin xyz="0.002017 -0.014049 -0.002425" rpy="1.740995 0.106331 0.160845"/><geometry><box size="0.015324 0.015324 0.028798"/></geometry></collision>
    <inertial><origin xyz="0.002017 -0.014049 -0.002425"/><mass value="0.01000"/><inertia ixx="8.2935e-07" ixy="0" ixz="0" iyy="8.2935e-07" iyz="0" izz="8.2935e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009808" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013992 0.013992 0.019615"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009808" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013992 0.013992 0.019615"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009808"/><mass value="0.01000"/><inertia ixx="3.8476e-07" ixy="0" ixz="0" iyy="3.8476e-07" iyz="0" izz="3.8476e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008328"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008328"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.3872e-07" ixy="0" ixz="0" iyy="1.3872e-07" iyz="0" izz="1.3872e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.022833" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008328" length="0.045666"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022833" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008328" length="0.045666"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022833"/><mass value="0.01000"/><inertia ixx="8.3416e-06" ixy="0" ixz="0" iyy="8.3416e-06" iyz="0" izz="8.3416e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.011112 -0.000651 -0.019275" rpy="-2.645331 0.174799 1.318533"/><geometry><box size="0.015324 0.015324 0.044517"/></geometry></visual>
    <collision><origin xyz="-0.011112 -0.000651 -0.019275" rpy="-2.645331 0.174799 1.318533"/><geometry><box size="0.015324 0.015324 0.044517"/></geometry></collision>
    <inertial><origin xyz="-0.011112 -0.000651 -0.019275"/><mass value="0.01000"/><inertia ixx="1.9818e-06" ixy="0" ixz="0" iyy="1.9818e-06" iyz="0" izz="1.9818e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003540" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007079"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003540" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007079"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003540"/><mass value="0.00400"/><inertia ixx="8.0182e-08" ixy="0" ixz="0" iyy="8.0182e-08" iyz="0" izz="8.0182e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.023640 0.006520 0.025266" rpy="-2.512814 0.774482 -3.020671"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.045723 -0.002825 0.018360" rpy="-2.092703 -0.373903 -1.511841"/>
    <axis xyz="0.983055 -0.061719 -0.172606"/>
    <limit lower="0.01778" upper="1.33861" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.006333 -0.004806 0.037786" rpy="0.114193 0.173474 -0.062700"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05214" upper="1.45347" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.037202" rpy="1.282134 -0.520733 -2.553248"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.049264 0.036797 0.104622" rpy="1.798533 0.886286 -0.557649"/>
    <axis xyz="0.781777 0.073889 -0.619165"/>
    <limit lower="0.00000" upper="0.25599" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="2.397698 0.416878 -1.833244"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.00701" upper="0.13943" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.037498" rpy="-1.741727 -0.140556 0.132055"/>
    <axis xyz="0.981517 0.159247 -0.106131"/>
    <limit lower="-0.10794" upper="1.25364" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.10044" offset="0.09549"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.004034 -0.028099 -0.004850" rpy="1.740995 0.106331 0.160845"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.95682" upper="-0.09828" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.66165" offset="-0.24053"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.019615" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.042812 0.067706 0.091251" rpy="0.539413 0.406570 1.973324"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.26891" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09612" upper="1.28780" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.045666" rpy="-3.107830 0.522724 1.283173"/>
    <axis xyz="-0.245792 -0.953594 0.173910"/>
    <limit lower="-1.15238" upper="-0.06987" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="-0.022225 -0.001302 -0.038550" rpy="-2.645331 0.174799 1.318533"/>
  </joint>
</robot>
