<?xml version="1.0"?>
<robot name="proc_circle_9000312">
  <link name="palm">
    <visual><origin xyz="0.004280 -0.006175 0.007951" rpy="-0.439143 -0.638421 2.844431"/><geometry><cylinder radius="0.050832" length="0.021878"/></geometry></visual>
    <collision><origin xyz="0.004280 -0.006175 0.007951" rpy="-0.439143 -0.638421 2.844431"/><geometry><cylinder radius="0.050832" length="0.021878"/></geometry></collision>
    <inertial><origin xyz="0.004280 -0.006175 0.007951"/><mass value="0.30000"/><inertia ixx="3.1006e-04" ixy="0" ixz="0" iyy="3.1006e-04" iyz="0" izz="3.1006e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007646"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 -0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007646"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.1691e-07" ixy="0" ixz="0" iyy="1.1691e-07" iyz="0" izz="1.1691e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.001653 -0.024492 0.002081" rpy="-1.399952 -1.050881 2.925567"/><geometry><box size="0.015291 0.015291 0.049271"/></geometry></visual>
    <collision><origin xyz="-0.001653 -0.024492 0.002081" rpy="-1.399952 -1.050881 2.925567"/><geometry><box size="0.015291 0.015291 0.049271"/></geometry></collision>
    <inertial><origin xyz="-0.001653 -0.024492 0.002081"/><mass value="0.01000"/><inertia ixx="2.4276e-06" ixy="0" ixz="0" iyy="2.4276e-06" iyz="0" izz="2.4276e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.004783" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014068 0.014068 0.009566"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004783" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014068 0.014068 0.009566"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004783"/><mass value="0.01000"/><inertia ixx="1.9791e-07" ixy="0" ixz="0" iyy="1.9791e-07" iyz="0" izz="1.9791e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.004209 -0.000536 0.002179" rpy="1.094925 0.074168 -1.482398"/><geometry><box size="0.012845 0.012845 0.009540"/></geometry></visual>
    <collision><origin xyz="-0.004209 -0.000536 0.002179" rpy="1.094925 0.074168 -1.482398"/><geometry><box size="0.012845 0.012845 0.009540"/></geometry></collision>
    <inertial><origin xyz="-0.004209 -0.000536 0.002179"/><mass value="0.01000"/><inertia ixx="1.6499e-07" ixy="0" ixz="0" iyy="1.6499e-07" iyz="0" izz="1.6499e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 0.000000 0.002169" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.005811" length="0.004338"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002169" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.005811" length="0.004338"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002169"/><mass value="0.01000"/><inertia ixx="1.3506e-07" ixy="0" ixz="0" iyy="1.3506e-07" iyz="0" izz="1.3506e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.256527 -0.184177 -0.971801"/><geometry><sphere radius="0.007646"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.256527 -0.184177 -0.971801"/><geometry><sphere radius="0.007646"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1691e-07" ixy="0" ixz="0" iyy="1.1691e-07" iyz="0" izz="1.1691e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.009403 -0.003721 0.016066" rpy="-0.551977 -0.110326 -2.124576"/><geometry><box size="0.015291 0.015291 0.037967"/></geometry></visual>
    <collision><origin xyz="0.009403 -0.003721 0.016066" rpy="-0.551977 -0.110326 -2.124576"/><geometry><box size="0.015291 0.015291 0.037967"/></geometry></collision>
    <inertial><origin xyz="0.009403 -0.003721 0.016066"/><mass value="0.01000"/><inertia ixx="1.4415e-06" ixy="0" ixz="0" iyy="1.4415e-06" iyz="0" izz="1.4415e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.017924" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014068 0.014068 0.035848"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017924" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014068 0.014068 0.035848"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017924"/><mass value="0.01000"/><inertia ixx="1.2851e-06" ixy="0" ixz="0" iyy="1.2851e-06" iyz="0" izz="1.2851e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.002129" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006422"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.002129" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.006422"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.002129"/><mass value="0.01000"/><inertia ixx="1.6499e-07" ixy="0" ixz="0" iyy="1.6499e-07" iyz="0" izz="1.6499e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007646"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007646"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1691e-07" ixy="0" ixz="0" iyy="1.1691e-07" iyz="0" izz="1.1691e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.040188 -0.030463 -0.005924" rpy="-1.703731 -0.494406 -2.156037"/><geometry><cylinder radius="0.007646" length="0.101552"/></geometry></visual>
    <collision><origin xyz="0.040188 -0.030463 -0.005924" rpy="-1.703731 -0.494406 -2.156037"/><geometry><cylinder radius="0.007646" length="0.101552"/></geometry></collision>
    <inertial><origin xyz="0.040188 -0.030463 -0.005924"/><mass value="0.01000"/><inertia ixx="4.1252e-05" ixy="0" ixz="0" iyy="4.1252e-05" iyz="0" izz="4.1252e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007646"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007646"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1691e-07" ixy="0" ixz="0" iyy="1.1691e-07" iyz="0" izz="1.1691e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="-0.019608 0.032154 0.014102" rpy="0.702727 1.093315 2.880055"/><geometry><box size="0.015291 0.015291 0.080430"/></geometry></visual>
    <collision><origin xyz="-0.019608 0.032154 0.014102" rpy="0.702727 1.093315 2.880055"/><geometry><box size="0.015291 0.015291 0.080430"/></geometry></collision>
    <inertial><origin xyz="-0.019608 0.032154 0.014102"/><mass value="0.01000"/><inertia ixx="6.4690e-06" ixy="0" ixz="0" iyy="6.4690e-06" iyz="0" izz="6.4690e-06"/></inertial>
  </link>
  <link name="f4_spread">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.440433 -0.148587 -2.059244"/><geometry><sphere radius="0.007646"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.440433 -0.148587 -2.059244"/><geometry><sphere radius="0.007646"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1691e-07" ixy="0" ixz="0" iyy="1.1691e-07" iyz="0" izz="1.1691e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000218 0.033063 -0.012388" rpy="-2.454438 1.099704 -0.833176"/><geometry><cylinder radius="0.007646" length="0.070617"/></geometry></visual>
    <collision><origin xyz="0.000218 0.033063 -0.012388" rpy="-2.454438 1.099704 -0.833176"/><geometry><cylinder radius="0.007646" length="0.070617"/></geometry></collision>
    <inertial><origin xyz="0.000218 0.033063 -0.012388"/><mass value="0.01000"/><inertia ixx="1.9947e-05" ixy="0" ixz="0" iyy="1.9947e-05" iyz="0" izz="1.9947e-05"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.021001 0.012878 0.042067" rpy="0.386240 0.471568 0.036065"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.26723" upper="0.26723" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.486040 0.067160 -2.078710"/>
    <axis xyz="0.485259 -0.106490 -0.867861"/>
    <limit lower="-0.54037" upper="0.48063" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.003307 -0.048983 0.004162" rpy="-1.399952 -1.050881 2.925567"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.09556" upper="0.69556" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.009566" rpy="-0.241008 1.080995 1.382545"/>
    <axis xyz="-0.088041 0.993357 0.074100"/>
    <limit lower="-0.67545" upper="0.14765" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.008418 -0.001071 0.004358" rpy="1.094925 0.074168 -1.482398"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.64918" upper="0.08457" effort="2" velocity="4"/>
    <mimic joint="f0_j3" multiplier="0.76996" offset="-0.07911"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.004338" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.012008 -0.003498 0.047118" rpy="0.559338 -0.823171 1.781575"/>
    <axis xyz="-0.109674 -0.289356 -0.950918"/>
    <limit lower="-0.27594" upper="0.27594" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.223727 -0.203598 1.219413"/>
    <axis xyz="-0.522708 -0.845372 0.110102"/>
    <limit lower="-0.19584" upper="0.71298" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.018805 -0.007443 0.032132" rpy="-0.551977 -0.110326 -2.124576"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.72293" upper="0.00338" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.035848" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.90307" upper="0.06265" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.19194" offset="0.00862"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.004257" rpy="-2.027271 -1.033402 2.550516"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.016563 -0.041063 0.020397" rpy="-0.158110 -0.752496 2.312271"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.33909" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.762867 -0.913230 -2.490757"/>
    <axis xyz="0.486251 0.733759 -0.474509"/>
    <limit lower="-1.44482" upper="0.29749" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.080377 -0.060927 -0.011848" rpy="-1.703731 -0.494406 -2.156037"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.018665 -0.045006 -0.001628" rpy="-0.814847 -0.191365 -2.741980"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.23407" upper="0.23407" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="1.157482 0.509312 -2.104178"/>
    <axis xyz="-0.443916 0.118822 -0.888155"/>
    <limit lower="-0.30275" upper="1.48737" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="0.045660 -0.015780 0.006538" rpy="1.209973 0.395405 0.768432"/>
    <axis xyz="0.313638 -0.318312 -0.894600"/>
    <limit lower="-0.29550" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="2.221401 0.358406 3.049056"/>
    <axis xyz="-0.305234 0.335889 0.891073"/>
    <limit lower="-1.65149" upper="0.34448" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_tip"/>
    <origin xyz="0.000437 0.066126 -0.024776" rpy="-1.659462 0.822507 -1.091356"/>
  </joint>
</robot>
