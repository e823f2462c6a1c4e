<?xml version="1.0"?>
<robot name="proc_row_9000151">
  <link name="post">
    <visual><origin xyz="-0.036992 0.029562 -0.002821" rpy="-1.632569 0.272083 0.879963"/><geometry><cylinder radius="0.024507" length="0.094874"/></geometry></visual>
    <collision><origin xyz="-0.036992 0.029562 -0.002821" rpy="-1.632569 0.272083 0.879963"/><geometry><cylinder radius="0.024507" length="0.094874"/></geometry></collision>
    <inertial><origin xyz="-0.036992 0.029562 -0.002821"/><mass value="0.50000"/><inertia ixx="1.8002e-03" ixy="0" ixz="0" iyy="1.8002e-03" iyz="0" izz="1.8002e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.025287 -0.028629 -0.029022" rpy="-2.666983 0.822836 1.458591"/><geometry><box size="0.060530 0.026161 0.095944"/></geometry></visual>
    <collision><origin xyz="-0.025287 -0.028629 -0.029022" rpy="-2.666983 0.822836 1.458591"/><geometry><box size="0.060530 0.026161 0.095944"/></geometry></collision>
    <inertial><origin xyz="-0.025287 -0.028629 -0.029022"/><mass value="0.30000"/><inertia ixx="2.7616e-04" ixy="0" ixz="0" iyy="2.7616e-04" iyz="0" izz="2.7616e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-3.060957 0.166639 0.369429"/><geometry><sphere radius="0.009692"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-3.060957 0.166639 0.369429"/><geometry><sphere radius="0.009692"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8787e-07" ixy="0" ixz="0" iyy="1.8787e-07" iyz="0" izz="1.8787e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.013899" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019384 0.019384 0.027798"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013899" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019384 0.019384 0.027798"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013899"/><mass value="0.01000"/><inertia ixx="7.7275e-07" ixy="0" ixz="0" iyy="7.7275e-07" iyz="0" izz="7.7275e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.012151" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008917" length="0.024303"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012151" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008917" length="0.024303"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012151"/><mass value="0.01000"/><inertia ixx="2.3625e-06" ixy="0" ixz="0" iyy="2.3625e-06" iyz="0" izz="2.3625e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.002366 0.006208 -0.007660" rpy="2.427680 0.030488 2.812626"/><geometry><sphere radius="0.010140"/></geometry></visual>
    <collision><origin xyz="0.002366 0.006208 -0.007660" rpy="2.427680 0.030488 2.812626"/><geometry><sphere radius="0.010140"/></geometry></collision>
    <inertial><origin xyz="0.002366 0.006208 -0.007660"/><mass value="0.01000"/><inertia ixx="4.1124e-07" ixy="0" ixz="0" iyy="4.1124e-07" iyz="0" izz="4.1124e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.033212 0.002512 -0.027667" rpy="-2.272032 -0.138636 1.611467"/><geometry><cylinder radius="0.008811" length="0.086599"/></geometry></visual>
    <collision><origin xyz="-0.033212 0.002512 -0.027667" rpy="-2.272032 -0.138636 1.611467"/><geometry><cylinder radius="0.008811" length="0.086599"/></geometry></collision>
    <inertial><origin xyz="-0.033212 0.002512 -0.027667"/><mass value="0.01000"/><inertia ixx="2.9998e-05" ixy="0" ixz="0" iyy="2.9998e-05" iyz="0" izz="2.9998e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.001182 -0.007426 0.006487" rpy="0.837474 -0.219922 0.036255"/><geometry><cylinder radius="0.008106" length="0.019862"/></geometry></visual>
    <collision><origin xyz="-0.001182 -0.007426 0.006487" rpy="0.837474 -0.219922 0.036255"/><geometry><cylinder radius="0.008106" length="0.019862"/></geometry></collision>
    <inertial><origin xyz="-0.001182 -0.007426 0.006487"/><mass value="0.01000"/><inertia ixx="1.5780e-06" ixy="0" ixz="0" iyy="1.5780e-06" iyz="0" izz="1.5780e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.025824" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017622 0.017622 0.051648"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.025824" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017622 0.017622 0.051648"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.025824"/><mass value="0.01000"/><inertia ixx="2.6675e-06" ixy="0" ixz="0" iyy="2.6675e-06" iyz="0" izz="2.6675e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.019406" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008106" length="0.038812"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019406" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008106" length="0.038812"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019406"/><mass value="0.01000"/><inertia ixx="6.0255e-06" ixy="0" ixz="0" iyy="6.0255e-06" iyz="0" izz="6.0255e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.008115" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014802 0.014802 0.016230"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.008115" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014802 0.014802 0.016230"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.008115"/><mass value="0.01000"/><inertia ixx="2.6340e-07" ixy="0" ixz="0" iyy="2.6340e-07" iyz="0" izz="2.6340e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.008210 -0.016480 -0.026775" rpy="-2.035859 0.615737 2.551471"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.045995 -0.026807 0.007353" rpy="-2.584587 -0.142347 -0.385153"/>
    <axis xyz="0.347451 -0.934328 -0.079432"/>
    <limit lower="-0.80328" upper="0.80328" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.060957 0.166639 0.369429"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23569" upper="-0.05454" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.027798" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01583" upper="-0.04388" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.024303" rpy="2.460527 -0.235517 2.907788"/>
    <axis xyz="0.945937 -0.322916 0.030484"/>
    <limit lower="-1.11501" upper="0.08054" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="0.004732 0.012416 -0.015320" rpy="2.427680 0.030488 2.812626"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.061774 -0.072127 -0.051487" rpy="-0.941884 -0.334573 0.124740"/>
    <axis xyz="0.040269 -0.989586 -0.138192"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.066425 0.005024 -0.055334" rpy="-3.121255 -0.359423 1.642702"/>
    <axis xyz="-0.975273 -0.035374 -0.218153"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.002363 -0.014852 0.012974" rpy="0.837474 -0.219922 0.036255"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.053626 -0.053834 -0.076632" rpy="-2.672410 0.812870 1.451153"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93750" upper="0.05522" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.051648" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14768" upper="1.05466" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.038812" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16509" upper="1.15362" effort="2" velocity="4"/>
  </joint>
</robot>
