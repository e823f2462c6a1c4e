<?xml version="1.0"?>
<robot name="proc_row_9000019">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.019551 -0.010850 -0.020860" rpy="2.423514 -0.437436 -1.515624"/><geometry><box size="0.076148 0.020477 0.061158"/></geometry></visual>
    <collision><origin xyz="-0.019551 -0.010850 -0.020860" rpy="2.423514 -0.437436 -1.515624"/><geometry><box size="0.076148 0.020477 0.061158"/></geometry></collision>
    <inertial><origin xyz="-0.019551 -0.010850 -0.020860"/><mass value="0.30000"/><inertia ixx="1.7396e-04" ixy="0" ixz="0" iyy="1.7396e-04" iyz="0" izz="1.7396e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.660039 0.053152 -0.443350"/><geometry><sphere radius="0.007213"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-2.660039 0.053152 -0.443350"/><geometry><sphere radius="0.007213"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.0404e-07" ixy="0" ixz="0" iyy="1.0404e-07" iyz="0" izz="1.0404e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.005624 -0.011890 0.010691" rpy="0.881933 -0.124265 0.543499"/><geometry><box size="0.014425 0.014425 0.033899"/></geometry></visual>
    <collision><origin xyz="0.005624 -0.011890 0.010691" rpy="0.881933 -0.124265 0.543499"/><geometry><box size="0.014425 0.014425 0.033899"/></geometry></collision>
    <inertial><origin xyz="0.005624 -0.011890 0.010691"/><mass value="0.01000"/><inertia ixx="1.1492e-06" ixy="0" ixz="0" iyy="1.1492e-06" iyz="0" izz="1.1492e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.015171" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006636" length="0.030341"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015171" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006636" length="0.030341"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015171"/><mass value="0.01000"/><inertia ixx="3.6824e-06" ixy="0" ixz="0" iyy="3.6824e-06" iyz="0" izz="3.6824e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.687521 -0.749232 -1.471076"/><geometry><sphere radius="0.006557"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.687521 -0.749232 -1.471076"/><geometry><sphere radius="0.006557"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5984e-08" ixy="0" ixz="0" iyy="8.5984e-08" iyz="0" izz="8.5984e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.013287 0.002757 -0.028652" rpy="-3.061462 0.435476 -0.016445"/><geometry><cylinder radius="0.006557" length="0.063406"/></geometry></visual>
    <collision><origin xyz="-0.013287 0.002757 -0.028652" rpy="-3.061462 0.435476 -0.016445"/><geometry><cylinder radius="0.006557" length="0.063406"/></geometry></collision>
    <inertial><origin xyz="-0.013287 0.002757 -0.028652"/><mass value="0.01000"/><inertia ixx="1.6081e-05" ixy="0" ixz="0" iyy="1.6081e-05" iyz="0" izz="1.6081e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.014092 -0.009595 -0.008512" rpy="-2.315724 0.851426 1.562101"/><geometry><box size="0.012065 0.012065 0.038109"/></geometry></visual>
    <collision><origin xyz="-0.014092 -0.009595 -0.008512" rpy="-2.315724 0.851426 1.562101"/><geometry><box size="0.012065 0.012065 0.038109"/></geometry></collision>
    <inertial><origin xyz="-0.014092 -0.009595 -0.008512"/><mass value="0.01000"/><inertia ixx="1.4523e-06" ixy="0" ixz="0" iyy="1.4523e-06" iyz="0" izz="1.4523e-06"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.586290 -0.356176 1.739317"/><geometry><sphere radius="0.006557"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.586290 -0.356176 1.739317"/><geometry><sphere radius="0.006557"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.5984e-08" ixy="0" ixz="0" iyy="8.5984e-08" iyz="0" izz="8.5984e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.011266" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006557" length="0.022532"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011266" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006557" length="0.022532"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011266"/><mass value="0.01000"/><inertia ixx="2.0307e-06" ixy="0" ixz="0" iyy="2.0307e-06" iyz="0" izz="2.0307e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.003458 -0.001353 0.010362" rpy="-0.029301 0.342880 -0.459802"/><geometry><box size="0.012065 0.012065 0.022015"/></geometry></visual>
    <collision><origin xyz="0.003458 -0.001353 0.010362" rpy="-0.029301 0.342880 -0.459802"/><geometry><box size="0.012065 0.012065 0.022015"/></geometry></collision>
    <inertial><origin xyz="0.003458 -0.001353 0.010362"/><mass value="0.01000"/><inertia ixx="4.8465e-07" ixy="0" ixz="0" iyy="4.8465e-07" iyz="0" izz="4.8465e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.005645 0.002848 -0.000774" rpy="1.698545 -0.306639 -2.076858"/><geometry><box size="0.011015 0.011015 0.012740"/></geometry></visual>
    <collision><origin xyz="-0.005645 0.002848 -0.000774" rpy="1.698545 -0.306639 -2.076858"/><geometry><box size="0.011015 0.011015 0.012740"/></geometry></collision>
    <inertial><origin xyz="-0.005645 0.002848 -0.000774"/><mass value="0.01000"/><inertia ixx="1.6232e-07" ixy="0" ixz="0" iyy="1.6232e-07" iyz="0" izz="1.6232e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.003487" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.004983"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003487" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.004983"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003487"/><mass value="0.01000"/><inertia ixx="9.9329e-08" ixy="0" ixz="0" iyy="9.9329e-08" iyz="0" izz="9.9329e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.066009 -0.064950 0.020987" rpy="0.512209 0.624643 2.097281"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.006915 0.014864 -0.043639" rpy="-1.197325 0.423756 2.261385"/>
    <axis xyz="0.402411 0.790036 0.462502"/>
    <limit lower="0.00000" upper="0.67816" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="2.763741 0.149396 0.107503"/>
    <axis xyz="-0.849305 -0.513146 -0.123945"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.011247 -0.023780 0.021382" rpy="0.881933 -0.124265 0.543499"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.05850" offset="0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.030341" rpy="0.705053 0.409527 -2.115139"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.043655 -0.003001 -0.059721" rpy="-1.897545 -0.145178 -3.021822"/>
    <axis xyz="0.812013 -0.353142 -0.464679"/>
    <limit lower="-0.45026" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.560939 -0.415414 -1.810631"/>
    <axis xyz="0.906547 -0.014909 -0.421842"/>
    <limit lower="-0.11020" upper="1.24698" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.026574 0.005513 -0.057303" rpy="0.280300 -0.665057 -1.205097"/>
    <axis xyz="0.005729 0.658886 -0.752221"/>
    <limit lower="-0.03773" upper="1.44559" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.01926" offset="0.12459"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.041528 -0.047692 -0.038469" rpy="1.864287 1.241735 -0.822093"/>
    <axis xyz="-0.788841 -0.329903 0.518549"/>
    <limit lower="-0.20572" upper="0.20572" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.586290 -0.356176 1.739317"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19987" upper="0.55514" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.022532" rpy="-0.129795 -0.319567 0.475675"/>
    <axis xyz="0.843976 -0.417939 -0.336201"/>
    <limit lower="0.01876" upper="0.66846" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.006916 -0.002705 0.020724" rpy="1.906943 0.747483 2.671266"/>
    <axis xyz="-0.462125 -0.833861 0.301856"/>
    <limit lower="-0.16878" upper="0.71786" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="-0.011290 0.005697 -0.001547" rpy="1.698545 -0.306639 -2.076858"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.75938" upper="0.05562" effort="2" velocity="4"/>
  </joint>
</robot>
