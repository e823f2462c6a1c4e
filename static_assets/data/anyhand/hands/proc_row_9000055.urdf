<?xml version="1.0"?>
<robot name="proc_row_9000055">
  <link name="post">
    <visual><origin xyz="0.074689 -0.051451 0.035182" rpy="-1.186922 0.262793 -2.069468"/><geometry><cylinder radius="0.017757" length="0.194562"/></geometry></visual>
    <collision><origin xyz="0.074689 -0.051451 0.035182" rpy="-1.186922 0.262793 -2.069468"/><geometry><cylinder radius="0.017757" length="0.194562"/></geometry></collision>
    <inertial><origin xyz="0.074689 -0.051451 0.035182"/><mass value="0.50000"/><inertia ixx="7.5708e-03" ixy="0" ixz="0" iyy="7.5708e-03" iyz="0" izz="7.5708e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.001410 0.005747 -0.035392" rpy="-3.042778 -0.133206 0.688935"/><geometry><box size="0.074921 0.027276 0.071766"/></geometry></visual>
    <collision><origin xyz="0.001410 0.005747 -0.035392" rpy="-3.042778 -0.133206 0.688935"/><geometry><box size="0.074921 0.027276 0.071766"/></geometry></collision>
    <inertial><origin xyz="0.001410 0.005747 -0.035392"/><mass value="0.30000"/><inertia ixx="1.6840e-04" ixy="0" ixz="0" iyy="1.6840e-04" iyz="0" izz="1.6840e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007053"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007053"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="9.9496e-08" ixy="0" ixz="0" iyy="9.9496e-08" iyz="0" izz="9.9496e-08"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017096" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014106 0.014106 0.034193"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017096" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014106 0.014106 0.034193"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017096"/><mass value="0.01000"/><inertia ixx="1.1692e-06" ixy="0" ixz="0" iyy="1.1692e-06" iyz="0" izz="1.1692e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.009125" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006489" length="0.018249"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009125" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006489" length="0.018249"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009125"/><mass value="0.01000"/><inertia ixx="1.3322e-06" ixy="0" ixz="0" iyy="1.3322e-06" iyz="0" izz="1.3322e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.008732" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011849 0.011849 0.017465"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008732" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011849 0.011849 0.017465"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008732"/><mass value="0.01000"/><inertia ixx="3.0502e-07" ixy="0" ixz="0" iyy="3.0502e-07" iyz="0" izz="3.0502e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.359901 0.451206 2.521685"/><geometry><sphere radius="0.006412"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.359901 0.451206 2.521685"/><geometry><sphere radius="0.006412"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="8.2228e-08" ixy="0" ixz="0" iyy="8.2228e-08" iyz="0" izz="8.2228e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.006701 -0.014953 0.000205" rpy="-1.554486 0.696648 -2.709842"/><geometry><box size="0.012824 0.012824 0.032773"/></geometry></visual>
    <collision><origin xyz="0.006701 -0.014953 0.000205" rpy="-1.554486 0.696648 -2.709842"/><geometry><box size="0.012824 0.012824 0.032773"/></geometry></collision>
    <inertial><origin xyz="0.006701 -0.014953 0.000205"/><mass value="0.01000"/><inertia ixx="1.0741e-06" ixy="0" ixz="0" iyy="1.0741e-06" iyz="0" izz="1.0741e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012859" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005899" length="0.025718"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012859" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005899" length="0.025718"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012859"/><mass value="0.01000"/><inertia ixx="2.6457e-06" ixy="0" ixz="0" iyy="2.6457e-06" iyz="0" izz="2.6457e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.009523" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010772 0.010772 0.019046"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009523" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.010772 0.010772 0.019046"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009523"/><mass value="0.01000"/><inertia ixx="3.6276e-07" ixy="0" ixz="0" iyy="3.6276e-07" iyz="0" izz="3.6276e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.003082" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.004873" length="0.006164"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003082" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.004873" length="0.006164"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003082"/><mass value="0.01000"/><inertia ixx="1.5198e-07" ixy="0" ixz="0" iyy="1.5198e-07" iyz="0" izz="1.5198e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.173824 -0.861916 -0.601271"/><geometry><sphere radius="0.006412"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.173824 -0.861916 -0.601271"/><geometry><sphere radius="0.006412"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.2228e-08" ixy="0" ixz="0" iyy="8.2228e-08" iyz="0" izz="8.2228e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.017760" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012824 0.012824 0.035520"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017760" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012824 0.012824 0.035520"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017760"/><mass value="0.01000"/><inertia ixx="1.2617e-06" ixy="0" ixz="0" iyy="1.2617e-06" iyz="0" izz="1.2617e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.004162 0.009443 0.004234" rpy="-1.164452 -0.282084 -0.534358"/><geometry><cylinder radius="0.005899" length="0.022308"/></geometry></visual>
    <collision><origin xyz="0.004162 0.009443 0.004234" rpy="-1.164452 -0.282084 -0.534358"/><geometry><cylinder radius="0.005899" length="0.022308"/></geometry></collision>
    <inertial><origin xyz="0.004162 0.009443 0.004234"/><mass value="0.01000"/><inertia ixx="1.9907e-06" ixy="0" ixz="0" iyy="1.9907e-06" iyz="0" izz="1.9907e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.006041" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005386" length="0.012082"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006041" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005386" length="0.012082"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006041"/><mass value="0.01000"/><inertia ixx="5.8392e-07" ixy="0" ixz="0" iyy="5.8392e-07" iyz="0" izz="5.8392e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-2.445464 -0.656225 1.833339"/><geometry><sphere radius="0.006412"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-2.445464 -0.656225 1.833339"/><geometry><sphere radius="0.006412"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="8.2228e-08" ixy="0" ixz="0" iyy="8.2228e-08" iyz="0" izz="8.2228e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.015734" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012824 0.012824 0.031467"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015734" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012824 0.012824 0.031467"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015734"/><mass value="0.01000"/><inertia ixx="9.9018e-07" ixy="0" ixz="0" iyy="9.9018e-07" iyz="0" izz="9.9018e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012533" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005899" length="0.025067"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012533" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005899" length="0.025067"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012533"/><mass value="0.01000"/><inertia ixx="2.5133e-06" ixy="0" ixz="0" iyy="2.5133e-06" iyz="0" izz="2.5133e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.007675" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010772 0.010772 0.015351"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007675" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.010772 0.010772 0.015351"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007675"/><mass value="0.01000"/><inertia ixx="2.3565e-07" ixy="0" ixz="0" iyy="2.3565e-07" iyz="0" izz="2.3565e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.007387" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007387"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007387" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007387"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007387"/><mass value="0.01000"/><inertia ixx="2.1829e-07" ixy="0" ixz="0" iyy="2.1829e-07" iyz="0" izz="2.1829e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.002445 0.008969 -0.024933" rpy="-2.841335 -0.068942 -1.447526"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.042842 0.007342 -0.027165" rpy="1.578609 0.165499 -1.764044"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.66175" upper="0.66175" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.26733" upper="0.15909" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.034193" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83999" upper="0.12191" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.018249" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09168" upper="1.06354" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.017465" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.019239 0.001956 -0.081741" rpy="1.796445 -0.428918 -2.141065"/>
    <axis xyz="0.225437 -0.418100 -0.879983"/>
    <limit lower="-0.39561" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.260563 0.138416 -1.176506"/>
    <axis xyz="0.696613 0.320959 0.641650"/>
    <limit lower="-0.85355" upper="-0.05910" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.013401 -0.029905 0.000410" rpy="-1.554486 0.696648 -2.709842"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.61731" upper="0.00528" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.025718" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81140" upper="0.10137" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.019046" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.89916" upper="0.04143" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.006164" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.000214 0.016821 -0.078568" rpy="-1.584417 0.229284 -0.222517"/>
    <axis xyz="-0.795994 0.077198 0.600361"/>
    <limit lower="-0.21198" upper="0.21198" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-1.173824 -0.861916 -0.601271"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.98879" upper="0.11743" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.035520" rpy="1.149236 -0.382384 0.471412"/>
    <axis xyz="0.826583 -0.489160 0.278358"/>
    <limit lower="-0.10075" upper="0.71719" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.008324 0.018885 0.008469" rpy="-1.164452 -0.282084 -0.534358"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16687" upper="0.79205" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.012082" rpy="0.112176 0.368581 1.760490"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.016940 0.033898 -0.075111" rpy="-0.253689 -0.674566 -1.316609"/>
    <axis xyz="-0.639493 -0.576991 0.508064"/>
    <limit lower="-0.21713" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-2.445464 -0.656225 1.833339"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.69587" upper="-0.09587" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.031467" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.66159" upper="0.07620" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.025067" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.60913" upper="-0.00737" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.015351" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.13660" upper="0.61668" effort="2" velocity="4"/>
  </joint>
</robot>
