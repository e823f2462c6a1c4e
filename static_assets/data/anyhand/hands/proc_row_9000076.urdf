<?xml version="1.0"?>
<robot name="proc_row_9000076">
  <link name="palm">
    <visual><origin xyz="0.010024 -0.047806 0.001526" rpy="1.447244 -1.314631 0.326240"/><geometry><box size="0.073033 0.016969 0.097739"/></geometry></visual>
    <collision><origin xyz="0.010024 -0.047806 0.001526" rpy="1.447244 -1.314631 0.326240"/><geometry><box size="0.073033 0.016969 0.097739"/></geometry></collision>
    <inertial><origin xyz="0.010024 -0.047806 0.001526"/><mass value="0.30000"/><inertia ixx="2.8659e-04" ixy="0" ixz="0" iyy="2.8659e-04" iyz="0" izz="2.8659e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.021630" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018917 0.018917 0.043259"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021630" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018917 0.018917 0.043259"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021630"/><mass value="0.01000"/><inertia ixx="1.8714e-06" ixy="0" ixz="0" iyy="1.8714e-06" iyz="0" izz="1.8714e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.008462 0.012141 0.000609" rpy="1.061841 1.486297 2.025473"/><geometry><sphere radius="0.014811"/></geometry></visual>
    <collision><origin xyz="0.008462 0.012141 0.000609" rpy="1.061841 1.486297 2.025473"/><geometry><sphere radius="0.014811"/></geometry></collision>
    <inertial><origin xyz="0.008462 0.012141 0.000609"/><mass value="0.01000"/><inertia ixx="8.7750e-07" ixy="0" ixz="0" iyy="8.7750e-07" iyz="0" izz="8.7750e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.016985" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017197 0.017197 0.033969"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016985" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.017197 0.017197 0.033969"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016985"/><mass value="0.01000"/><inertia ixx="1.1539e-06" ixy="0" ixz="0" iyy="1.1539e-06" iyz="0" izz="1.1539e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.012617" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007911" length="0.025234"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012617" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007911" length="0.025234"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012617"/><mass value="0.01000"/><inertia ixx="2.5469e-06" ixy="0" ixz="0" iyy="2.5469e-06" iyz="0" izz="2.5469e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000664 0.000432 0.006923" rpy="0.032595 0.109116 0.867922"/><geometry><cylinder radius="0.007223" length="0.013937"/></geometry></visual>
    <collision><origin xyz="0.000664 0.000432 0.006923" rpy="0.032595 0.109116 0.867922"/><geometry><cylinder radius="0.007223" length="0.013937"/></geometry></collision>
    <inertial><origin xyz="0.000664 0.000432 0.006923"/><mass value="0.01000"/><inertia ixx="7.7697e-07" ixy="0" ixz="0" iyy="7.7697e-07" iyz="0" izz="7.7697e-07"/></inertial>
  </link>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.025520 -0.025567 -0.035334" rpy="-3.100054 0.719809 -2.907519"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12570" upper="1.00533" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.043259" rpy="1.520668 -0.608094 -1.615973"/>
    <axis xyz="-0.037066 0.075824 -0.996432"/>
    <limit lower="0.17633" upper="1.11881" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.74488" offset="0.31996"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.022554 -0.105914 0.003295" rpy="1.812926 -1.308813 -0.051772"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12738" upper="0.92763" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.033969" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16793" upper="0.98160" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.025234" rpy="0.062302 -0.095366 -0.869115"/>
    <axis xyz="-0.642569 -0.758450 0.108899"/>
    <limit lower="-1.23436" upper="0.10490" effort="2" velocity="4"/>
  </joint>
</robot>
