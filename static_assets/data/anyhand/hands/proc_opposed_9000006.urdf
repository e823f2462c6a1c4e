<?xml version="1.0"?>
<robot name="proc_opposed_9000006">
  <link name="post">
    <visual><origin xyz="0.006331 -0.043858 -0.074223" rpy="-2.796379 -0.421560 -2.148451"/><geometry><cylinder radius="0.012561" length="0.172889"/></geometry></visual>
    <collision><origin xyz="0.006331 -0.043858 -0.074223" rpy="-2.796379 -0.421560 -2.148451"/><geometry><cylinder radius="0.012561" length="0.172889"/></geometry></collision>
    <inertial><origin xyz="0.006331 -0.043858 -0.074223"/><mass value="0.50000"/><inertia ixx="5.9781e-03" ixy="0" ixz="0" iyy="5.9781e-03" iyz="0" izz="5.9781e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.003150 0.012317 -0.014695" rpy="2.456834 0.217890 -3.133195"/><geometry><box size="0.051535 0.085958 0.038862"/></geometry></visual>
    <collision><origin xyz="0.003150 0.012317 -0.014695" rpy="2.456834 0.217890 -3.133195"/><geometry><box size="0.051535 0.085958 0.038862"/></geometry></collision>
    <inertial><origin xyz="0.003150 0.012317 -0.014695"/><mass value="0.30000"/><inertia ixx="2.2166e-04" ixy="0" ixz="0" iyy="2.2166e-04" iyz="0" izz="2.2166e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000361 -0.013891 0.010073" rpy="-0.604458 0.776599 -2.322894"/><geometry><cylinder radius="0.009248" length="0.034326"/></geometry></visual>
    <collision><origin xyz="0.000361 -0.013891 0.010073" rpy="-0.604458 0.776599 -2.322894"/><geometry><cylinder radius="0.009248" length="0.034326"/></geometry></collision>
    <inertial><origin xyz="0.000361 -0.013891 0.010073"/><mass value="0.01000"/><inertia ixx="4.7130e-06" ixy="0" ixz="0" iyy="4.7130e-06" iyz="0" izz="4.7130e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.010154" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017016 0.017016 0.020308"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010154" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017016 0.017016 0.020308"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010154"/><mass value="0.01000"/><inertia ixx="4.1242e-07" ixy="0" ixz="0" iyy="4.1242e-07" iyz="0" izz="4.1242e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.005083 0.000387 -0.002946" rpy="2.654581 -0.968941 -2.646475"/><geometry><cylinder radius="0.007768" length="0.011776"/></geometry></visual>
    <collision><origin xyz="-0.005083 0.000387 -0.002946" rpy="2.654581 -0.968941 -2.646475"/><geometry><cylinder radius="0.007768" length="0.011776"/></geometry></collision>
    <inertial><origin xyz="-0.005083 0.000387 -0.002946"/><mass value="0.01000"/><inertia ixx="5.5473e-07" ixy="0" ixz="0" iyy="5.5473e-07" iyz="0" izz="5.5473e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.024443" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009248" length="0.048885"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.024443" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009248" length="0.048885"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.024443"/><mass value="0.01000"/><inertia ixx="9.5591e-06" ixy="0" ixz="0" iyy="9.5591e-06" iyz="0" izz="9.5591e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.009842 0.000563 -0.017633" rpy="2.635985 0.068275 1.750532"/><geometry><box size="0.017016 0.017016 0.040403"/></geometry></visual>
    <collision><origin xyz="0.009842 0.000563 -0.017633" rpy="2.635985 0.068275 1.750532"/><geometry><box size="0.017016 0.017016 0.040403"/></geometry></collision>
    <inertial><origin xyz="0.009842 0.000563 -0.017633"/><mass value="0.01000"/><inertia ixx="1.6324e-06" ixy="0" ixz="0" iyy="1.6324e-06" iyz="0" izz="1.6324e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.025416 0.028249 0.026686" rpy="0.589097 -0.807637 -1.584446"/><geometry><box size="0.018496 0.018496 0.092868"/></geometry></visual>
    <collision><origin xyz="-0.025416 0.028249 0.026686" rpy="0.589097 -0.807637 -1.584446"/><geometry><box size="0.018496 0.018496 0.092868"/></geometry></collision>
    <inertial><origin xyz="-0.025416 0.028249 0.026686"/><mass value="0.01000"/><inertia ixx="8.6245e-06" ixy="0" ixz="0" iyy="8.6245e-06" iyz="0" izz="8.6245e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.022264" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018496 0.018496 0.044528"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022264" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018496 0.018496 0.044528"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022264"/><mass value="0.01000"/><inertia ixx="1.9827e-06" ixy="0" ixz="0" iyy="1.9827e-06" iyz="0" izz="1.9827e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.020022" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008508" length="0.040044"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020022" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008508" length="0.040044"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020022"/><mass value="0.01000"/><inertia ixx="6.4141e-06" ixy="0" ixz="0" iyy="6.4141e-06" iyz="0" izz="6.4141e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.000146 0.001015 0.001717" rpy="2.913130 0.103841 2.769943"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.016089 0.054860 -0.016830" rpy="2.435236 -0.805228 1.067213"/>
    <axis xyz="-0.487308 -0.520893 -0.700858"/>
    <limit lower="-0.35929" upper="1.06635" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000723 -0.027782 0.020146" rpy="-0.604458 0.776599 -2.322894"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09777" upper="0.79658" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.020308" rpy="3.011081 1.041833 -2.981463"/>
    <axis xyz="-0.498182 -0.269009 0.824287"/>
    <limit lower="-0.09234" upper="0.71223" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.008357 0.054654 -0.022242" rpy="2.347191 0.217890 -3.133195"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.46076" upper="1.29353" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 -0.000000 0.048885" rpy="3.109684 -0.508888 1.776476"/>
    <axis xyz="0.178353 -0.981599 0.068222"/>
    <limit lower="-1.29906" upper="0.61827" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.03593" offset="0.09095"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.019685 0.001126 -0.035266" rpy="2.635985 0.068275 1.750532"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.024605 0.008872 -0.053550" rpy="-2.113695 -0.107060 -1.595919"/>
    <axis xyz="0.009435 0.691144 -0.722656"/>
    <limit lower="-1.20763" upper="0.22700" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.000159 0.008667 -0.058962" rpy="-2.494190 -0.217890 0.008397"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.06364" upper="0.24294" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 -0.000000 0.044528" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27544" upper="0.15114" effort="2" velocity="4"/>
  </joint>
</robot>
