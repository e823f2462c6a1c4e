<?xml version="1.0"?>
<robot name="proc_row_9000338">
  <link name="palm">
    <visual><origin xyz="-0.037342 -0.016625 0.028047" rpy="0.784232 0.644829 -1.694171"/><geometry><box size="0.066040 0.033885 0.099145"/></geometry></visual>
    <collision><origin xyz="-0.037342 -0.016625 0.028047" rpy="0.784232 0.644829 -1.694171"/><geometry><box size="0.066040 0.033885 0.099145"/></geometry></collision>
    <inertial><origin xyz="-0.037342 -0.016625 0.028047"/><mass value="0.30000"/><inertia ixx="2.9489e-04" ixy="0" ixz="0" iyy="2.9489e-04" iyz="0" izz="2.9489e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010605"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010605"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2493e-07" ixy="0" ixz="0" iyy="2.2493e-07" iyz="0" izz="2.2493e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.017275" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010605" length="0.034550"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017275" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010605" length="0.034550"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017275"/><mass value="0.01000"/><inertia ixx="4.7749e-06" ixy="0" ixz="0" iyy="4.7749e-06" iyz="0" izz="4.7749e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016603" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019513 0.019513 0.033206"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016603" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019513 0.019513 0.033206"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016603"/><mass value="0.01000"/><inertia ixx="1.1027e-06" ixy="0" ixz="0" iyy="1.1027e-06" iyz="0" izz="1.1027e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.000000 0.000000 0.004115" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017816 0.017816 0.008229"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004115" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017816 0.017816 0.008229"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004115"/><mass value="0.01000"/><inertia ixx="3.1742e-07" ixy="0" ixz="0" iyy="3.1742e-07" iyz="0" izz="3.1742e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-2.443453 0.332596 1.632445"/><geometry><sphere radius="0.009641"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-2.443453 0.332596 1.632445"/><geometry><sphere radius="0.009641"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.8589e-07" ixy="0" ixz="0" iyy="1.8589e-07" iyz="0" izz="1.8589e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.027338" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019282 0.019282 0.054676"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027338" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019282 0.019282 0.054676"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027338"/><mass value="0.01000"/><inertia ixx="2.9894e-06" ixy="0" ixz="0" iyy="2.9894e-06" iyz="0" izz="2.9894e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.021569" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017739 0.017739 0.043138"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021569" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017739 0.017739 0.043138"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021569"/><mass value="0.01000"/><inertia ixx="1.8609e-06" ixy="0" ixz="0" iyy="1.8609e-06" iyz="0" izz="1.8609e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.004097" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008195"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004097" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008195"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004097"/><mass value="0.00400"/><inertia ixx="1.0744e-07" ixy="0" ixz="0" iyy="1.0744e-07" iyz="0" izz="1.0744e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009641"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009641"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8589e-07" ixy="0" ixz="0" iyy="1.8589e-07" iyz="0" izz="1.8589e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.009504 -0.018850 -0.004962" rpy="3.139101 1.339950 1.101253"/><geometry><box size="0.019282 0.019282 0.043370"/></geometry></visual>
    <collision><origin xyz="-0.009504 -0.018850 -0.004962" rpy="3.139101 1.339950 1.101253"/><geometry><box size="0.019282 0.019282 0.043370"/></geometry></collision>
    <inertial><origin xyz="-0.009504 -0.018850 -0.004962"/><mass value="0.01000"/><inertia ixx="1.8810e-06" ixy="0" ixz="0" iyy="1.8810e-06" iyz="0" izz="1.8810e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.009554" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008870" length="0.019108"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009554" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008870" length="0.019108"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009554"/><mass value="0.01000"/><inertia ixx="1.4605e-06" ixy="0" ixz="0" iyy="1.4605e-06" iyz="0" izz="1.4605e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.005451" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008098" length="0.010902"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005451" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008098" length="0.010902"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005451"/><mass value="0.01000"/><inertia ixx="4.7537e-07" ixy="0" ixz="0" iyy="4.7537e-07" iyz="0" izz="4.7537e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.037970 0.033361 0.009019" rpy="-1.513634 -0.968294 0.349513"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.84578" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01910" upper="0.83624" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.034550" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.17111" upper="-0.02002" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.033206" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01190" upper="1.20762" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.008229" rpy="1.171367 -0.486490 3.060420"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.081175 -0.023759 0.073651" rpy="-2.207483 -0.096685 -0.168643"/>
    <axis xyz="0.777514 -0.162277 -0.607567"/>
    <limit lower="-0.37485" upper="0.37485" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="-2.443453 0.332596 1.632445"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.054676" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.043138" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.091038 -0.046396 0.047101" rpy="0.766923 0.620761 -1.723435"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.28166" upper="0.28166" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.828177 0.453654 1.455362"/>
    <axis xyz="-0.103528 -0.204040 0.973473"/>
    <limit lower="-0.84938" upper="0.07313" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.019007 -0.037699 -0.009923" rpy="3.139101 1.339950 1.101253"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15347" upper="0.80117" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.019108" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12921" upper="0.83593" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="0.90624" offset="0.05987"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.010902" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
