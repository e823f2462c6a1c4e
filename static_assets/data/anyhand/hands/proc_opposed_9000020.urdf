<?xml version="1.0"?>
<robot name="proc_opposed_9000020">
  <link name="post">
    <visual><origin xyz="0.002326 -0.033242 0.023489" rpy="0.284527 -0.926953 1.290095"/><geometry><cylinder radius="0.016794" length="0.081541"/></geometry></visual>
    <collision><origin xyz="0.002326 -0.033242 0.023489" rpy="0.284527 -0.926953 1.290095"/><geometry><cylinder radius="0.016794" length="0.081541"/></geometry></collision>
    <inertial><origin xyz="0.002326 -0.033242 0.023489"/><mass value="0.50000"/><inertia ixx="1.3298e-03" ixy="0" ixz="0" iyy="1.3298e-03" iyz="0" izz="1.3298e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="-0.007289 -0.019360 0.011220" rpy="-0.700666 -0.897316 2.034090"/><geometry><box size="0.077961 0.084756 0.047068"/></geometry></visual>
    <collision><origin xyz="-0.007289 -0.019360 0.011220" rpy="-0.700666 -0.897316 2.034090"/><geometry><box size="0.077961 0.084756 0.047068"/></geometry></collision>
    <inertial><origin xyz="-0.007289 -0.019360 0.011220"/><mass value="0.30000"/><inertia ixx="2.1551e-04" ixy="0" ixz="0" iyy="2.1551e-04" iyz="0" izz="2.1551e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.021223" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018178 0.018178 0.042445"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.021223" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018178 0.018178 0.042445"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.021223"/><mass value="0.01000"/><inertia ixx="1.8016e-06" ixy="0" ixz="0" iyy="1.8016e-06" iyz="0" izz="1.8016e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000904 0.009550 0.003385" rpy="-0.734459 -1.105909 -0.685999"/><geometry><box size="0.016724 0.016724 0.020345"/></geometry></visual>
    <collision><origin xyz="-0.000904 0.009550 0.003385" rpy="-0.734459 -1.105909 -0.685999"/><geometry><box size="0.016724 0.016724 0.020345"/></geometry></collision>
    <inertial><origin xyz="-0.000904 0.009550 0.003385"/><mass value="0.01000"/><inertia ixx="4.1392e-07" ixy="0" ixz="0" iyy="4.1392e-07" iyz="0" izz="4.1392e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.003559" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015270 0.015270 0.007118"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003559" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015270 0.015270 0.007118"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003559"/><mass value="0.01000"/><inertia ixx="2.3317e-07" ixy="0" ixz="0" iyy="2.3317e-07" iyz="0" izz="2.3317e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000409 -0.001871 -0.001660" rpy="2.294900 0.150711 0.347179"/><geometry><box size="0.013815 0.013815 0.005068"/></geometry></visual>
    <collision><origin xyz="0.000409 -0.001871 -0.001660" rpy="2.294900 0.150711 0.347179"/><geometry><box size="0.013815 0.013815 0.005068"/></geometry></collision>
    <inertial><origin xyz="0.000409 -0.001871 -0.001660"/><mass value="0.01000"/><inertia ixx="1.9087e-07" ixy="0" ixz="0" iyy="1.9087e-07" iyz="0" izz="1.9087e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.013531" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009089" length="0.027061"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013531" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009089" length="0.027061"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013531"/><mass value="0.01000"/><inertia ixx="2.9292e-06" ixy="0" ixz="0" iyy="2.9292e-06" iyz="0" izz="2.9292e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000277 0.009005 0.004882" rpy="-1.003493 -0.480872 -0.255863"/><geometry><cylinder radius="0.008362" length="0.020493"/></geometry></visual>
    <collision><origin xyz="-0.000277 0.009005 0.004882" rpy="-1.003493 -0.480872 -0.255863"/><geometry><cylinder radius="0.008362" length="0.020493"/></geometry></collision>
    <inertial><origin xyz="-0.000277 0.009005 0.004882"/><mass value="0.01000"/><inertia ixx="1.6799e-06" ixy="0" ixz="0" iyy="1.6799e-06" iyz="0" izz="1.6799e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.006562 -0.003282 0.004217" rpy="1.033112 -0.232394 -0.970590"/><geometry><cylinder radius="0.007635" length="0.016925"/></geometry></visual>
    <collision><origin xyz="-0.006562 -0.003282 0.004217" rpy="1.033112 -0.232394 -0.970590"/><geometry><cylinder radius="0.007635" length="0.016925"/></geometry></collision>
    <inertial><origin xyz="-0.006562 -0.003282 0.004217"/><mass value="0.01000"/><inertia ixx="1.1458e-06" ixy="0" ixz="0" iyy="1.1458e-06" iyz="0" izz="1.1458e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.358531 0.172727 -0.451469"/>
    <axis xyz="-0.237953 -0.628448 0.740561"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.552045 -0.833905 -1.932750"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="2.096049 -0.314919 0.297521"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.044638 -0.044644 0.015950" rpy="-0.925043 -0.897316 2.034090"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.37770" upper="0.55572" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.042445" rpy="1.230186 0.088940 1.215058"/>
    <axis xyz="0.346906 -0.283988 0.893872"/>
    <limit lower="-0.22368" upper="0.51008" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.67896" offset="0.08276"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.001807 0.019100 0.006770" rpy="-0.734459 -1.105909 -0.685999"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.64112" upper="0.15132" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.74184" offset="-0.17886"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.007118" rpy="-2.296485 -0.162056 0.342196"/>
    <axis xyz="-0.929677 -0.336389 0.150141"/>
    <limit lower="-0.65104" upper="0.24643" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.85436" offset="-0.12626"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.000818 -0.003742 -0.003320" rpy="2.294900 0.150711 0.347179"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.008611 -0.051041 0.039505" rpy="0.484971 0.897316 -1.107503"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04103" upper="0.30585" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.027061" rpy="1.074021 0.027033 0.539350"/>
    <axis xyz="-0.857729 0.224379 -0.462552"/>
    <limit lower="-0.78329" upper="0.12251" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000554 0.018009 0.009763" rpy="-1.875140 0.355066 -0.801841"/>
    <axis xyz="0.549629 -0.803036 0.230308"/>
    <limit lower="0.00727" upper="0.94766" effort="2" velocity="4"/>
  </joint>
</robot>
