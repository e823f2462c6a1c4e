<?xml version="1.0"?>
<robot name="proc_circle_9000386">
  <link name="post">
    <visual><origin xyz="0.031418 0.052404 -0.059498" rpy="-2.369108 -0.227982 -0.312178"/><geometry><cylinder radius="0.016154" length="0.170567"/></geometry></visual>
    <collision><origin xyz="0.031418 0.052404 -0.059498" rpy="-2.369108 -0.227982 -0.312178"/><geometry><cylinder radius="0.016154" length="0.170567"/></geometry></collision>
    <inertial><origin xyz="0.031418 0.052404 -0.059498"/><mass value="0.50000"/><inertia ixx="5.8186e-03" ixy="0" ixz="0" iyy="5.8186e-03" iyz="0" izz="5.8186e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.022912" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.080000 0.080000 0.045825"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022912" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.080000 0.080000 0.045825"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022912"/><mass value="0.30000"/><inertia ixx="1.9200e-04" ixy="0" ixz="0" iyy="1.9200e-04" iyz="0" izz="1.9200e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.019082" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007456" length="0.038164"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019082" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007456" length="0.038164"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019082"/><mass value="0.01000"/><inertia ixx="5.8259e-06" ixy="0" ixz="0" iyy="5.8259e-06" iyz="0" izz="5.8259e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.010386 -0.012688 0.002594" rpy="-1.075585 -1.235788 1.983956"/><geometry><box size="0.013719 0.013719 0.033201"/></geometry></visual>
    <collision><origin xyz="-0.010386 -0.012688 0.002594" rpy="-1.075585 -1.235788 1.983956"/><geometry><box size="0.013719 0.013719 0.033201"/></geometry></collision>
    <inertial><origin xyz="-0.010386 -0.012688 0.002594"/><mass value="0.01000"/><inertia ixx="1.1023e-06" ixy="0" ixz="0" iyy="1.1023e-06" iyz="0" izz="1.1023e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.004202 0.010281 0.004345" rpy="-1.192278 -0.167908 0.321624"/><geometry><box size="0.012526 0.012526 0.023852"/></geometry></visual>
    <collision><origin xyz="-0.004202 0.010281 0.004345" rpy="-1.192278 -0.167908 0.321624"/><geometry><box size="0.012526 0.012526 0.023852"/></geometry></collision>
    <inertial><origin xyz="-0.004202 0.010281 0.004345"/><mass value="0.01000"/><inertia ixx="5.6891e-07" ixy="0" ixz="0" iyy="5.6891e-07" iyz="0" izz="5.6891e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.001512 0.003796 0.004225" rpy="-0.552662 -0.565000 -0.335861"/><geometry><sphere radius="0.005878"/></geometry></visual>
    <collision><origin xyz="-0.001512 0.003796 0.004225" rpy="-0.552662 -0.565000 -0.335861"/><geometry><sphere radius="0.005878"/></geometry></collision>
    <inertial><origin xyz="-0.001512 0.003796 0.004225"/><mass value="0.01000"/><inertia ixx="1.3819e-07" ixy="0" ixz="0" iyy="1.3819e-07" iyz="0" izz="1.3819e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.011565" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007456" length="0.023131"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011565" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007456" length="0.023131"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011565"/><mass value="0.01000"/><inertia ixx="2.1401e-06" ixy="0" ixz="0" iyy="2.1401e-06" iyz="0" izz="2.1401e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.001039 0.008814 0.001691" rpy="-0.966495 1.235071 0.460399"/><geometry><cylinder radius="0.006860" length="0.018070"/></geometry></visual>
    <collision><origin xyz="0.001039 0.008814 0.001691" rpy="-0.966495 1.235071 0.460399"/><geometry><cylinder radius="0.006860" length="0.018070"/></geometry></collision>
    <inertial><origin xyz="0.001039 0.008814 0.001691"/><mass value="0.01000"/><inertia ixx="1.3061e-06" ixy="0" ixz="0" iyy="1.3061e-06" iyz="0" izz="1.3061e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000672 0.005779 0.003136" rpy="0.104954 -1.073482 -1.574354"/><geometry><cylinder radius="0.006263" length="0.013218"/></geometry></visual>
    <collision><origin xyz="-0.000672 0.005779 0.003136" rpy="0.104954 -1.073482 -1.574354"/><geometry><cylinder radius="0.006263" length="0.013218"/></geometry></collision>
    <inertial><origin xyz="-0.000672 0.005779 0.003136"/><mass value="0.01000"/><inertia ixx="6.9888e-07" ixy="0" ixz="0" iyy="6.9888e-07" iyz="0" izz="6.9888e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.006511" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.005667" length="0.013023"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.006511" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.005667" length="0.013023"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.006511"/><mass value="0.01000"/><inertia ixx="6.7836e-07" ixy="0" ixz="0" iyy="6.7836e-07" iyz="0" izz="6.7836e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.034877 0.010105 -0.027669" rpy="2.986764 -0.910412 3.054712"/><geometry><box size="0.014912 0.014912 0.091304"/></geometry></visual>
    <collision><origin xyz="-0.034877 0.010105 -0.027669" rpy="2.986764 -0.910412 3.054712"/><geometry><box size="0.014912 0.014912 0.091304"/></geometry></collision>
    <inertial><origin xyz="-0.034877 0.010105 -0.027669"/><mass value="0.01000"/><inertia ixx="8.3364e-06" ixy="0" ixz="0" iyy="8.3364e-06" iyz="0" izz="8.3364e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 0.000000 0.016058" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014912 0.014912 0.032116"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016058" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014912 0.014912 0.032116"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016058"/><mass value="0.01000"/><inertia ixx="1.0314e-06" ixy="0" ixz="0" iyy="1.0314e-06" iyz="0" izz="1.0314e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.002365 -0.006324 0.011430" rpy="0.363311 0.399841 -1.154998"/><geometry><cylinder radius="0.006860" length="0.026551"/></geometry></visual>
    <collision><origin xyz="-0.002365 -0.006324 0.011430" rpy="0.363311 0.399841 -1.154998"/><geometry><cylinder radius="0.006860" length="0.026551"/></geometry></collision>
    <inertial><origin xyz="-0.002365 -0.006324 0.011430"/><mass value="0.01000"/><inertia ixx="2.8198e-06" ixy="0" ixz="0" iyy="2.8198e-06" iyz="0" izz="2.8198e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.012393" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006263" length="0.024786"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012393" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006263" length="0.024786"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012393"/><mass value="0.01000"/><inertia ixx="2.4573e-06" ixy="0" ixz="0" iyy="2.4573e-06" iyz="0" izz="2.4573e-06"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.009009 0.003421 -0.001314" rpy="2.155468 -1.323476 1.363165"/><geometry><cylinder radius="0.005667" length="0.019452"/></geometry></visual>
    <collision><origin xyz="0.009009 0.003421 -0.001314" rpy="2.155468 -1.323476 1.363165"/><geometry><cylinder radius="0.005667" length="0.019452"/></geometry></collision>
    <inertial><origin xyz="0.009009 0.003421 -0.001314"/><mass value="0.01000"/><inertia ixx="1.5136e-06" ixy="0" ixz="0" iyy="1.5136e-06" iyz="0" izz="1.5136e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003169" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006338"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003169" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006338"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003169"/><mass value="0.00400"/><inertia ixx="6.4266e-08" ixy="0" ixz="0" iyy="6.4266e-08" iyz="0" izz="6.4266e-08"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.025318" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007456" length="0.050635"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025318" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007456" length="0.050635"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025318"/><mass value="0.01000"/><inertia ixx="1.0256e-05" ixy="0" ixz="0" iyy="1.0256e-05" iyz="0" izz="1.0256e-05"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.023357" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013719 0.013719 0.046714"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023357" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013719 0.013719 0.046714"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023357"/><mass value="0.01000"/><inertia ixx="2.1822e-06" ixy="0" ixz="0" iyy="2.1822e-06" iyz="0" izz="2.1822e-06"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.763861 0.425175 0.108835"/>
    <axis xyz="0.716678 0.581230 -0.385414"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-0.333066 0.211311 -3.086508"/>
    <axis xyz="0.352171 0.660833 -0.662779"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.001347 -0.001342 -0.000622" rpy="1.999167 0.724524 1.081161"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.025314 -0.007985 0.055281" rpy="-0.280185 -0.000000 1.876353"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.40351" upper="0.94871" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.038164" rpy="-1.369154 0.675950 -1.740828"/>
    <axis xyz="-0.132005 0.301112 0.944408"/>
    <limit lower="-0.55801" upper="1.04574" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.11206" offset="-0.05929"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.020772 -0.025376 0.005187" rpy="0.578637 -0.960551 1.442199"/>
    <axis xyz="-0.935381 -0.311662 -0.167120"/>
    <limit lower="-1.42533" upper="0.38760" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.26676" offset="-0.17354"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.008404 0.020561 0.008690" rpy="-0.548140 0.478634 0.279595"/>
    <axis xyz="0.797399 -0.278361 0.535416"/>
    <limit lower="-0.28948" upper="1.13384" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.97863" offset="0.15540"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.006723 -0.025679 0.055281" rpy="-0.272988 -0.000000 -2.885544"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-0.70930" upper="0.40544" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.023131" rpy="1.381221 -0.115243 -1.269121"/>
    <axis xyz="0.295149 0.146378 -0.944172"/>
    <limit lower="-0.10512" upper="0.51396" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.002078 0.017628 0.003383" rpy="2.477876 0.291228 3.075198"/>
    <axis xyz="0.001697 0.477064 -0.878867"/>
    <limit lower="-0.63903" upper="-0.03903" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.001344 0.011558 0.006271" rpy="0.104954 -1.073482 -1.574354"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.01146" upper="0.67437" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.013023" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.025018 -0.008869 0.055281" rpy="3.065345 0.908332 1.116630"/>
    <axis xyz="-0.611106 0.053228 0.789757"/>
    <limit lower="-0.19963" upper="1.69321" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.069755 0.020209 -0.055338" rpy="2.986764 -0.910412 3.054712"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.016322 0.020933 0.055281" rpy="-0.078252 -0.000000 -0.662269"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.23066" upper="0.66901" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.032116" rpy="-0.505383 0.179076 1.183046"/>
    <axis xyz="0.372060 -0.842638 -0.389272"/>
    <limit lower="0.07899" upper="0.67899" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.004729 -0.012649 0.022860" rpy="0.363311 0.399841 -1.154998"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08996" upper="0.68996" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="-0.000000 -0.000000 0.024786" rpy="1.937553 -1.184461 1.436461"/>
    <axis xyz="-0.050465 -0.239549 -0.969572"/>
    <limit lower="-0.76620" upper="0.16246" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_pad"/>
    <origin xyz="0.018019 0.006842 -0.002628" rpy="2.155468 -1.323476 1.363165"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="-0.019646 0.017850 0.055281" rpy="-0.040440 -0.000000 0.833265"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.24071" upper="1.04187" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 -0.000000 0.050635" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.04938" upper="1.46500" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l2"/><child link="f4_tip"/>
    <origin xyz="-0.000000 0.000000 0.046714" rpy="1.882197 -0.430878 -0.381610"/>
  </joint>
</robot>
