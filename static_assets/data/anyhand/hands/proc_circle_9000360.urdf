<?xml version="1.0"?>
<robot name="proc_circle_9000360">
  <link name="palm">
    <visual><origin xyz="0.012121 -0.012332 -0.010066" rpy="2.619343 0.951485 1.732289"/><geometry><cylinder radius="0.061356" length="0.040015"/></geometry></visual>
    <collision><origin xyz="0.012121 -0.012332 -0.010066" rpy="2.619343 0.951485 1.732289"/><geometry><cylinder radius="0.061356" length="0.040015"/></geometry></collision>
    <inertial><origin xyz="0.012121 -0.012332 -0.010066"/><mass value="0.30000"/><inertia ixx="4.5175e-04" ixy="0" ixz="0" iyy="4.5175e-04" iyz="0" izz="4.5175e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.003816 0.000761 0.000926" rpy="1.176047 -0.924848 -1.446593"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.003816 0.000761 0.000926" rpy="1.176047 -0.924848 -1.446593"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.003816 0.000761 0.000926"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.023379 0.004808 -0.017869" rpy="-2.308990 0.472248 0.975600"/><geometry><cylinder radius="0.009000" length="0.059632"/></geometry></visual>
    <collision><origin xyz="-0.023379 0.004808 -0.017869" rpy="-2.308990 0.472248 0.975600"/><geometry><cylinder radius="0.009000" length="0.059632"/></geometry></collision>
    <inertial><origin xyz="-0.023379 0.004808 -0.017869"/><mass value="0.01000"/><inertia ixx="1.4224e-05" ixy="0" ixz="0" iyy="1.4224e-05" iyz="0" izz="1.4224e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012333" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.016561 0.016561 0.024666"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012333" rpy="-0.000000 0.000000 0.000000"/><geometry><box size="0.016561 0.016561 0.024666"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012333"/><mass value="0.01000"/><inertia ixx="6.0843e-07" ixy="0" ixz="0" iyy="6.0843e-07" iyz="0" izz="6.0843e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017733" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009000" length="0.035466"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017733" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009000" length="0.035466"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017733"/><mass value="0.01000"/><inertia ixx="5.0314e-06" ixy="0" ixz="0" iyy="5.0314e-06" iyz="0" izz="5.0314e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.008847 -0.013331 0.004442" rpy="1.009715 1.044021 -1.083529"/><geometry><cylinder radius="0.008280" length="0.033210"/></geometry></visual>
    <collision><origin xyz="-0.008847 -0.013331 0.004442" rpy="1.009715 1.044021 -1.083529"/><geometry><cylinder radius="0.008280" length="0.033210"/></geometry></collision>
    <inertial><origin xyz="-0.008847 -0.013331 0.004442"/><mass value="0.01000"/><inertia ixx="4.4115e-06" ixy="0" ixz="0" iyy="4.4115e-06" iyz="0" izz="4.4115e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019118" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009000" length="0.038236"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019118" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009000" length="0.038236"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019118"/><mass value="0.01000"/><inertia ixx="5.8479e-06" ixy="0" ixz="0" iyy="5.8479e-06" iyz="0" izz="5.8479e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.013512" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016561 0.016561 0.027024"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013512" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016561 0.016561 0.027024"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013512"/><mass value="0.01000"/><inertia ixx="7.3029e-07" ixy="0" ixz="0" iyy="7.3029e-07" iyz="0" izz="7.3029e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.013171 0.019727 -0.002532" rpy="-1.740522 -0.891399 0.721221"/><geometry><box size="0.018001 0.018001 0.047709"/></geometry></visual>
    <collision><origin xyz="-0.013171 0.019727 -0.002532" rpy="-1.740522 -0.891399 0.721221"/><geometry><box size="0.018001 0.018001 0.047709"/></geometry></collision>
    <inertial><origin xyz="-0.013171 0.019727 -0.002532"/><mass value="0.01000"/><inertia ixx="2.2762e-06" ixy="0" ixz="0" iyy="2.2762e-06" iyz="0" izz="2.2762e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015200" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008280" length="0.030400"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015200" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008280" length="0.030400"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015200"/><mass value="0.01000"/><inertia ixx="3.6966e-06" ixy="0" ixz="0" iyy="3.6966e-06" iyz="0" izz="3.6966e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.003897 -0.011805 -0.000021" rpy="-1.572550 0.345430 -2.823363"/><geometry><cylinder radius="0.007560" length="0.024864"/></geometry></visual>
    <collision><origin xyz="0.003897 -0.011805 -0.000021" rpy="-1.572550 0.345430 -2.823363"/><geometry><cylinder radius="0.007560" length="0.024864"/></geometry></collision>
    <inertial><origin xyz="0.003897 -0.011805 -0.000021"/><mass value="0.01000"/><inertia ixx="2.4728e-06" ixy="0" ixz="0" iyy="2.4728e-06" iyz="0" izz="2.4728e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.212962 0.268389 -0.968644"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.048303 -0.047028 0.014376" rpy="-2.067329 -0.671003 1.643248"/>
    <axis xyz="0.499305 0.737408 -0.454889"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.046758 0.009615 -0.035737" rpy="-2.308990 0.472248 0.975600"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.003584 -0.067250 -0.014700" rpy="2.662943 -0.981301 -0.279190"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.17635" upper="1.34117" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.035466" rpy="-1.249165 0.561879 1.288919"/>
    <axis xyz="-0.235393 0.444236 0.864433"/>
    <limit lower="-1.11933" upper="0.14920" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.017693 -0.026663 0.008884" rpy="1.009715 1.044021 -1.083529"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.011116 -0.018382 -0.065498" rpy="-2.383661 -0.092567 -2.310741"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.038236" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.027024" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.063353 0.001632 -0.027115" rpy="-2.305387 0.078203 1.783821"/>
    <axis xyz="0.471872 0.414884 0.777951"/>
    <limit lower="-0.35057" upper="0.96854" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.026342 0.039455 -0.005063" rpy="-1.740522 -0.891399 0.721221"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.29064" upper="0.92125" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="0.84291" offset="0.05486"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 0.000000 0.030400" rpy="-1.572534 -0.318823 2.796707"/>
    <axis xyz="0.893687 0.294403 0.338601"/>
    <limit lower="-0.87660" upper="0.45595" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="-0.93438" offset="0.07839"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.007794 -0.023611 -0.000041" rpy="1.647579 0.228180 0.171412"/>
  </joint>
</robot>
