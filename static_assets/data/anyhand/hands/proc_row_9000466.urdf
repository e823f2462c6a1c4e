<?xml version="1.0"?>
<robot name="proc_row_9000466">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.057366" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016369" length="0.114731"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.057366" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.016369" length="0.114731"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.057366"/><mass value="0.50000"/><inertia ixx="2.6327e-03" ixy="0" ixz="0" iyy="2.6327e-03" iyz="0" izz="2.6327e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.031669 0.006715 -0.021916" rpy="2.681875 0.894973 -0.774392"/><geometry><box size="0.091207 0.016720 0.078187"/></geometry></visual>
    <collision><origin xyz="-0.031669 0.006715 -0.021916" rpy="2.681875 0.894973 -0.774392"/><geometry><box size="0.091207 0.016720 0.078187"/></geometry></collision>
    <inertial><origin xyz="-0.031669 0.006715 -0.021916"/><mass value="0.30000"/><inertia ixx="2.4956e-04" ixy="0" ixz="0" iyy="2.4956e-04" iyz="0" izz="2.4956e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008016"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.008016"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2850e-07" ixy="0" ixz="0" iyy="1.2850e-07" iyz="0" izz="1.2850e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019049" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008016" length="0.038099"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019049" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008016" length="0.038099"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019049"/><mass value="0.01000"/><inertia ixx="5.8060e-06" ixy="0" ixz="0" iyy="5.8060e-06" iyz="0" izz="5.8060e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.016240" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007374" length="0.032480"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016240" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007374" length="0.032480"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016240"/><mass value="0.01000"/><inertia ixx="4.2199e-06" ixy="0" ixz="0" iyy="4.2199e-06" iyz="0" izz="4.2199e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.006606 0.004664 0.002500" rpy="-1.108371 -0.847335 -1.313570"/><geometry><box size="0.013466 0.013466 0.016929"/></geometry></visual>
    <collision><origin xyz="0.006606 0.004664 0.002500" rpy="-1.108371 -0.847335 -1.313570"/><geometry><box size="0.013466 0.013466 0.016929"/></geometry></collision>
    <inertial><origin xyz="0.006606 0.004664 0.002500"/><mass value="0.01000"/><inertia ixx="2.8659e-07" ixy="0" ixz="0" iyy="2.8659e-07" iyz="0" izz="2.8659e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007287"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007287"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0620e-07" ixy="0" ixz="0" iyy="1.0620e-07" iyz="0" izz="1.0620e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.033818 0.000901 0.005274" rpy="-1.397754 -0.463255 -1.622116"/><geometry><cylinder radius="0.007287" length="0.068477"/></geometry></visual>
    <collision><origin xyz="0.033818 0.000901 0.005274" rpy="-1.397754 -0.463255 -1.622116"/><geometry><cylinder radius="0.007287" length="0.068477"/></geometry></collision>
    <inertial><origin xyz="0.033818 0.000901 0.005274"/><mass value="0.01000"/><inertia ixx="1.8756e-05" ixy="0" ixz="0" iyy="1.8756e-05" iyz="0" izz="1.8756e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014660" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013408 0.013408 0.029320"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014660" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013408 0.013408 0.029320"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014660"/><mass value="0.01000"/><inertia ixx="8.5968e-07" ixy="0" ixz="0" iyy="8.5968e-07" iyz="0" izz="8.5968e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.151188 0.540544 -1.112921"/><geometry><sphere radius="0.007287"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.151188 0.540544 -1.112921"/><geometry><sphere radius="0.007287"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0620e-07" ixy="0" ixz="0" iyy="1.0620e-07" iyz="0" izz="1.0620e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.020083" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007287" length="0.040167"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020083" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007287" length="0.040167"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020083"/><mass value="0.01000"/><inertia ixx="6.4535e-06" ixy="0" ixz="0" iyy="6.4535e-06" iyz="0" izz="6.4535e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.007268 0.016401 -0.004345" rpy="1.828125 0.390050 -2.624740"/><geometry><cylinder radius="0.006704" length="0.036916"/></geometry></visual>
    <collision><origin xyz="-0.007268 0.016401 -0.004345" rpy="1.828125 0.390050 -2.624740"/><geometry><cylinder radius="0.006704" length="0.036916"/></geometry></collision>
    <inertial><origin xyz="-0.007268 0.016401 -0.004345"/><mass value="0.01000"/><inertia ixx="5.4512e-06" ixy="0" ixz="0" iyy="5.4512e-06" iyz="0" izz="5.4512e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.003932 -0.014751 -0.001867" rpy="1.872670 1.150119 0.016410"/><geometry><cylinder radius="0.006121" length="0.030760"/></geometry></visual>
    <collision><origin xyz="-0.003932 -0.014751 -0.001867" rpy="1.872670 1.150119 0.016410"/><geometry><cylinder radius="0.006121" length="0.030760"/></geometry></collision>
    <inertial><origin xyz="-0.003932 -0.014751 -0.001867"/><mass value="0.01000"/><inertia ixx="3.7847e-06" ixy="0" ixz="0" iyy="3.7847e-06" iyz="0" izz="3.7847e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.023456 -0.010360" rpy="-1.266152 0.388958 1.066419"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.033407 0.043023 0.011721" rpy="0.732397 -0.576467 -2.235461"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.97670" upper="0.97670" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02825" upper="0.73467" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.038099" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79186" upper="-0.09405" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.032480" rpy="1.078824 -0.895406 1.298062"/>
    <axis xyz="-0.168408 0.640203 -0.749519"/>
    <limit lower="-0.81610" upper="0.05527" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.082870 0.032728 -0.026260" rpy="2.655515 0.934628 -0.807649"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.20190" upper="0.20190" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.169168 -1.413890 1.868863"/>
    <axis xyz="-0.045890 -0.893425 0.446862"/>
    <limit lower="-0.10751" upper="0.86402" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.067636 0.001802 0.010548" rpy="-1.397754 -0.463255 -1.622116"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.26021" upper="1.13802" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.80060" offset="0.39629"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.029320" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.055475 0.005183 -0.074287" rpy="0.393281 1.036214 1.602975"/>
    <axis xyz="0.682095 -0.143613 0.717023"/>
    <limit lower="-0.36654" upper="0.36654" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.151188 0.540544 -1.112921"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.86637" upper="0.07609" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.040167" rpy="1.829749 0.404704 -2.635700"/>
    <axis xyz="0.804080 0.457031 0.380235"/>
    <limit lower="-1.03474" upper="-0.06987" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.014536 0.032803 -0.008689" rpy="-0.041236 -0.759718 -2.591288"/>
    <axis xyz="0.408324 0.006701 -0.912813"/>
    <limit lower="-0.07573" upper="0.93890" effort="2" velocity="4"/>
  </joint>
</robot>
