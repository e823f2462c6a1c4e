<?xml version="1.0"?>
<robot name="proc_opposed_9000235">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.020986" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.040667 0.109960 0.041972"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020986" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.040667 0.109960 0.041972"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020986"/><mass value="0.30000"/><inertia ixx="3.6274e-04" ixy="0" ixz="0" iyy="3.6274e-04" iyz="0" izz="3.6274e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009199"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009199"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6924e-07" ixy="0" ixz="0" iyy="1.6924e-07" iyz="0" izz="1.6924e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.017247 -0.020330 -0.020816" rpy="2.514228 0.707204 0.027086"/><geometry><cylinder radius="0.009199" length="0.067648"/></geometry></visual>
    <collision><origin xyz="-0.017247 -0.020330 -0.020816" rpy="2.514228 0.707204 0.027086"/><geometry><cylinder radius="0.009199" length="0.067648"/></geometry></collision>
    <inertial><origin xyz="-0.017247 -0.020330 -0.020816"/><mass value="0.01000"/><inertia ixx="1.8305e-05" ixy="0" ixz="0" iyy="1.8305e-05" iyz="0" izz="1.8305e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009199"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009199"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6924e-07" ixy="0" ixz="0" iyy="1.6924e-07" iyz="0" izz="1.6924e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.012810 -0.037821 0.019221" rpy="0.198183 -1.112550 1.023929"/><geometry><cylinder radius="0.009199" length="0.088632"/></geometry></visual>
    <collision><origin xyz="-0.012810 -0.037821 0.019221" rpy="0.198183 -1.112550 1.023929"/><geometry><cylinder radius="0.009199" length="0.088632"/></geometry></collision>
    <inertial><origin xyz="-0.012810 -0.037821 0.019221"/><mass value="0.01000"/><inertia ixx="3.1423e-05" ixy="0" ixz="0" iyy="3.1423e-05" iyz="0" izz="3.1423e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.004275 -0.004966 0.002492" rpy="1.207279 0.022906 0.702082"/><geometry><box size="0.016926 0.016926 0.014022"/></geometry></visual>
    <collision><origin xyz="0.004275 -0.004966 0.002492" rpy="1.207279 0.022906 0.702082"/><geometry><box size="0.016926 0.016926 0.014022"/></geometry></collision>
    <inertial><origin xyz="0.004275 -0.004966 0.002492"/><mass value="0.01000"/><inertia ixx="2.8648e-07" ixy="0" ixz="0" iyy="2.8648e-07" iyz="0" izz="2.8648e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009199"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009199"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.6924e-07" ixy="0" ixz="0" iyy="1.6924e-07" iyz="0" izz="1.6924e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.027090" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018398 0.018398 0.054180"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027090" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018398 0.018398 0.054180"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027090"/><mass value="0.01000"/><inertia ixx="2.9355e-06" ixy="0" ixz="0" iyy="2.9355e-06" iyz="0" izz="2.9355e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.007495 -0.008194 -0.006421" rpy="-2.282001 -0.696899 2.905878"/><geometry><box size="0.016926 0.016926 0.025655"/></geometry></visual>
    <collision><origin xyz="-0.007495 -0.008194 -0.006421" rpy="-2.282001 -0.696899 2.905878"/><geometry><box size="0.016926 0.016926 0.025655"/></geometry></collision>
    <inertial><origin xyz="-0.007495 -0.008194 -0.006421"/><mass value="0.01000"/><inertia ixx="6.5818e-07" ixy="0" ixz="0" iyy="6.5818e-07" iyz="0" izz="6.5818e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009199"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009199"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6924e-07" ixy="0" ixz="0" iyy="1.6924e-07" iyz="0" izz="1.6924e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.014377" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018398 0.018398 0.028754"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014377" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018398 0.018398 0.028754"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014377"/><mass value="0.01000"/><inertia ixx="8.2682e-07" ixy="0" ixz="0" iyy="8.2682e-07" iyz="0" izz="8.2682e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.002098 0.006137 0.009275" rpy="0.034329 0.609386 1.960125"/><geometry><cylinder radius="0.008463" length="0.022636"/></geometry></visual>
    <collision><origin xyz="-0.002098 0.006137 0.009275" rpy="0.034329 0.609386 1.960125"/><geometry><cylinder radius="0.008463" length="0.022636"/></geometry></collision>
    <inertial><origin xyz="-0.002098 0.006137 0.009275"/><mass value="0.01000"/><inertia ixx="2.0496e-06" ixy="0" ixz="0" iyy="2.0496e-06" iyz="0" izz="2.0496e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="-0.001884 0.006840 0.002266" rpy="0.907106 -1.054329 -2.275680"/><geometry><sphere radius="0.007727"/></geometry></visual>
    <collision><origin xyz="-0.001884 0.006840 0.002266" rpy="0.907106 -1.054329 -2.275680"/><geometry><sphere radius="0.007727"/></geometry></collision>
    <inertial><origin xyz="-0.001884 0.006840 0.002266"/><mass value="0.01000"/><inertia ixx="2.3883e-07" ixy="0" ixz="0" iyy="2.3883e-07" iyz="0" izz="2.3883e-07"/></inertial>
  </link>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.041781 0.007135 -0.053171" rpy="2.966013 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.20183" upper="0.20183" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-2.368017 0.535069 0.487797"/>
    <axis xyz="0.759902 0.020588 -0.649711"/>
    <limit lower="-0.39501" upper="1.41928" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="-0.034494 -0.040659 -0.041632" rpy="-2.358025 0.001365 -1.899901"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.041781 -0.007135 -0.053171" rpy="3.100225 -0.000000 -1.570796"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.28207" upper="0.28207" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.100604 0.293246 -1.328122"/>
    <axis xyz="-0.230041 -0.377859 -0.896830"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.025620 -0.075641 0.038441" rpy="0.943615 -1.195677 -1.001460"/>
    <axis xyz="0.763299 0.645639 -0.022904"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.041781 0.007135 -0.053171" rpy="3.098219 -0.000000 1.570796"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.45783" upper="0.45783" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24912" upper="1.28264" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.054180" rpy="-2.235456 0.624016 -2.735793"/>
    <axis xyz="-0.745631 0.179086 0.641843"/>
    <limit lower="-0.01933" upper="1.28265" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.014990 -0.016388 -0.012842" rpy="-2.282001 -0.696899 2.905878"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.041781 -0.007135 -0.053171" rpy="2.994854 -0.000000 1.570796"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.38596" upper="0.38596" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.95687" upper="0.22598" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.028754" rpy="0.584533 0.186448 -1.893081"/>
    <axis xyz="0.311245 -0.758634 0.572364"/>
    <limit lower="-1.15132" upper="0.11973" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.004196 0.012274 0.018551" rpy="1.810552 -0.001569 -2.352605"/>
    <axis xyz="0.319962 0.376129 -0.869569"/>
    <limit lower="-1.04948" upper="-0.07542" effort="2" velocity="4"/>
  </joint>
</robot>
