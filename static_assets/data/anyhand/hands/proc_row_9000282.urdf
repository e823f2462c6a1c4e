<?xml version="1.0"?>
<robot name="proc_row_9000282">
  <link name="palm">
    <visual><origin xyz="-0.011736 -0.035474 -0.029460" rpy="-2.792900 0.851576 1.701434"/><geometry><box size="0.091171 0.016479 0.095164"/></geometry></visual>
    <collision><origin xyz="-0.011736 -0.035474 -0.029460" rpy="-2.792900 0.851576 1.701434"/><geometry><box size="0.091171 0.016479 0.095164"/></geometry></collision>
    <inertial><origin xyz="-0.011736 -0.035474 -0.029460"/><mass value="0.30000"/><inertia ixx="2.7168e-04" ixy="0" ixz="0" iyy="2.7168e-04" iyz="0" izz="2.7168e-04"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007831"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.007831"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.2264e-07" ixy="0" ixz="0" iyy="1.2264e-07" iyz="0" izz="1.2264e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.029368" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007831" length="0.058735"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.029368" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007831" length="0.058735"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.029368"/><mass value="0.01000"/><inertia ixx="1.3799e-05" ixy="0" ixz="0" iyy="1.3799e-05" iyz="0" izz="1.3799e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010598" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010598"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010598" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.010598"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010598"/><mass value="0.01000"/><inertia ixx="4.4931e-07" ixy="0" ixz="0" iyy="4.4931e-07" iyz="0" izz="4.4931e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.002018 -0.002206 -0.001463" rpy="2.041773 -0.250566 -0.866514"/><geometry><sphere radius="0.006656"/></geometry></visual>
    <collision><origin xyz="-0.002018 -0.002206 -0.001463" rpy="2.041773 -0.250566 -0.866514"/><geometry><sphere radius="0.006656"/></geometry></collision>
    <inertial><origin xyz="-0.002018 -0.002206 -0.001463"/><mass value="0.00400"/><inertia ixx="7.0888e-08" ixy="0" ixz="0" iyy="7.0888e-08" iyz="0" izz="7.0888e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.020902" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014238 0.014238 0.041803"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020902" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.014238 0.014238 0.041803"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020902"/><mass value="0.01000"/><inertia ixx="1.7475e-06" ixy="0" ixz="0" iyy="1.7475e-06" iyz="0" izz="1.7475e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013589" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013099 0.013099 0.027177"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013589" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.013099 0.013099 0.027177"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013589"/><mass value="0.01000"/><inertia ixx="7.3859e-07" ixy="0" ixz="0" iyy="7.3859e-07" iyz="0" izz="7.3859e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007683" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011960 0.011960 0.015365"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007683" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.011960 0.011960 0.015365"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007683"/><mass value="0.01000"/><inertia ixx="2.3609e-07" ixy="0" ixz="0" iyy="2.3609e-07" iyz="0" izz="2.3609e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.001551 0.000142 0.002604" rpy="-0.502159 -0.205204 -1.834860"/><geometry><cylinder radius="0.005410" length="0.006068"/></geometry></visual>
    <collision><origin xyz="0.001551 0.000142 0.002604" rpy="-0.502159 -0.205204 -1.834860"/><geometry><cylinder radius="0.005410" length="0.006068"/></geometry></collision>
    <inertial><origin xyz="0.001551 0.000142 0.002604"/><mass value="0.01000"/><inertia ixx="1.4729e-07" ixy="0" ixz="0" iyy="1.4729e-07" iyz="0" izz="1.4729e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.016529" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007119" length="0.033058"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016529" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007119" length="0.033058"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016529"/><mass value="0.01000"/><inertia ixx="4.3712e-06" ixy="0" ixz="0" iyy="4.3712e-06" iyz="0" izz="4.3712e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.012995 0.005664 0.004060" rpy="0.951598 -1.076545 -1.421484"/><geometry><cylinder radius="0.006549" length="0.029491"/></geometry></visual>
    <collision><origin xyz="-0.012995 0.005664 0.004060" rpy="0.951598 -1.076545 -1.421484"/><geometry><cylinder radius="0.006549" length="0.029491"/></geometry></collision>
    <inertial><origin xyz="-0.012995 0.005664 0.004060"/><mass value="0.01000"/><inertia ixx="3.4789e-06" ixy="0" ixz="0" iyy="3.4789e-06" iyz="0" izz="3.4789e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.009829" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011960 0.011960 0.019658"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009829" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.011960 0.011960 0.019658"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009829"/><mass value="0.01000"/><inertia ixx="3.8644e-07" ixy="0" ixz="0" iyy="3.8644e-07" iyz="0" izz="3.8644e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.022110" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014238 0.014238 0.044219"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022110" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014238 0.014238 0.044219"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022110"/><mass value="0.01000"/><inertia ixx="1.9553e-06" ixy="0" ixz="0" iyy="1.9553e-06" iyz="0" izz="1.9553e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.014507" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006549" length="0.029013"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014507" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006549" length="0.029013"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014507"/><mass value="0.01000"/><inertia ixx="3.3671e-06" ixy="0" ixz="0" iyy="3.3671e-06" iyz="0" izz="3.3671e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.001766 -0.003762 0.002538" rpy="0.095636 -1.019792 1.019825"/><geometry><box size="0.011960 0.011960 0.009740"/></geometry></visual>
    <collision><origin xyz="-0.001766 -0.003762 0.002538" rpy="0.095636 -1.019792 1.019825"/><geometry><box size="0.011960 0.011960 0.009740"/></geometry></collision>
    <inertial><origin xyz="-0.001766 -0.003762 0.002538"/><mass value="0.01000"/><inertia ixx="1.4304e-07" ixy="0" ixz="0" iyy="1.4304e-07" iyz="0" izz="1.4304e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="th_opp_joint" type="revolute">
    <parent link="palm"/><child link="th_opp"/>
    <origin xyz="-0.028377 -0.045268 0.017658" rpy="0.739802 -0.406704 -0.666002"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="0.00000" upper="1.16657" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09383" upper="1.07976" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.000000 0.000000 0.058735" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.00219" upper="0.07052" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.000000 0.000000 0.021197" rpy="-2.156461 0.651345 -0.662025"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.024421 -0.097821 -0.040913" rpy="-2.824194 0.765230 1.658206"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06212" upper="0.85410" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.041803" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10389" upper="0.91143" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.027177" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.83676" upper="0.03908" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="0.000000 0.000000 0.015365" rpy="0.054474 -0.536643 1.872685"/>
    <axis xyz="0.255529 0.945084 -0.203767"/>
    <limit lower="-0.72241" upper="0.06672" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="0.003102 0.000284 0.005207" rpy="-2.706722 0.926814 1.794938"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.030399 -0.077104 -0.063476" rpy="-2.766995 0.908189 1.735033"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16167" upper="0.88928" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.033058" rpy="0.948894 1.078579 1.420914"/>
    <axis xyz="-0.070567 0.469094 -0.880324"/>
    <limit lower="-1.16549" upper="-0.06922" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.025990 0.011328 0.008119" rpy="0.951598 -1.076545 -1.421484"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.17861" upper="-0.04622" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.000000 0.000000 0.019658" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.029172 -0.057376 -0.087720" rpy="-2.758308 0.924921 1.745981"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09128" upper="1.15930" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.044219" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.08669" upper="0.01198" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.029013" rpy="-0.977356 0.371096 -1.272280"/>
    <axis xyz="0.274083 0.446067 0.851999"/>
    <limit lower="-0.07135" upper="1.05543" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.003532 -0.007525 0.005076" rpy="0.095636 -1.019792 1.019825"/>
  </joint>
</robot>
