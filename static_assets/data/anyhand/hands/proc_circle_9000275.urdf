<?xml version="1.0"?>
<robot name="proc_circle_9000275">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.077251" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021097" length="0.154503"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.077251" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021097" length="0.154503"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.077251"/><mass value="0.50000"/><inertia ixx="4.7742e-03" ixy="0" ixz="0" iyy="4.7742e-03" iyz="0" izz="4.7742e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.009301 -0.014588 -0.003857" rpy="1.925556 0.893776 -0.286479"/><geometry><cylinder radius="0.054144" length="0.035452"/></geometry></visual>
    <collision><origin xyz="-0.009301 -0.014588 -0.003857" rpy="1.925556 0.893776 -0.286479"/><geometry><cylinder radius="0.054144" length="0.035452"/></geometry></collision>
    <inertial><origin xyz="-0.009301 -0.014588 -0.003857"/><mass value="0.30000"/><inertia ixx="3.5179e-04" ixy="0" ixz="0" iyy="3.5179e-04" iyz="0" izz="3.5179e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.019613 -0.004290 0.008818" rpy="1.121843 -0.385607 1.534734"/><geometry><box size="0.017599 0.017599 0.043856"/></geometry></visual>
    <collision><origin xyz="0.019613 -0.004290 0.008818" rpy="1.121843 -0.385607 1.534734"/><geometry><box size="0.017599 0.017599 0.043856"/></geometry></collision>
    <inertial><origin xyz="0.019613 -0.004290 0.008818"/><mass value="0.01000"/><inertia ixx="1.9233e-06" ixy="0" ixz="0" iyy="1.9233e-06" iyz="0" izz="1.9233e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.014437" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016191 0.016191 0.028875"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014437" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016191 0.016191 0.028875"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014437"/><mass value="0.01000"/><inertia ixx="8.3375e-07" ixy="0" ixz="0" iyy="8.3375e-07" iyz="0" izz="8.3375e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000279 -0.002941 -0.019727" rpy="3.002366 -0.052322 -0.262474"/><geometry><cylinder radius="0.008800" length="0.039894"/></geometry></visual>
    <collision><origin xyz="0.000279 -0.002941 -0.019727" rpy="3.002366 -0.052322 -0.262474"/><geometry><cylinder radius="0.008800" length="0.039894"/></geometry></collision>
    <inertial><origin xyz="0.000279 -0.002941 -0.019727"/><mass value="0.01000"/><inertia ixx="6.3661e-06" ixy="0" ixz="0" iyy="6.3661e-06" iyz="0" izz="6.3661e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.003540 0.013249 -0.007265" rpy="-2.800428 -1.050940 0.921391"/><geometry><cylinder radius="0.008096" length="0.031039"/></geometry></visual>
    <collision><origin xyz="0.003540 0.013249 -0.007265" rpy="-2.800428 -1.050940 0.921391"/><geometry><cylinder radius="0.008096" length="0.031039"/></geometry></collision>
    <inertial><origin xyz="0.003540 0.013249 -0.007265"/><mass value="0.01000"/><inertia ixx="3.8536e-06" ixy="0" ixz="0" iyy="3.8536e-06" iyz="0" izz="3.8536e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.014376" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.014376"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.014376" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.014376"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.014376"/><mass value="0.01000"/><inertia ixx="8.2663e-07" ixy="0" ixz="0" iyy="8.2663e-07" iyz="0" izz="8.2663e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003740" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007480"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003740" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007480"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003740"/><mass value="0.00400"/><inertia ixx="8.9514e-08" ixy="0" ixz="0" iyy="8.9514e-08" iyz="0" izz="8.9514e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.013978" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008800" length="0.027956"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013978" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008800" length="0.027956"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013978"/><mass value="0.01000"/><inertia ixx="3.1263e-06" ixy="0" ixz="0" iyy="3.1263e-06" iyz="0" izz="3.1263e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.013885" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.016191 0.016191 0.027769"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013885" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.016191 0.016191 0.027769"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013885"/><mass value="0.01000"/><inertia ixx="7.7113e-07" ixy="0" ixz="0" iyy="7.7113e-07" iyz="0" izz="7.7113e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.010790" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007392" length="0.021581"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010790" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007392" length="0.021581"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010790"/><mass value="0.01000"/><inertia ixx="1.8629e-06" ixy="0" ixz="0" iyy="1.8629e-06" iyz="0" izz="1.8629e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.010631" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006688" length="0.021262"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010631" rpy="-0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006688" length="0.021262"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010631"/><mass value="0.01000"/><inertia ixx="1.8084e-06" ixy="0" ixz="0" iyy="1.8084e-06" iyz="0" izz="1.8084e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.026341" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017599 0.017599 0.052682"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.026341" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017599 0.017599 0.052682"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.026341"/><mass value="0.01000"/><inertia ixx="2.7754e-06" ixy="0" ixz="0" iyy="2.7754e-06" iyz="0" izz="2.7754e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.024011" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008096" length="0.048023"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024011" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008096" length="0.048023"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024011"/><mass value="0.01000"/><inertia ixx="9.2247e-06" ixy="0" ixz="0" iyy="9.2247e-06" iyz="0" izz="9.2247e-06"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 0.000000 0.022396" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017599 0.017599 0.044792"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.022396" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017599 0.017599 0.044792"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.022396"/><mass value="0.01000"/><inertia ixx="2.0063e-06" ixy="0" ixz="0" iyy="2.0063e-06" iyz="0" izz="2.0063e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.017096" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016191 0.016191 0.034193"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017096" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016191 0.016191 0.034193"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017096"/><mass value="0.01000"/><inertia ixx="1.1692e-06" ixy="0" ixz="0" iyy="1.1692e-06" iyz="0" izz="1.1692e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.000000 -0.000000 0.010951" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007392" length="0.021902"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010951" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007392" length="0.021902"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010951"/><mass value="0.01000"/><inertia ixx="1.9188e-06" ixy="0" ixz="0" iyy="1.9188e-06" iyz="0" izz="1.9188e-06"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.002144 0.000479 0.003027" rpy="-0.415502 0.485205 -0.537723"/><geometry><sphere radius="0.007480"/></geometry></visual>
    <collision><origin xyz="0.002144 0.000479 0.003027" rpy="-0.415502 0.485205 -0.537723"/><geometry><sphere radius="0.007480"/></geometry></collision>
    <inertial><origin xyz="0.002144 0.000479 0.003027"/><mass value="0.00400"/><inertia ixx="8.9514e-08" ixy="0" ixz="0" iyy="8.9514e-08" iyz="0" izz="8.9514e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="1.312297 -0.552359 -2.357872"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.005004 -0.060396 0.003810" rpy="-1.682170 0.366540 -2.484997"/>
    <axis xyz="0.033407 0.925968 0.376122"/>
    <limit lower="-0.24497" upper="1.15579" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.039226 -0.008579 0.017637" rpy="1.121843 -0.385607 1.534734"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.08206" upper="1.25625" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.028875" rpy="-0.520003 -0.003310 1.536998"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.037000 -0.039781 0.027123" rpy="-1.302209 0.020943 -0.604648"/>
    <axis xyz="-0.964429 0.259116 -0.052298"/>
    <limit lower="-0.88843" upper="0.37836" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000559 -0.005883 -0.039454" rpy="-1.062218 0.081611 -1.522183"/>
    <axis xyz="-0.300394 -0.395638 -0.867891"/>
    <limit lower="-0.89525" upper="0.12136" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.007080 0.026498 -0.014530" rpy="-2.800428 -1.050940 0.921391"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.85519" upper="0.02724" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.028751" rpy="-0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.057720 -0.018629 -0.002911" rpy="2.323233 -1.283274 -1.421635"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.49143" upper="0.92344" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.027956" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13359" upper="0.75422" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.027769" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.73357" upper="0.01208" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 -0.000000 0.021581" rpy="-0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.12340" upper="0.85008" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="-0.84044" offset="0.18355"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.033673 -0.022808 -0.045090" rpy="-2.109011 -0.411753 2.671552"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.29924" upper="0.25504" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.052682" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.05312" upper="1.33790" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.004170 -0.049697 -0.034641" rpy="-2.149119 0.848027 2.318462"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.36371" upper="0.90783" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 -0.000000 0.044792" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.34374" upper="0.56765" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="0.63812" offset="-0.06165"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.034193" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-1.00127" upper="0.26751" effort="2" velocity="4"/>
    <mimic joint="f4_j1" multiplier="-0.91919" offset="-0.11681"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_pad"/>
    <origin xyz="0.000000 0.000000 0.021902" rpy="0.157021 -0.610443 0.383921"/>
  </joint>
</robot>
