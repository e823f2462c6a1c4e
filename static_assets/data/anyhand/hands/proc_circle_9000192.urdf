<?xml version="1.0"?>
<robot name="proc_circle_9000192">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.085047" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022536" length="0.170093"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.085047" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022536" length="0.170093"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.085047"/><mass value="0.50000"/><inertia ixx="5.7864e-03" ixy="0" ixz="0" iyy="5.7864e-03" iyz="0" izz="5.7864e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.024329" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.122501 0.122501 0.048658"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024329" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.122501 0.122501 0.048658"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024329"/><mass value="0.30000"/><inertia ixx="4.5020e-04" ixy="0" ixz="0" iyy="4.5020e-04" iyz="0" izz="4.5020e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.016418" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.021097 0.021097 0.032837"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.016418" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.021097 0.021097 0.032837"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.016418"/><mass value="0.01000"/><inertia ixx="1.0782e-06" ixy="0" ixz="0" iyy="1.0782e-06" iyz="0" izz="1.0782e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.006099 -0.008441 0.004484" rpy="0.807366 0.961868 -0.039831"/><geometry><cylinder radius="0.009704" length="0.022677"/></geometry></visual>
    <collision><origin xyz="0.006099 -0.008441 0.004484" rpy="0.807366 0.961868 -0.039831"/><geometry><cylinder radius="0.009704" length="0.022677"/></geometry></collision>
    <inertial><origin xyz="0.006099 -0.008441 0.004484"/><mass value="0.01000"/><inertia ixx="2.0569e-06" ixy="0" ixz="0" iyy="2.0569e-06" iyz="0" izz="2.0569e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.003148 -0.008250 -0.000422" rpy="-2.101309 1.476297 2.248439"/><geometry><box size="0.017721 0.017721 0.017680"/></geometry></visual>
    <collision><origin xyz="-0.003148 -0.008250 -0.000422" rpy="-2.101309 1.476297 2.248439"/><geometry><box size="0.017721 0.017721 0.017680"/></geometry></collision>
    <inertial><origin xyz="-0.003148 -0.008250 -0.000422"/><mass value="0.01000"/><inertia ixx="3.1404e-07" ixy="0" ixz="0" iyy="3.1404e-07" iyz="0" izz="3.1404e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.002373 0.002716 -0.002408" rpy="2.190028 0.295332 -2.219013"/><geometry><sphere radius="0.008017"/></geometry></visual>
    <collision><origin xyz="-0.002373 0.002716 -0.002408" rpy="2.190028 0.295332 -2.219013"/><geometry><sphere radius="0.008017"/></geometry></collision>
    <inertial><origin xyz="-0.002373 0.002716 -0.002408"/><mass value="0.01000"/><inertia ixx="2.5707e-07" ixy="0" ixz="0" iyy="2.5707e-07" iyz="0" izz="2.5707e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.001409 0.003528 0.002381" rpy="-0.999454 -0.189743 0.259240"/><geometry><sphere radius="0.008966"/></geometry></visual>
    <collision><origin xyz="-0.001409 0.003528 0.002381" rpy="-0.999454 -0.189743 0.259240"/><geometry><sphere radius="0.008966"/></geometry></collision>
    <inertial><origin xyz="-0.001409 0.003528 0.002381"/><mass value="0.00400"/><inertia ixx="1.2862e-07" ixy="0" ixz="0" iyy="1.2862e-07" iyz="0" izz="1.2862e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.013255 0.002346 0.006458" rpy="0.723818 0.955360 -2.491803"/><geometry><box size="0.021097 0.021097 0.029859"/></geometry></visual>
    <collision><origin xyz="-0.013255 0.002346 0.006458" rpy="0.723818 0.955360 -2.491803"/><geometry><box size="0.021097 0.021097 0.029859"/></geometry></collision>
    <inertial><origin xyz="-0.013255 0.002346 0.006458"/><mass value="0.01000"/><inertia ixx="8.9158e-07" ixy="0" ixz="0" iyy="8.9158e-07" iyz="0" izz="8.9158e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.005729 0.006876 -0.010306" rpy="2.457866 0.228873 2.718531"/><geometry><box size="0.019409 0.019409 0.027299"/></geometry></visual>
    <collision><origin xyz="0.005729 0.006876 -0.010306" rpy="2.457866 0.228873 2.718531"/><geometry><box size="0.019409 0.019409 0.027299"/></geometry></collision>
    <inertial><origin xyz="0.005729 0.006876 -0.010306"/><mass value="0.01000"/><inertia ixx="7.4524e-07" ixy="0" ixz="0" iyy="7.4524e-07" iyz="0" izz="7.4524e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008033" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008861"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008033" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008861"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008033"/><mass value="0.01000"/><inertia ixx="3.1404e-07" ixy="0" ixz="0" iyy="3.1404e-07" iyz="0" izz="3.1404e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.004483" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008966"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004483" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.008966"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004483"/><mass value="0.00400"/><inertia ixx="1.2862e-07" ixy="0" ixz="0" iyy="1.2862e-07" iyz="0" izz="1.2862e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014097" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010548" length="0.028194"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014097" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010548" length="0.028194"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014097"/><mass value="0.01000"/><inertia ixx="3.1796e-06" ixy="0" ixz="0" iyy="3.1796e-06" iyz="0" izz="3.1796e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000666 0.007794 -0.006113" rpy="3.019964 -0.901646 1.640100"/><geometry><cylinder radius="0.009704" length="0.019856"/></geometry></visual>
    <collision><origin xyz="0.000666 0.007794 -0.006113" rpy="3.019964 -0.901646 1.640100"/><geometry><cylinder radius="0.009704" length="0.019856"/></geometry></collision>
    <inertial><origin xyz="0.000666 0.007794 -0.006113"/><mass value="0.01000"/><inertia ixx="1.5770e-06" ixy="0" ixz="0" iyy="1.5770e-06" iyz="0" izz="1.5770e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000564 -0.007446 -0.002156" rpy="-1.913227 0.598644 2.867754"/><geometry><sphere radius="0.008861"/></geometry></visual>
    <collision><origin xyz="-0.000564 -0.007446 -0.002156" rpy="-1.913227 0.598644 2.867754"/><geometry><sphere radius="0.008861"/></geometry></collision>
    <inertial><origin xyz="-0.000564 -0.007446 -0.002156"/><mass value="0.01000"/><inertia ixx="3.1404e-07" ixy="0" ixz="0" iyy="3.1404e-07" iyz="0" izz="3.1404e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.046683" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010548" length="0.093365"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.046683" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010548" length="0.093365"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.046683"/><mass value="0.01000"/><inertia ixx="3.4868e-05" ixy="0" ixz="0" iyy="3.4868e-05" iyz="0" izz="3.4868e-05"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="0.000000 0.000000 0.004483" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008966"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004483" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008966"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004483"/><mass value="0.00400"/><inertia ixx="1.2862e-07" ixy="0" ixz="0" iyy="1.2862e-07" iyz="0" izz="1.2862e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.053833" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021097 0.021097 0.107666"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.053833" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021097 0.021097 0.107666"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.053833"/><mass value="0.01000"/><inertia ixx="1.1592e-05" ixy="0" ixz="0" iyy="1.1592e-05" iyz="0" izz="1.1592e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.014488 -0.042289 0.061206" rpy="-0.131179 -0.000000 2.811526"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73355" upper="0.22254" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.032837" rpy="-1.082493 -0.567960 0.825789"/>
    <axis xyz="-0.571535 0.022777 0.820262"/>
    <limit lower="-1.14912" upper="0.11098" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.21338" offset="-0.20905"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.012198 -0.016882 0.008968" rpy="-0.644880 -0.297409 1.193220"/>
    <axis xyz="0.059159 -0.073510 0.995538"/>
    <limit lower="-1.20814" upper="0.06785" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.23001" offset="-0.25587"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.006297 -0.016499 -0.000844" rpy="1.231397 -0.708210 2.028866"/>
    <axis xyz="-0.577626 -0.762649 -0.291058"/>
    <limit lower="-0.42560" upper="0.87955" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.26050" offset="-0.09508"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.004745 0.005432 -0.004816" rpy="-3.069899 0.090455 -1.968046"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.037312 -0.024619 0.061206" rpy="0.589175 1.086121 1.151619"/>
    <axis xyz="-0.459665 -0.349287 -0.816521"/>
    <limit lower="-0.26981" upper="0.96508" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.026509 0.004692 0.012916" rpy="1.099479 -1.362562 1.376782"/>
    <axis xyz="0.888058 -0.399848 0.226880"/>
    <limit lower="-1.24153" upper="-0.04779" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.011458 0.013753 -0.020611" rpy="2.457866 0.228873 2.718531"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.95646" upper="0.13550" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.016066" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.039146 0.021584 0.061206" rpy="-0.083077 -0.000000 -1.066906"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99125" upper="0.18207" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.028194" rpy="2.235885 -0.067175 1.613863"/>
    <axis xyz="0.042956 -0.618831 -0.784349"/>
    <limit lower="-0.95008" upper="0.16659" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.001333 0.015589 -0.012226" rpy="1.971412 0.563128 -0.731596"/>
    <axis xyz="0.795320 -0.223402 0.563523"/>
    <limit lower="-1.19293" upper="0.17565" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.001128 -0.014891 -0.004312" rpy="-1.913227 0.598644 2.867754"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.001255 0.044685 0.061206" rpy="-0.129633 -0.000000 0.028081"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.41777" upper="0.40365" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l1"/><child link="f3_pad"/>
    <origin xyz="-0.000000 0.000000 0.093365" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.043670 0.009551 0.061206" rpy="-0.071530 -0.000000 1.355479"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.38927" upper="0.42663" effort="2" velocity="4"/>
  </joint>
</robot>
