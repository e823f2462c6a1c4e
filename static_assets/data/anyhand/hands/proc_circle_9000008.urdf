<?xml version="1.0"?>
<robot name="proc_circle_9000008">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.025039" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053056" length="0.050079"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025039" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053056" length="0.050079"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025039"/><mass value="0.30000"/><inertia ixx="3.3780e-04" ixy="0" ixz="0" iyy="3.3780e-04" iyz="0" izz="3.3780e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.018813 -0.009780 0.007342" rpy="-1.235468 -0.107146 2.012933"/><geometry><cylinder radius="0.008028" length="0.044877"/></geometry></visual>
    <collision><origin xyz="-0.018813 -0.009780 0.007342" rpy="-1.235468 -0.107146 2.012933"/><geometry><cylinder radius="0.008028" length="0.044877"/></geometry></collision>
    <inertial><origin xyz="-0.018813 -0.009780 0.007342"/><mass value="0.01000"/><inertia ixx="8.0558e-06" ixy="0" ixz="0" iyy="8.0558e-06" iyz="0" izz="8.0558e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010302" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007386" length="0.020603"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010302" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007386" length="0.020603"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010302"/><mass value="0.01000"/><inertia ixx="1.6979e-06" ixy="0" ixz="0" iyy="1.6979e-06" iyz="0" izz="1.6979e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021090" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016056 0.016056 0.042181"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021090" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.016056 0.016056 0.042181"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021090"/><mass value="0.01000"/><inertia ixx="1.7792e-06" ixy="0" ixz="0" iyy="1.7792e-06" iyz="0" izz="1.7792e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.013106" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007386" length="0.026212"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013106" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007386" length="0.026212"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013106"/><mass value="0.01000"/><inertia ixx="2.7484e-06" ixy="0" ixz="0" iyy="2.7484e-06" iyz="0" izz="2.7484e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010926" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010926"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010926" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.010926"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010926"/><mass value="0.01000"/><inertia ixx="4.7748e-07" ixy="0" ixz="0" iyy="4.7748e-07" iyz="0" izz="4.7748e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024147" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008028" length="0.048294"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024147" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008028" length="0.048294"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024147"/><mass value="0.01000"/><inertia ixx="9.3292e-06" ixy="0" ixz="0" iyy="9.3292e-06" iyz="0" izz="9.3292e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013114" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007386" length="0.026228"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013114" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007386" length="0.026228"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013114"/><mass value="0.01000"/><inertia ixx="2.7517e-06" ixy="0" ixz="0" iyy="2.7517e-06" iyz="0" izz="2.7517e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.009639" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009639"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009639" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.009639"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009639"/><mass value="0.01000"/><inertia ixx="3.7166e-07" ixy="0" ixz="0" iyy="3.7166e-07" iyz="0" izz="3.7166e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.019486 0.006579 0.025828" rpy="-0.074488 0.668988 2.696238"/><geometry><box size="0.016056 0.016056 0.066032"/></geometry></visual>
    <collision><origin xyz="-0.019486 0.006579 0.025828" rpy="-0.074488 0.668988 2.696238"/><geometry><box size="0.016056 0.016056 0.066032"/></geometry></collision>
    <inertial><origin xyz="-0.019486 0.006579 0.025828"/><mass value="0.01000"/><inertia ixx="4.3603e-06" ixy="0" ixz="0" iyy="4.3603e-06" iyz="0" izz="4.3603e-06"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.011260 0.003020 -0.012612" rpy="2.450761 0.308562 2.184902"/><geometry><cylinder radius="0.008028" length="0.034350"/></geometry></visual>
    <collision><origin xyz="0.011260 0.003020 -0.012612" rpy="2.450761 0.308562 2.184902"/><geometry><cylinder radius="0.008028" length="0.034350"/></geometry></collision>
    <inertial><origin xyz="0.011260 0.003020 -0.012612"/><mass value="0.01000"/><inertia ixx="4.7196e-06" ixy="0" ixz="0" iyy="4.7196e-06" iyz="0" izz="4.7196e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.008764" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014771 0.014771 0.017528"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.008764" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.014771 0.014771 0.017528"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.008764"/><mass value="0.01000"/><inertia ixx="3.0724e-07" ixy="0" ixz="0" iyy="3.0724e-07" iyz="0" izz="3.0724e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.003062 -0.000909 0.007051" rpy="-0.295356 -0.310682 -2.647203"/><geometry><box size="0.013487 0.013487 0.015481"/></geometry></visual>
    <collision><origin xyz="0.003062 -0.000909 0.007051" rpy="-0.295356 -0.310682 -2.647203"/><geometry><box size="0.013487 0.013487 0.015481"/></geometry></collision>
    <inertial><origin xyz="0.003062 -0.000909 0.007051"/><mass value="0.01000"/><inertia ixx="2.3966e-07" ixy="0" ixz="0" iyy="2.3966e-07" iyz="0" izz="2.3966e-07"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.002227 0.038965 0.060107" rpy="-0.772240 0.912804 -2.397223"/>
    <axis xyz="0.425418 -0.898656 -0.106941"/>
    <limit lower="-0.95292" upper="0.40685" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.037627 -0.019560 0.014683" rpy="-1.235468 -0.107146 2.012933"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07813" upper="1.28149" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.020603" rpy="2.369719 -1.441002 1.134914"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.037014 0.012376 0.060107" rpy="-0.271277 -0.000000 1.248135"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.23515" upper="0.84043" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.042181" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00367" upper="0.92698" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 -0.000000 0.026212" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.22377" upper="1.53022" effort="2" velocity="4"/>
    <mimic joint="f1_j2" multiplier="1.29636" offset="0.27853"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.021851" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.018300 -0.034472 0.060107" rpy="-0.067862 -0.000000 2.653545"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.80546" upper="0.39958" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.048294" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.78497" upper="-0.01875" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 0.000000 0.026228" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04690" upper="0.99851" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-1.23386" offset="-0.02003"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.019278" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.022996 -0.031534 0.060107" rpy="0.486117 0.504042 1.259320"/>
    <axis xyz="-0.707933 0.337924 -0.620193"/>
    <limit lower="-0.26523" upper="1.26136" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.037933 0.009182 0.060107" rpy="3.048391 -0.599057 0.964678"/>
    <axis xyz="-0.549014 0.778689 -0.303689"/>
    <limit lower="-0.42761" upper="0.67524" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.022521 0.006041 -0.025223" rpy="2.450761 0.308562 2.184902"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73106" upper="-0.01263" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="0.000000 0.000000 0.017528" rpy="-0.128232 -0.406684 2.720263"/>
    <axis xyz="0.838116 0.451778 -0.305708"/>
    <limit lower="-0.93127" upper="0.06323" effort="2" velocity="4"/>
  </joint>
</robot>
