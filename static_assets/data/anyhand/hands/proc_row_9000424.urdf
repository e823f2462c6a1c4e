<?xml version="1.0"?>
<robot name="proc_row_9000424">
  <link name="palm">
    <visual><origin xyz="0.041510 0.003521 0.002307" rpy="-1.512465 0.322671 -1.467669"/><geometry><box size="0.081699 0.023689 0.083447"/></geometry></visual>
    <collision><origin xyz="0.041510 0.003521 0.002307" rpy="-1.512465 0.322671 -1.467669"/><geometry><box size="0.081699 0.023689 0.083447"/></geometry></collision>
    <inertial><origin xyz="0.041510 0.003521 0.002307"/><mass value="0.30000"/><inertia ixx="2.0890e-04" ixy="0" ixz="0" iyy="2.0890e-04" iyz="0" izz="2.0890e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009231"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009231"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.7043e-07" ixy="0" ixz="0" iyy="1.7043e-07" iyz="0" izz="1.7043e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.025310" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009231" length="0.050620"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025310" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009231" length="0.050620"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025310"/><mass value="0.01000"/><inertia ixx="1.0250e-05" ixy="0" ixz="0" iyy="1.0250e-05" iyz="0" izz="1.0250e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015578" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008493" length="0.031157"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015578" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008493" length="0.031157"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015578"/><mass value="0.01000"/><inertia ixx="3.8830e-06" ixy="0" ixz="0" iyy="3.8830e-06" iyz="0" izz="3.8830e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007226 -0.006034 -0.016587" rpy="2.791760 0.387740 -0.071778"/><geometry><box size="0.016784 0.016784 0.038144"/></geometry></visual>
    <collision><origin xyz="-0.007226 -0.006034 -0.016587" rpy="2.791760 0.387740 -0.071778"/><geometry><box size="0.016784 0.016784 0.038144"/></geometry></collision>
    <inertial><origin xyz="-0.007226 -0.006034 -0.016587"/><mass value="0.01000"/><inertia ixx="1.4550e-06" ixy="0" ixz="0" iyy="1.4550e-06" iyz="0" izz="1.4550e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.016124" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015441 0.015441 0.032249"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016124" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015441 0.015441 0.032249"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016124"/><mass value="0.01000"/><inertia ixx="1.0400e-06" ixy="0" ixz="0" iyy="1.0400e-06" iyz="0" izz="1.0400e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.006891 0.008596 0.010582" rpy="-0.501547 0.659953 0.165382"/><geometry><cylinder radius="0.007049" length="0.030551"/></geometry></visual>
    <collision><origin xyz="0.006891 0.008596 0.010582" rpy="-0.501547 0.659953 0.165382"/><geometry><cylinder radius="0.007049" length="0.030551"/></geometry></collision>
    <inertial><origin xyz="0.006891 0.008596 0.010582"/><mass value="0.01000"/><inertia ixx="3.7336e-06" ixy="0" ixz="0" iyy="3.7336e-06" iyz="0" izz="3.7336e-06"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.007869 -0.026230 -0.003096" rpy="1.686848 0.244969 0.319733"/><geometry><box size="0.016784 0.016784 0.055119"/></geometry></visual>
    <collision><origin xyz="0.007869 -0.026230 -0.003096" rpy="1.686848 0.244969 0.319733"/><geometry><box size="0.016784 0.016784 0.055119"/></geometry></collision>
    <inertial><origin xyz="0.007869 -0.026230 -0.003096"/><mass value="0.01000"/><inertia ixx="3.0381e-06" ixy="0" ixz="0" iyy="3.0381e-06" iyz="0" izz="3.0381e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016870" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015441 0.015441 0.033739"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016870" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015441 0.015441 0.033739"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016870"/><mass value="0.01000"/><inertia ixx="1.1383e-06" ixy="0" ixz="0" iyy="1.1383e-06" iyz="0" izz="1.1383e-06"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.025207 0.005913 -0.009830" rpy="-3.083261 0.322671 -1.467669"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.037401 0.009009 -0.040104" rpy="3.141593 -1.025748 3.141593"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.91729" upper="0.91729" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09785" upper="1.37143" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.050620" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07683" upper="1.10338" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.63061" offset="0.18854"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.025612 -0.068805 -0.018310" rpy="-1.247276 -0.061923 0.295974"/>
    <axis xyz="-0.923382 0.066393 0.378097"/>
    <limit lower="-0.81623" upper="-0.08521" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.014451 -0.012068 -0.033174" rpy="2.791760 0.387740 -0.071778"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04172" upper="0.77080" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.032249" rpy="0.682218 -0.467983 -0.509231"/>
    <axis xyz="0.779242 0.130060 -0.613080"/>
    <limit lower="0.01226" upper="0.77001" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.025612 -0.068805 -0.018363" rpy="-0.035483 -0.268288 -0.248877"/>
    <axis xyz="0.920977 0.304930 -0.242526"/>
    <limit lower="-0.07048" upper="1.21821" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.015739 -0.052460 -0.006192" rpy="1.686848 0.244969 0.319733"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.44317" upper="0.07878" effort="2" velocity="4"/>
  </joint>
</robot>
