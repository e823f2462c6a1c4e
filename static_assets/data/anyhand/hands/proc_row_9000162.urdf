<?xml version="1.0"?>
<robot name="proc_row_9000162">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.043022" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.060345 0.032097 0.086044"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.043022" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.060345 0.032097 0.086044"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.043022"/><mass value="0.30000"/><inertia ixx="2.2211e-04" ixy="0" ixz="0" iyy="2.2211e-04" iyz="0" izz="2.2211e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.086765 1.159470 -2.337156"/><geometry><sphere radius="0.010021"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.086765 1.159470 -2.337156"/><geometry><sphere radius="0.010021"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0082e-07" ixy="0" ixz="0" iyy="2.0082e-07" iyz="0" izz="2.0082e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000404 0.035771 0.001851" rpy="1.357994 -1.323590 -2.946362"/><geometry><cylinder radius="0.010021" length="0.071643"/></geometry></visual>
    <collision><origin xyz="0.000404 0.035771 0.001851" rpy="1.357994 -1.323590 -2.946362"/><geometry><cylinder radius="0.010021" length="0.071643"/></geometry></collision>
    <inertial><origin xyz="0.000404 0.035771 0.001851"/><mass value="0.01000"/><inertia ixx="2.0531e-05" ixy="0" ixz="0" iyy="2.0531e-05" iyz="0" izz="2.0531e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.007678 -0.001958 -0.004217" rpy="-2.431326 0.902507 -2.560194"/><geometry><cylinder radius="0.009219" length="0.017952"/></geometry></visual>
    <collision><origin xyz="0.007678 -0.001958 -0.004217" rpy="-2.431326 0.902507 -2.560194"/><geometry><cylinder radius="0.009219" length="0.017952"/></geometry></collision>
    <inertial><origin xyz="0.007678 -0.001958 -0.004217"/><mass value="0.01000"/><inertia ixx="1.2891e-06" ixy="0" ixz="0" iyy="1.2891e-06" iyz="0" izz="1.2891e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.010110 -0.016501 0.001212" rpy="1.499844 0.491755 -0.583247"/><geometry><box size="0.018219 0.018219 0.038781"/></geometry></visual>
    <collision><origin xyz="-0.010110 -0.016501 0.001212" rpy="1.499844 0.491755 -0.583247"/><geometry><box size="0.018219 0.018219 0.038781"/></geometry></collision>
    <inertial><origin xyz="-0.010110 -0.016501 0.001212"/><mass value="0.01000"/><inertia ixx="1.5039e-06" ixy="0" ixz="0" iyy="1.5039e-06" iyz="0" izz="1.5039e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.009715 0.001320 0.011679" rpy="-0.594080 0.391623 -0.921456"/><geometry><box size="0.016762 0.016762 0.030497"/></geometry></visual>
    <collision><origin xyz="0.009715 0.001320 0.011679" rpy="-0.594080 0.391623 -0.921456"/><geometry><box size="0.016762 0.016762 0.030497"/></geometry></collision>
    <inertial><origin xyz="0.009715 0.001320 0.011679"/><mass value="0.01000"/><inertia ixx="9.3008e-07" ixy="0" ixz="0" iyy="9.3008e-07" iyz="0" izz="9.3008e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.012694" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015304 0.015304 0.025388"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012694" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.015304 0.015304 0.025388"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012694"/><mass value="0.01000"/><inertia ixx="6.4457e-07" ixy="0" ixz="0" iyy="6.4457e-07" iyz="0" izz="6.4457e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.001002 -0.002776 0.005986" rpy="0.379780 -0.262545 0.229981"/><geometry><sphere radius="0.006923"/></geometry></visual>
    <collision><origin xyz="-0.001002 -0.002776 0.005986" rpy="0.379780 -0.262545 0.229981"/><geometry><sphere radius="0.006923"/></geometry></collision>
    <inertial><origin xyz="-0.001002 -0.002776 0.005986"/><mass value="0.01000"/><inertia ixx="1.9173e-07" ixy="0" ixz="0" iyy="1.9173e-07" iyz="0" izz="1.9173e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000603 -0.003500 -0.001542" rpy="2.081971 -0.619693 -0.144252"/><geometry><sphere radius="0.007743"/></geometry></visual>
    <collision><origin xyz="0.000603 -0.003500 -0.001542" rpy="2.081971 -0.619693 -0.144252"/><geometry><sphere radius="0.007743"/></geometry></collision>
    <inertial><origin xyz="0.000603 -0.003500 -0.001542"/><mass value="0.00400"/><inertia ixx="9.5931e-08" ixy="0" ixz="0" iyy="9.5931e-08" iyz="0" izz="9.5931e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016406" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009110" length="0.032813"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016406" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009110" length="0.032813"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016406"/><mass value="0.01000"/><inertia ixx="4.3067e-06" ixy="0" ixz="0" iyy="4.3067e-06" iyz="0" izz="4.3067e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.001107 0.008673 0.006905" rpy="0.896536 -0.120360 3.110317"/><geometry><box size="0.016762 0.016762 0.022282"/></geometry></visual>
    <collision><origin xyz="0.001107 0.008673 0.006905" rpy="0.896536 -0.120360 3.110317"/><geometry><box size="0.016762 0.016762 0.022282"/></geometry></collision>
    <inertial><origin xyz="0.001107 0.008673 0.006905"/><mass value="0.01000"/><inertia ixx="4.9648e-07" ixy="0" ixz="0" iyy="4.9648e-07" iyz="0" izz="4.9648e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.007300 0.001747 -0.003414" rpy="-2.213665 -0.808472 -0.839476"/><geometry><box size="0.015304 0.015304 0.016492"/></geometry></visual>
    <collision><origin xyz="0.007300 0.001747 -0.003414" rpy="-2.213665 -0.808472 -0.839476"/><geometry><box size="0.015304 0.015304 0.016492"/></geometry></collision>
    <inertial><origin xyz="0.007300 0.001747 -0.003414"/><mass value="0.01000"/><inertia ixx="2.7198e-07" ixy="0" ixz="0" iyy="2.7198e-07" iyz="0" izz="2.7198e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.006331" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006923" length="0.012663"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006331" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006923" length="0.012663"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006331"/><mass value="0.01000"/><inertia ixx="6.4140e-07" ixy="0" ixz="0" iyy="6.4140e-07" iyz="0" izz="6.4140e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.020026" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009110" length="0.040052"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020026" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009110" length="0.040052"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020026"/><mass value="0.01000"/><inertia ixx="6.4165e-06" ixy="0" ixz="0" iyy="6.4165e-06" iyz="0" izz="6.4165e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.002926 0.014843 -0.007665" rpy="2.723377 1.053457 -1.848875"/><geometry><cylinder radius="0.008381" length="0.033919"/></geometry></visual>
    <collision><origin xyz="-0.002926 0.014843 -0.007665" rpy="2.723377 1.053457 -1.848875"/><geometry><cylinder radius="0.008381" length="0.033919"/></geometry></collision>
    <inertial><origin xyz="-0.002926 0.014843 -0.007665"/><mass value="0.01000"/><inertia ixx="4.6021e-06" ixy="0" ixz="0" iyy="4.6021e-06" iyz="0" izz="4.6021e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.011848" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.011848"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011848" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.011848"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011848"/><mass value="0.01000"/><inertia ixx="5.6147e-07" ixy="0" ixz="0" iyy="5.6147e-07" iyz="0" izz="5.6147e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.022606 -0.037033 0.016508" rpy="-1.208139 0.198775 -1.743359"/>
    <axis xyz="-0.197468 -0.916547 0.347774"/>
    <limit lower="-0.68913" upper="0.68913" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.994647 0.120069 1.296581"/>
    <axis xyz="-0.240048 -0.047469 0.969600"/>
    <limit lower="-0.10017" upper="1.46446" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000808 0.071542 0.003702" rpy="-3.003621 0.472578 1.407322"/>
    <axis xyz="0.517834 0.340305 0.784883"/>
    <limit lower="-1.51869" upper="-0.06663" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.86414" offset="-0.20319"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.015356 -0.003915 -0.008434" rpy="2.132158 -0.889068 3.112616"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.015357 -0.007897 0.097154" rpy="-1.480912 0.572182 0.539889"/>
    <axis xyz="-0.735774 0.485478 0.472173"/>
    <limit lower="-0.72282" upper="0.10485" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.020221 -0.033003 0.002423" rpy="1.806799 -0.245124 -1.247238"/>
    <axis xyz="0.558883 -0.736182 -0.381689"/>
    <limit lower="-0.21545" upper="0.63051" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.90127" offset="-0.07095"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.019429 0.002639 0.023359" rpy="-0.594080 0.391623 -0.921456"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77373" upper="0.20808" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.06540" offset="0.04637"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.025388" rpy="-0.434190 0.150762 -0.314038"/>
    <axis xyz="-0.940306 -0.220147 -0.259539"/>
    <limit lower="-1.21893" upper="-0.17790" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.13695" offset="-0.34711"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.002005 -0.005551 0.011972" rpy="-1.522538 -0.144682 -0.407095"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.006206 0.097154" rpy="0.000000 0.115116 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.87055" upper="0.13089" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.032813" rpy="0.898371 -0.099517 3.066929"/>
    <axis xyz="0.992280 -0.031044 -0.120069"/>
    <limit lower="-1.04565" upper="0.16973" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.11378" offset="-0.02606"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.002214 0.017345 0.013810" rpy="-2.376121 -0.591797 2.038450"/>
    <axis xyz="0.461222 -0.514012 0.723233"/>
    <limit lower="-0.19744" upper="0.81980" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.91592" offset="-0.02755"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.014600 0.003493 -0.006828" rpy="-2.213665 -0.808472 -0.839476"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84882" upper="0.16639" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.91390" offset="-0.00324"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.012663" rpy="1.234516 -0.408729 1.362370"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.015357 -0.009560 0.097154" rpy="0.000000 -0.012887 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.97001" upper="0.08272" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.040052" rpy="2.047467 0.173372 -1.709066"/>
    <axis xyz="0.135764 0.475570 0.869138"/>
    <limit lower="-0.85598" upper="0.14293" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.005851 0.029686 -0.015330" rpy="2.723377 1.053457 -1.848875"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.15057" upper="0.97528" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-0.72550" offset="0.30427"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.023695" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
