<?xml version="1.0"?>
<robot name="proc_row_9000193">
  <link name="palm">
    <visual><origin xyz="0.023157 0.041084 0.027459" rpy="1.019428 0.282006 2.458843"/><geometry><box size="0.065564 0.020193 0.109144"/></geometry></visual>
    <collision><origin xyz="0.023157 0.041084 0.027459" rpy="1.019428 0.282006 2.458843"/><geometry><box size="0.065564 0.020193 0.109144"/></geometry></collision>
    <inertial><origin xyz="0.023157 0.041084 0.027459"/><mass value="0.30000"/><inertia ixx="3.5737e-04" ixy="0" ixz="0" iyy="3.5737e-04" iyz="0" izz="3.5737e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010829"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010829"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3455e-07" ixy="0" ixz="0" iyy="2.3455e-07" iyz="0" izz="2.3455e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.028692" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021659 0.021659 0.057384"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.028692" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.021659 0.021659 0.057384"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.028692"/><mass value="0.01000"/><inertia ixx="3.2929e-06" ixy="0" ixz="0" iyy="3.2929e-06" iyz="0" izz="3.2929e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.015348" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.015348"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015348" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.015348"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015348"/><mass value="0.01000"/><inertia ixx="9.4224e-07" ixy="0" ixz="0" iyy="9.4224e-07" iyz="0" izz="9.4224e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009845"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009845"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9385e-07" ixy="0" ixz="0" iyy="1.9385e-07" iyz="0" izz="1.9385e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.021192" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019690 0.019690 0.042384"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021192" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.019690 0.019690 0.042384"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021192"/><mass value="0.01000"/><inertia ixx="1.7964e-06" ixy="0" ixz="0" iyy="1.7964e-06" iyz="0" izz="1.7964e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013606" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018115 0.018115 0.027211"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013606" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018115 0.018115 0.027211"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013606"/><mass value="0.01000"/><inertia ixx="7.4044e-07" ixy="0" ixz="0" iyy="7.4044e-07" iyz="0" izz="7.4044e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="2.381307 1.086627 -0.437920"/><geometry><sphere radius="0.009845"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="2.381307 1.086627 -0.437920"/><geometry><sphere radius="0.009845"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9385e-07" ixy="0" ixz="0" iyy="1.9385e-07" iyz="0" izz="1.9385e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.005721 -0.038042 0.024339" rpy="-0.805729 0.688864 -2.444353"/><geometry><box size="0.019690 0.019690 0.091044"/></geometry></visual>
    <collision><origin xyz="0.005721 -0.038042 0.024339" rpy="-0.805729 0.688864 -2.444353"/><geometry><box size="0.019690 0.019690 0.091044"/></geometry></collision>
    <inertial><origin xyz="0.005721 -0.038042 0.024339"/><mass value="0.01000"/><inertia ixx="8.2890e-06" ixy="0" ixz="0" iyy="8.2890e-06" iyz="0" izz="8.2890e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009845"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009845"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.9385e-07" ixy="0" ixz="0" iyy="1.9385e-07" iyz="0" izz="1.9385e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.027349 0.002585 0.046900" rpy="-0.517461 -0.119527 -1.683071"/><geometry><box size="0.019690 0.019690 0.108707"/></geometry></visual>
    <collision><origin xyz="0.027349 0.002585 0.046900" rpy="-0.517461 -0.119527 -1.683071"/><geometry><box size="0.019690 0.019690 0.108707"/></geometry></collision>
    <inertial><origin xyz="0.027349 0.002585 0.046900"/><mass value="0.01000"/><inertia ixx="1.1817e-05" ixy="0" ixz="0" iyy="1.1817e-05" iyz="0" izz="1.1817e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.008700 0.022057 0.024736" rpy="-0.551368 0.282006 2.458843"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="0.044069 0.002716 -0.003393" rpy="-1.570317 -1.043544 -2.084603"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-1.21247" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.44851" upper="-0.05072" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.057384" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.92787" upper="-0.06997" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.25762" offset="-0.05619"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="-0.000000 0.000000 0.030696" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.063441 0.080459 0.066572" rpy="0.994644 0.221049 2.359387"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.40719" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.49569" upper="0.06494" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.042384" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.53562" upper="-0.21061" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="0.78495" offset="-0.31158"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.052996 0.091913 0.058243" rpy="-1.205782 0.364381 -2.631594"/>
    <axis xyz="-0.245078 0.914900 -0.320771"/>
    <limit lower="-0.43901" upper="0.43901" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.264853 -0.828327 -1.815887"/>
    <axis xyz="0.591805 0.495684 0.635661"/>
    <limit lower="-1.64185" upper="-0.00025" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.011441 -0.076083 0.048677" rpy="-0.805729 0.688864 -2.444353"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.041146 0.102666 0.052147" rpy="1.038514 0.319070 2.523283"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.22169" upper="0.22169" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.055058 -0.527264 1.699876"/>
    <axis xyz="-0.111239 -0.986614 0.119243"/>
    <limit lower="-0.01370" upper="1.61758" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.054698 0.005170 0.093801" rpy="-0.517461 -0.119527 -1.683071"/>
  </joint>
</robot>
