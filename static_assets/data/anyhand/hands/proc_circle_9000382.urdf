<?xml version="1.0"?>
<robot name="proc_circle_9000382">
  <link name="palm">
    <visual><origin xyz="-0.007045 0.021054 0.000225" rpy="-1.559215 0.502205 0.328489"/><geometry><cylinder radius="0.064436" length="0.044405"/></geometry></visual>
    <collision><origin xyz="-0.007045 0.021054 0.000225" rpy="-1.559215 0.502205 0.328489"/><geometry><cylinder radius="0.064436" length="0.044405"/></geometry></collision>
    <inertial><origin xyz="-0.007045 0.021054 0.000225"/><mass value="0.30000"/><inertia ixx="4.9824e-04" ixy="0" ixz="0" iyy="4.9824e-04" iyz="0" izz="4.9824e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019079" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010920" length="0.038157"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019079" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.010920" length="0.038157"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019079"/><mass value="0.01000"/><inertia ixx="5.8239e-06" ixy="0" ixz="0" iyy="5.8239e-06" iyz="0" izz="5.8239e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015523" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.020094 0.020094 0.031045"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015523" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.020094 0.020094 0.031045"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015523"/><mass value="0.01000"/><inertia ixx="9.6382e-07" ixy="0" ixz="0" iyy="9.6382e-07" iyz="0" izz="9.6382e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004641" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009282"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004641" rpy="0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009282"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004641"/><mass value="0.00400"/><inertia ixx="1.3786e-07" ixy="0" ixz="0" iyy="1.3786e-07" iyz="0" izz="1.3786e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.011984 -0.004861 -0.005881" rpy="1.998819 -0.072567 1.152392"/><geometry><box size="0.021841 0.021841 0.028413"/></geometry></visual>
    <collision><origin xyz="0.011984 -0.004861 -0.005881" rpy="1.998819 -0.072567 1.152392"/><geometry><box size="0.021841 0.021841 0.028413"/></geometry></collision>
    <inertial><origin xyz="0.011984 -0.004861 -0.005881"/><mass value="0.01000"/><inertia ixx="8.0731e-07" ixy="0" ixz="0" iyy="8.0731e-07" iyz="0" izz="8.0731e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.011265" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010047" length="0.022529"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.011265" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.010047" length="0.022529"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.011265"/><mass value="0.01000"/><inertia ixx="2.0302e-06" ixy="0" ixz="0" iyy="2.0302e-06" iyz="0" izz="2.0302e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.006391 -0.003412 -0.008145" rpy="-2.651736 -0.560882 2.845373"/><geometry><box size="0.018346 0.018346 0.021800"/></geometry></visual>
    <collision><origin xyz="-0.006391 -0.003412 -0.008145" rpy="-2.651736 -0.560882 2.845373"/><geometry><box size="0.018346 0.018346 0.021800"/></geometry></collision>
    <inertial><origin xyz="-0.006391 -0.003412 -0.008145"/><mass value="0.01000"/><inertia ixx="4.7526e-07" ixy="0" ixz="0" iyy="4.7526e-07" iyz="0" izz="4.7526e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.008398" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008300" length="0.016797"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008398" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008300" length="0.016797"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008398"/><mass value="0.01000"/><inertia ixx="1.1285e-06" ixy="0" ixz="0" iyy="1.1285e-06" iyz="0" izz="1.1285e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018144" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021841 0.021841 0.036288"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018144" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.021841 0.021841 0.036288"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018144"/><mass value="0.01000"/><inertia ixx="1.3168e-06" ixy="0" ixz="0" iyy="1.3168e-06" iyz="0" izz="1.3168e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.002919 -0.005825 -0.004771" rpy="-2.642435 0.832728 1.741404"/><geometry><box size="0.020094 0.020094 0.016151"/></geometry></visual>
    <collision><origin xyz="-0.002919 -0.005825 -0.004771" rpy="-2.642435 0.832728 1.741404"/><geometry><box size="0.020094 0.020094 0.016151"/></geometry></collision>
    <inertial><origin xyz="-0.002919 -0.005825 -0.004771"/><mass value="0.01000"/><inertia ixx="4.0375e-07" ixy="0" ixz="0" iyy="4.0375e-07" iyz="0" izz="4.0375e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.006273 0.002977 0.001411" rpy="0.544428 1.335800 -3.027835"/><geometry><box size="0.018346 0.018346 0.014172"/></geometry></visual>
    <collision><origin xyz="-0.006273 0.002977 0.001411" rpy="0.544428 1.335800 -3.027835"/><geometry><box size="0.018346 0.018346 0.014172"/></geometry></collision>
    <inertial><origin xyz="-0.006273 0.002977 0.001411"/><mass value="0.01000"/><inertia ixx="3.3659e-07" ixy="0" ixz="0" iyy="3.3659e-07" iyz="0" izz="3.3659e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.006879" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016599 0.016599 0.013757"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.006879" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016599 0.016599 0.013757"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.006879"/><mass value="0.01000"/><inertia ixx="2.7553e-07" ixy="0" ixz="0" iyy="2.7553e-07" iyz="0" izz="2.7553e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.018638" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010920" length="0.037276"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.018638" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010920" length="0.037276"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.018638"/><mass value="0.01000"/><inertia ixx="5.5579e-06" ixy="0" ixz="0" iyy="5.5579e-06" iyz="0" izz="5.5579e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010804" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010047" length="0.021607"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010804" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010047" length="0.021607"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010804"/><mass value="0.01000"/><inertia ixx="1.8675e-06" ixy="0" ixz="0" iyy="1.8675e-06" iyz="0" izz="1.8675e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000615 0.008163 0.003515" rpy="1.012385 -0.730688 -2.821824"/><geometry><box size="0.018346 0.018346 0.017818"/></geometry></visual>
    <collision><origin xyz="0.000615 0.008163 0.003515" rpy="1.012385 -0.730688 -2.821824"/><geometry><box size="0.018346 0.018346 0.017818"/></geometry></collision>
    <inertial><origin xyz="0.000615 0.008163 0.003515"/><mass value="0.01000"/><inertia ixx="3.3659e-07" ixy="0" ixz="0" iyy="3.3659e-07" iyz="0" izz="3.3659e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="-0.000000 -0.000000 0.006952" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016599 0.016599 0.013905"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.006952" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016599 0.016599 0.013905"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.006952"/><mass value="0.01000"/><inertia ixx="2.7553e-07" ixy="0" ixz="0" iyy="2.7553e-07" iyz="0" izz="2.7553e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.052614 0.042514 0.031118" rpy="1.547776 0.872741 -2.830780"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.038157" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.031045" rpy="0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.007326 0.062478 0.039834" rpy="0.380247 -0.599087 2.029255"/>
    <axis xyz="0.405234 0.911334 0.072503"/>
    <limit lower="-0.45630" upper="0.86184" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.023967 -0.009722 -0.011762" rpy="1.998819 -0.072567 1.152392"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81978" upper="-0.06266" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.022529" rpy="-2.744912 0.626455 3.119120"/>
    <axis xyz="-0.809906 0.247182 0.531933"/>
    <limit lower="-0.06171" upper="0.82807" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.012781 -0.006823 -0.016289" rpy="-2.651736 -0.560882 2.845373"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.24149" upper="-0.07032" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-1.20387" offset="-0.19461"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.016797" rpy="1.400027 -0.271487 0.579165"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.015898 0.066098 -0.030369" rpy="-1.753851 -0.861295 0.311090"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.41297" upper="0.62635" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.036288" rpy="-2.256996 0.369836 1.693628"/>
    <axis xyz="-0.114239 0.663092 -0.739770"/>
    <limit lower="0.03219" upper="0.68436" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.005838 -0.011650 -0.009541" rpy="0.112331 -0.968545 1.618109"/>
    <axis xyz="-0.231335 -0.026430 -0.972515"/>
    <limit lower="-0.11766" upper="0.58494" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.012547 0.005954 0.002823" rpy="0.544428 1.335800 -3.027835"/>
    <axis xyz="1.000000 -0.000000 0.000000"/>
    <limit lower="-0.08558" upper="0.51442" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.013757" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="-0.048477 0.044603 -0.034706" rpy="-1.761717 0.733667 0.332066"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82139" upper="0.47911" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 -0.000000 0.037276" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.04030" upper="0.90427" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.021607" rpy="1.164157 -0.069139 2.358390"/>
    <axis xyz="-0.706965 -0.234099 0.667382"/>
    <limit lower="-0.02497" upper="0.57503" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.001231 0.016326 0.007031" rpy="1.012385 -0.730688 -2.821824"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="0.07747" upper="0.82420" effort="2" velocity="4"/>
  </joint>
</robot>
